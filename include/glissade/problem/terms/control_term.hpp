#pragma once
// Control term: r = u, the optimizer's control before saturation (7) (nu) [N m]; Ru = I.
//
// Scenario key `input` (running): `input: w` or `input: {joint pattern: w}` gives the quadratic
// weights R [1/(N m)^2] (eq. 5's u^T R u); named "input".
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class ControlTerm final : public CostTerm {
 public:
  explicit ControlTerm(const Model& model) : nu_(model.nu()) {}

  int residualSize() const override { return nu_; }
  bool dependsOnControl() const override { return true; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;
  void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                      CostDerivatives& out) const override;

 private:
  int nu_;
};

CostTermType inputCostType();

}  // namespace glissade
