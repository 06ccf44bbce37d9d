#include "glissade/problem/terms/state_term.hpp"

#include <stdexcept>

#include "glissade/model/state.hpp"

namespace glissade {

namespace {

struct StateTermData final : CostTermData {
  StateTermData(int nv, int nu) : CostTermData(2 * nv, 2 * nv, nu), Jq0(nv, nv), Jq1(nv, nv) {}
  Eigen::MatrixXd Jq0, Jq1;  // d(q (-) q_ref) / d q_ref, / d q
};

}  // namespace

StateTerm::StateTerm(const Model& model, Eigen::VectorXd reference)
    : nq_(model.nq()), nv_(model.nv()), reference_(std::move(reference)) {
  if (reference_.size() != nq_ + nv_ || !reference_.allFinite())
    throw std::invalid_argument("StateTerm: the reference must be a finite state of " + std::to_string(nq_ + nv_) +
                                " entries");
}

std::unique_ptr<CostTermData> StateTerm::createData(const Model& model) const {
  return std::make_unique<StateTermData>(model.nv(), model.nu());
}

void StateTerm::residual(const StagePoint& p, CostTermData& d) const { stateDifference(p.model, reference_, p.x, d.r); }

void StateTerm::jacobians(const StagePoint& p, CostTermData& base) const {
  auto& d = static_cast<StateTermData&>(base);
  differenceJacobians(p.model, reference_.head(nq_), p.x.head(nq_), d.Jq0, d.Jq1);
  d.Rx.setZero();
  d.Rx.topLeftCorner(nv_, nv_) = d.Jq1;
  d.Rx.bottomRightCorner(nv_, nv_).setIdentity();
}

void StateTerm::addGaussNewton(const StagePoint& p, CostTermData& base, const Eigen::VectorXd& g,
                               const Eigen::VectorXd& h, CostDerivatives& out) const {
  // Rx is the identity but for the base block B6 = d(q (-) q_ref)/dq (6 x 6).
  auto& d = static_cast<StateTermData&>(base);
  differenceJacobians(p.model, reference_.head(nq_), p.x.head(nq_), d.Jq0, d.Jq1);
  const auto B6 = d.Jq1.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 1> g6 = g.head<6>(), h6 = h.head<6>();
  const int rest = 2 * nv_ - 6;
  out.lx.head<6>().noalias() += B6.transpose() * g6;
  out.lx.tail(rest) += g.tail(rest);
  out.lxx.topLeftCorner<6, 6>().noalias() += B6.transpose() * h6.asDiagonal() * B6;
  out.lxx.diagonal().tail(rest) += h.tail(rest);
}

namespace {

void addState(const CostParseContext& c, StagePlacement placement, const std::string& key, std::string name,
              Eigen::VectorXd reference, Eigen::VectorXd weights, std::vector<TimeWindow> windows,
              std::vector<ParsedCostTerm>& out) {
  weights.array() *= c.stateWeightScale().array();
  out.push_back({placement, key,
                 CostEntry{std::move(name), std::make_shared<const StateTerm>(c.model, std::move(reference)),
                           Activation::quadratic(std::move(weights)), std::move(windows)}});
}

}  // namespace

CostTermType regularizationCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            addState(c, StagePlacement::Running, key, "regularization", c.restingState(), c.stateWeights(node, key), {},
                     out);
          },
          "{base_position: [0, 0, 10], base_orientation: [10, 10, 10], joint_position: 1, "
          "base_linear_velocity: [0.1, 0.1, 0.1], base_angular_velocity: [0.1, 0.1, 0.1], joint_velocity: 0.01}"};
}

CostTermType goalCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            c.yaml.checkKeys(node, key, {"base_displacement", "base_yaw", "weights"});
            Eigen::VectorXd reference = c.restingState();
            c.applyBasePose(node, key, reference);
            addState(c, StagePlacement::Terminal, key, "goal", std::move(reference),
                     c.stateWeights(node["weights"], joinKey(key, "weights")), {}, out);
          },
          "{base_displacement: [0.5, 0, 0], base_yaw: 20, weights: {base_position: [5e4, 5e4, 5e4], "
          "base_orientation: [500, 500, 500], base_linear_velocity: [50, 50, 50], joint_position: 1}}"};
}

CostTermType referencesCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            if (!node.IsSequence()) c.yaml.fail(key, "a list of reference terms" + YamlReader::found(node));
            const int nv = c.model.nv();
            int index = 0;
            c.forEachEntry(node, key, [&](const YAML::Node& r, const std::string& k) {
              c.yaml.checkKeys(r, k, {"name", "windows", "joints", "weight", "joint_velocity_weight", "base_displacement",
                                      "base_yaw", "weights"});
              const std::string name = c.name(r, k, "reference " + std::to_string(index++));
              Eigen::VectorXd reference = c.restingState();
              c.applyBasePose(r, k, reference);
              Eigen::VectorXd weights = Eigen::VectorXd::Zero(2 * nv);
              if (r["weights"]) weights = c.stateWeights(r["weights"], joinKey(k, "weights"));
              if (const YAML::Node joints = r["joints"]) {
                const double w = c.yaml.nonNegative(c.yaml.required(r, k, "weight"), joinKey(k, "weight"));
                const double wv = r["joint_velocity_weight"]
                                      ? c.yaml.nonNegative(r["joint_velocity_weight"], joinKey(k, "joint_velocity_weight"))
                                      : 0.0;
                for (const auto& [joint, value] : c.yaml.entries(joints, joinKey(k, "joints"))) {
                  const std::string jk = joinKey(joinKey(k, "joints"), joint);
                  const int j = c.joint(joint, jk);
                  reference[7 + j] = c.yaml.number(value, jk);
                  weights[6 + j] = w;
                  weights[nv + 6 + j] = wv;
                }
              } else if (r["weight"] || r["joint_velocity_weight"]) {
                c.yaml.fail(joinKey(k, "weight"), "a 'joints' mapping for the weight to apply to");
              }
              if (!(weights.array() > 0.0).any()) c.yaml.fail(k, "some weight: 'joints' with 'weight', or 'weights'");
              addState(c, StagePlacement::Running, k, name, std::move(reference), std::move(weights),
                       c.windows(c.yaml.required(r, k, "windows"), joinKey(k, "windows")), out);
            });
          },
          "[{name: bent, windows: [[0.0, 0.05]], joints: {LF_HFE: 1.1, LF_KFE: -1.8}, weight: 100, "
          "joint_velocity_weight: 1}, {name: lifted, windows: [[0.02, 0.1]], base_displacement: [0, 0, 0.1], "
          "base_yaw: 10, weights: {base_position: [0, 0, 1000], base_orientation: [0, 0, 100]}}]"};
}

}  // namespace glissade
