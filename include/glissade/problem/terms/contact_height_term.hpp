#pragma once
// Contact height term: r = z_c(q) - h, the world height of contact point c's sphere centre above
// a target height h [m] (1 residual); Rx = [e_z^T J_c, 0] with J_c the contact's world Jacobian.
//
// Scenario key `foot_heights` (running): a list of {contact: name (or foot: name), height: h [m],
// weight: w [1/m^2], windows: [[t0, t1], ...] (optional), name: (default "<contact> height")}:
// the time-activated foot heights that hint a gait (paper III-B1).
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class ContactHeightTerm final : public CostTerm {
 public:
  /// Contact point `contact` of `model` (std::invalid_argument when out of range) at `height` [m].
  ContactHeightTerm(const Model& model, int contact, double height);

  int residualSize() const override { return 1; }
  bool dependsOnControl() const override { return false; }
  StageNeeds needs() const override { return {true, false, false}; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;
  void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g, const Eigen::VectorXd& h,
                      CostDerivatives& out) const override;

 private:
  int contact_, nv_;
  double height_;
};

CostTermType footHeightsCostType();

}  // namespace glissade
