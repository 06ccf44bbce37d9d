#include "glissade/problem/terms/joint_position_term.hpp"

#include <algorithm>

namespace glissade {

void JointPositionTerm::residual(const StagePoint& p, CostTermData& d) const { d.r = p.x.segment(7, nu_); }

void JointPositionTerm::jacobians(const StagePoint&, CostTermData& d) const {
  d.Rx.setZero();
  d.Rx.block(0, 6, nu_, nu_).setIdentity();
}

void JointPositionTerm::addGaussNewton(const StagePoint&, CostTermData&, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& h, CostDerivatives& out) const {
  out.lx.segment(6, nu_) += g;
  out.lxx.diagonal().segment(6, nu_) += h;
}

CostTermType jointLimitsCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            c.yaml.checkKeys(node, key, {"weight", "margin"});
            const double weight = c.yaml.nonNegative(c.yaml.required(node, key, "weight"), joinKey(key, "weight"));
            const double margin = node["margin"] ? c.yaml.nonNegative(node["margin"], joinKey(key, "margin")) : 0.0;
            const int nu = c.model.nu();
            Eigen::VectorXd lower(nu), upper(nu);
            for (int j = 0; j < nu; ++j) {
              const double lo = c.model.positionLower()[j], hi = c.model.positionUpper()[j];
              lower[j] = lo + margin;
              upper[j] = hi - margin;
              if (lower[j] > upper[j]) lower[j] = upper[j] = 0.5 * (lo + hi);
            }
            out.push_back({StagePlacement::Running, key,
                           CostEntry{"joint_limits", std::make_shared<const JointPositionTerm>(c.model),
                                     Activation::bounds(weight * c.stateWeightScale().segment(6, nu), lower, upper), {}}});
          },
          "{weight: 50, margin: 9.3}"};
}

}  // namespace glissade
