#pragma once
// Joint position term: r = the joint positions q_j (nu) [rad, or m for prismatic joints];
// Rx = [0 I 0] (the joint columns of the configuration tangent).
//
// Scenario key `joint_limits` (running): {weight: w [1/rad^2], margin: m [rad] >= 0 (default 0)}
// gives the bounds activation on [lower_j + m, upper_j - m] (the model's position limits; when the
// margin leaves no room, both bounds are the middle of the range): a penalty w e^2 on the amount e
// by which a joint comes within `margin` of a limit; named "joint_limits".
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class JointPositionTerm final : public CostTerm {
 public:
  explicit JointPositionTerm(const Model& model) : nu_(model.nu()) {}

  int residualSize() const override { return nu_; }
  bool dependsOnControl() const override { return false; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;
  void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                      CostDerivatives& out) const override;

 private:
  int nu_;
};

CostTermType jointLimitsCostType();

}  // namespace glissade
