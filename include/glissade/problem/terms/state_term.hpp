#pragma once
// State term: r = x (-) x_ref (2 nv, model/state.hpp): the base position error in the reference's
// base frame [m], the orientation error Log(R_ref^T R) [rad], joint errors [rad], velocity errors
// [m/s, rad/s]. Rx = blockdiag(d(q (-) q_ref)/dq, I), which differs from the identity only in
// its base 6 x 6 block; no dependence on u.
//
// Scenario keys (io/scenario.hpp has the schemas):
//   regularization  running term on x_nom (the initial state at rest), quadratic with WEIGHTS,
//                   always active; named "regularization"
//   references      running terms on x_nom with joints and base pose replaced, time windows
//                   required (the gait hints of eq. 6); each named by `name` ("reference i")
//   goal            terminal term on x_nom moved by base_displacement / base_yaw; named "goal"
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class StateTerm final : public CostTerm {
 public:
  /// `reference`: nx. Throws std::invalid_argument for a wrong size or a non-finite reference.
  StateTerm(const Model& model, Eigen::VectorXd reference);

  const Eigen::VectorXd& reference() const { return reference_; }

  int residualSize() const override { return 2 * nv_; }
  bool dependsOnControl() const override { return false; }
  std::unique_ptr<CostTermData> createData(const Model& model) const override;
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;
  void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                      CostDerivatives& out) const override;

 private:
  int nq_, nv_;
  Eigen::VectorXd reference_;
};

CostTermType regularizationCostType();
CostTermType referencesCostType();
CostTermType goalCostType();

}  // namespace glissade
