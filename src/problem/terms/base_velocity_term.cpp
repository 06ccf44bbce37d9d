#include "glissade/problem/terms/base_velocity_term.hpp"

#include <cmath>
#include <stdexcept>

#include "glissade/model/state.hpp"

namespace glissade {

namespace {

// Rh^T R for the base orientation R.
Mat3 headingRotation(const Mat3& R) {
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return Eigen::AngleAxisd(-psi, Vec3::UnitZ()).toRotationMatrix() * R;
}

}  // namespace

BaseVelocityTerm::BaseVelocityTerm(const Model& model, const Vec6& command)
    : nq_(model.nq()), nv_(model.nv()), command_(command) {
  if (!command_.allFinite()) throw std::invalid_argument("BaseVelocityTerm: the command must be finite");
}

namespace {

// The heading-frame twist of x with nq configuration entries (headingFrameTwist).
Vec6 twist(int nq, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Mat3 H = headingRotation(baseRotation(x.head(nq)));
  Vec6 out;
  out << H * x.segment<3>(nq), H * x.segment<3>(nq + 3);
  return out;
}

}  // namespace

void BaseVelocityTerm::residual(const StagePoint& p, CostTermData& d) const { d.r = twist(nq_, p.x) - command_; }

Vec6 headingFrameTwist(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x) { return twist(model.nq(), x); }

std::optional<Vec6> activeVelocityCommand(const CostStack& stack, double t) {
  for (const CostEntry& e : stack.entries())
    if (const auto* term = dynamic_cast<const BaseVelocityTerm*>(e.term.get()); term && active(e.windows, t))
      return term->command();
  return std::nullopt;
}

void BaseVelocityTerm::jacobians(const StagePoint& p, CostTermData& d) const {
  const Mat3 R = baseRotation(p.x.head(nq_));
  const Mat3 H = headingRotation(R);
  const double den = R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0);
  Vec3 dpsi = Vec3::Zero();
  if (den > 1e-12)
    dpsi << 0.0, R(1, 0) * R(0, 2) - R(0, 0) * R(1, 2), R(0, 0) * R(1, 1) - R(1, 0) * R(0, 1);
  if (den > 1e-12) dpsi /= den;
  d.Rx.setZero();
  for (int part = 0; part < 2; ++part) {
    const Vec3 a = p.x.segment<3>(nq_ + 3 * part);
    const Vec3 ah = H * a;
    d.Rx.block<3, 3>(3 * part, 3) = -H * skew(a) - Vec3::UnitZ().cross(ah) * dpsi.transpose();
    d.Rx.block<3, 3>(3 * part, nv_ + 3 * part) = H;
  }
}

CostTermType baseVelocityCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            const bool list = node.IsSequence();
            int index = 0;
            c.forEachEntry(node, key, [&](const YAML::Node& e, const std::string& k) {
              c.yaml.checkKeys(e, k, {"name", "linear", "angular", "weights", "windows"});
              Vec6 command = Vec6::Zero();
              if (e["linear"]) command.head<3>() = c.lengthUnit * c.yaml.numbers(e["linear"], joinKey(k, "linear"), 3);
              if (e["angular"]) command.tail<3>() = c.yaml.numbers(e["angular"], joinKey(k, "angular"), 3);
              const YAML::Node w = c.yaml.required(e, k, "weights");
              const std::string wk = joinKey(k, "weights");
              c.yaml.checkKeys(w, wk, {"linear", "angular"});
              Eigen::VectorXd weights = Eigen::VectorXd::Zero(6);
              if (w["linear"]) weights.head<3>() = c.yaml.numbers(w["linear"], joinKey(wk, "linear"), 3);
              if (w["angular"]) weights.tail<3>() = c.yaml.numbers(w["angular"], joinKey(wk, "angular"), 3);
              if ((weights.array() < 0.0).any()) c.yaml.fail(wk, "weights >= 0");
              if (!(weights.array() > 0.0).any()) c.yaml.fail(wk, "some weight > 0 (linear or angular)");
              weights.head<3>() *= c.weight(1.0, c.weightUnits.linearVelocity);
              weights.tail<3>() *= c.weight(1.0, c.weightUnits.angularVelocity);
              const std::string name = c.name(e, k, list ? "base_velocity " + std::to_string(index++) : "base_velocity");
              out.push_back({StagePlacement::Running, k,
                             CostEntry{name, std::make_shared<const BaseVelocityTerm>(c.model, command),
                                       Activation::quadratic(std::move(weights)),
                                       c.windows(e["windows"], joinKey(k, "windows"))}});
            });
          },
          "[{name: walk, linear: [0.3, 0, 0], weights: {linear: [10, 10, 1], angular: [1, 1, 10]}, "
          "windows: [[0, 0.05]]}, {name: turn, angular: [0, 0, 0.5], weights: {angular: [0, 0, 10]}, "
          "windows: [[0.05, 0.1]]}]"};
}

}  // namespace glissade
