#include "glissade/problem/terms/control_term.hpp"

namespace glissade {

void ControlTerm::residual(const StagePoint& p, CostTermData& d) const { d.r = p.u; }

void ControlTerm::jacobians(const StagePoint&, CostTermData& d) const {
  d.Rx.setZero();
  d.Ru.setIdentity();
}

void ControlTerm::addGaussNewton(const StagePoint&, CostTermData&, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                                 CostDerivatives& out) const {
  out.lu += g;
  out.luu.diagonal() += h;
}

CostTermType inputCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            out.push_back({StagePlacement::Running, key,
                           CostEntry{"input", std::make_shared<const ControlTerm>(c.model),
                                     Activation::quadratic(c.jointValues(node, key).cwiseProduct(c.effortWeightScale())), {}}});
          },
          "{'*': 1e-3, LF_KFE: 2e-3}"};
}

}  // namespace glissade
