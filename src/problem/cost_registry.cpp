#include "glissade/problem/cost_registry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "glissade/model/joint_values.hpp"
#include "glissade/problem/terms/applied_torque_term.hpp"
#include "glissade/problem/terms/base_velocity_term.hpp"
#include "glissade/problem/terms/contact_height_term.hpp"
#include "glissade/problem/terms/control_term.hpp"
#include "glissade/problem/terms/foot_clearance_term.hpp"
#include "glissade/problem/terms/friction_power_term.hpp"
#include "glissade/problem/terms/joint_position_term.hpp"
#include "glissade/problem/terms/state_term.hpp"

namespace glissade {

CostTermRegistry CostTermRegistry::builtin() {
  CostTermRegistry r;
  r.add("regularization", regularizationCostType());
  r.add("input", inputCostType());
  r.add("goal", goalCostType());
  r.add("references", referencesCostType());
  r.add("foot_heights", footHeightsCostType());
  r.add("joint_limits", jointLimitsCostType());
  r.add("torque_limits", torqueLimitsCostType());
  r.add("base_velocity", baseVelocityCostType());
  r.add("foot_clearance", footClearanceCostType());
  r.add("friction_power", frictionPowerCostType());
  return r;
}

void CostTermRegistry::add(const std::string& key, CostTermType type) {
  if (key.empty()) throw std::invalid_argument("CostTermRegistry: empty key");
  if (!type.parse) throw std::invalid_argument("CostTermRegistry: key '" + key + "' has no parser");
  if (!types_.emplace(key, std::move(type)).second)
    throw std::invalid_argument("CostTermRegistry: key '" + key + "' is registered twice");
}

const CostTermType* CostTermRegistry::find(const std::string& key) const {
  const auto it = types_.find(key);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> CostTermRegistry::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, type] : types_) out.push_back(key);
  return out;
}

WeightUnits WeightUnits::robot(const Model& model) {
  const double m = model.totalMass(), L = model.legLength(), g = model.gravity().norm();
  if (!(m > 0.0) || !(g > 0.0) || !std::isfinite(m * g))
    throw std::invalid_argument("WeightUnits::robot: the robot needs a positive mass and gravity");
  return {L, std::sqrt(g * L), std::sqrt(g / L), m * g * L, m * g};
}

namespace {

bool prismatic(const Model& model, int joint) { return model.body(joint + 1).jointType == JointType::Prismatic; }

}  // namespace

Eigen::VectorXd CostParseContext::stateWeightScale() const {
  const int nv = model.nv(), nu = model.nu();
  const WeightUnits& s = weightUnits;
  Eigen::VectorXd scale(2 * nv);
  scale.segment<3>(0).setConstant(weight(1.0, s.length));
  scale.segment<3>(3).setOnes();
  scale.segment<3>(nv).setConstant(weight(1.0, s.linearVelocity));
  scale.segment<3>(nv + 3).setConstant(weight(1.0, s.angularVelocity));
  for (int j = 0; j < nu; ++j) {
    const bool p = prismatic(model, j);
    scale[6 + j] = p ? weight(1.0, s.length) : 1.0;
    scale[nv + 6 + j] = weight(1.0, p ? s.linearVelocity : s.angularVelocity);
  }
  return scale;
}

Eigen::VectorXd CostParseContext::effortWeightScale() const {
  Eigen::VectorXd scale(model.nu());
  for (int j = 0; j < model.nu(); ++j)
    scale[j] = weight(1.0, prismatic(model, j) ? weightUnits.force : weightUnits.torque);
  return scale;
}

Eigen::VectorXd CostParseContext::restingState() const {
  Eigen::VectorXd x = initialState;
  x.tail(model.nv()).setZero();
  return x;
}

int CostParseContext::joint(const std::string& name, const std::string& key) const {
  const int j = model.jointIndex(name);
  if (j < 0) yaml.fail(key, "a joint of robot '" + model.name() + "' (no joint '" + name + "')");
  return j;
}

int CostParseContext::contact(const std::string& name, const std::string& key) const {
  const int c = model.contactIndex(name);
  if (c < 0) yaml.fail(key, "a contact point of robot '" + model.name() + "' (no contact point '" + name + "')");
  return c;
}

std::vector<int> CostParseContext::contacts(const YAML::Node& node, const std::string& key) const {
  std::vector<int> out;
  if (!node) {
    for (int n = 0; n < model.ncontacts(); ++n) out.push_back(n);
    return out;
  }
  if (!node.IsSequence() || node.size() == 0) yaml.fail(key, "a non-empty list of contact point names" + YamlReader::found(node));
  for (std::size_t n = 0; n < node.size(); ++n) out.push_back(contact(yaml.string(node[n], indexKey(key, n)), indexKey(key, n)));
  return out;
}

