#pragma once
// Applied torque term: r = u_hat, the torques the step applied after the input saturation (7)
// (nu) [N m] (StepperData::appliedTorque); Ru = diag(d u_hat / d u) (StepperData::saturationSlope).
//
// Scenario key `torque_limits` (running): {weight: w [1/(N m)^2], fraction: f in [1e-3, 1]
// (default 1)} gives the bounds activation on [-f u_max, f u_max] (the model's effort limits);
// named "torque_limits".
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class AppliedTorqueTerm final : public CostTerm {
 public:
  explicit AppliedTorqueTerm(const Model& model) : nu_(model.nu()) {}

  int residualSize() const override { return nu_; }
  bool dependsOnControl() const override { return true; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;
  void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                      CostDerivatives& out) const override;

 private:
  int nu_;
};

CostTermType torqueLimitsCostType();

}  // namespace glissade
