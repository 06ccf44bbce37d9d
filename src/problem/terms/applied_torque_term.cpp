#include "glissade/problem/terms/applied_torque_term.hpp"

namespace glissade {

void AppliedTorqueTerm::residual(const StagePoint& p, CostTermData& d) const { d.r = p.step->appliedTorque; }

void AppliedTorqueTerm::jacobians(const StagePoint& p, CostTermData& d) const {
  d.Rx.setZero();
  d.Ru = p.step->saturationSlope.asDiagonal();
}

void AppliedTorqueTerm::addGaussNewton(const StagePoint& p, CostTermData&, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& h, CostDerivatives& out) const {
  const Eigen::VectorXd& slope = p.step->saturationSlope;
  for (int j = 0; j < nu_; ++j) {
    out.lu[j] += g[j] * slope[j];
    out.luu(j, j) += h[j] * slope[j] * slope[j];
  }
}

CostTermType torqueLimitsCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            c.yaml.checkKeys(node, key, {"weight", "fraction"});
            const double weight = c.yaml.nonNegative(c.yaml.required(node, key, "weight"), joinKey(key, "weight"));
            const double fraction = node["fraction"] ? c.yaml.inRange(node["fraction"], joinKey(key, "fraction"), 1e-3, 1.0) : 1.0;
            const Eigen::VectorXd limit = fraction * c.model.effortLimit();
            out.push_back({StagePlacement::Running, key,
                           CostEntry{"torque_limits", std::make_shared<const AppliedTorqueTerm>(c.model),
                                     Activation::bounds(weight * c.effortWeightScale(), -limit, limit),
                                     {}}});
          },
          "{weight: 1e-2, fraction: 0.05}"};
}

}  // namespace glissade