Eigen::VectorXd CostParseContext::jointValues(const YAML::Node& node, const std::string& key) const {
  Eigen::VectorXd values = Eigen::VectorXd::Zero(model.nu());
  readJointValues(yaml, node, key, model, values);
  return values;
}

Eigen::VectorXd CostParseContext::stateWeights(const YAML::Node& n, const std::string& key) const {
  const int nv = model.nv(), nu = model.nu();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * nv);
  if (!n) return w;
  yaml.checkKeys(n, key, {"base_position", "base_orientation", "base_linear_velocity", "base_angular_velocity",
                          "joint_position", "joint_velocity"});
  auto three = [&](const char* name, int offset) {
    if (!n[name]) return;
    const Eigen::VectorXd v = yaml.numbers(n[name], joinKey(key, name), 3);
    if ((v.array() < 0.0).any()) yaml.fail(joinKey(key, name), "weights >= 0");
    w.segment<3>(offset) = v;
  };
  three("base_position", 0);
  three("base_orientation", 3);
  three("base_linear_velocity", nv);
  three("base_angular_velocity", nv + 3);
  if (n["joint_position"]) w.segment(6, nu) = jointValues(n["joint_position"], joinKey(key, "joint_position"));
  if (n["joint_velocity"]) w.tail(nu) = jointValues(n["joint_velocity"], joinKey(key, "joint_velocity"));
  return w;
}

std::vector<TimeWindow> CostParseContext::windows(const YAML::Node& n, const std::string& key) const {
  std::vector<TimeWindow> out;
  if (!n) return out;
  if (!n.IsSequence() || n.size() == 0)
    yaml.fail(key, "a non-empty list of [start, end] windows in seconds" + YamlReader::found(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Eigen::VectorXd w = yaml.numbers(n[i], indexKey(key, i), 2);
    if (!(w[0] < w[1])) yaml.fail(indexKey(key, i), "a window [start, end] with start < end");
    out.push_back({w[0], w[1]});
  }
  return out;
}

void CostParseContext::applyBasePose(const YAML::Node& n, const std::string& key, Eigen::VectorXd& reference) const {
  if (n["base_displacement"])
    reference.head<3>() += lengthUnit * yaml.numbers(n["base_displacement"], joinKey(key, "base_displacement"), 3);
  if (n["base_yaw"]) {
    const double yaw = yaml.number(n["base_yaw"], joinKey(key, "base_yaw")) * std::numbers::pi / 180.0;
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
                                 Eigen::Quaterniond(reference[6], reference[3], reference[4], reference[5]);
    reference.segment<4>(3) << q.x(), q.y(), q.z(), q.w();
  }
}

std::string CostParseContext::name(const YAML::Node& node, const std::string& key, std::string fallback) const {
  return node["name"] ? yaml.string(node["name"], joinKey(key, "name")) : std::move(fallback);
}

void CostParseContext::forEachEntry(const YAML::Node& node, const std::string& key,
                                    const std::function<void(const YAML::Node&, const std::string&)>& read) const {
  if (node.IsSequence()) {
    if (node.size() == 0) yaml.fail(key, "a non-empty list of terms, or one term" + YamlReader::found(node));
    for (std::size_t i = 0; i < node.size(); ++i) read(node[i], indexKey(key, i));
  } else {
    read(node, key);
  }
}

ScenarioCosts parseCosts(const CostParseContext& context, const YAML::Node& node, const std::string& key,
                         const CostTermRegistry& registry) {
  std::vector<ParsedCostTerm> parsed;
  for (const auto& [name, value] : context.yaml.entries(node, key)) {
    const std::string k = joinKey(key, name);
    const CostTermType* type = registry.find(name);
    if (!type) {
      std::string known;
      for (const std::string& registered : registry.keys()) known += (known.empty() ? "" : ", ") + registered;
      context.yaml.fail(k, "a registered cost term (" + known + ")");
    }
    type->parse(context, value, k, parsed);
  }
  ScenarioCosts costs;
  for (ParsedCostTerm& p : parsed) {
    CostStack& stack = p.placement == StagePlacement::Terminal ? costs.terminal : costs.running;
    if (stack.find(p.entry.name) >= 0)
      context.yaml.fail(p.key, "a cost term name used once ('" + p.entry.name + "' is taken: give the term a `name`)");
    try {
      stack.add(std::move(p.entry));
    } catch (const std::invalid_argument& e) {
      context.yaml.fail(p.key, std::string("a valid cost term (") + e.what() + ")");
    }
  }
  return costs;
}

}  // namespace glissade
