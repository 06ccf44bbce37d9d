#pragma once
// Friction power: the power of the friction forces at sliding contacts, per contact point c (one
// residual each),
//
//   r_c = F_t,c . v_t,c = (f_t,c . y_t,c) / dt   [W]
//
// with f_t,c the tangential impulse of c in the step from (x, u) [N s] and y_t,c its tangential
// velocity after the step [m/s], both in c's contact frame (StepperData f and y). Friction opposes
// sliding, so r_c = -mu_c F_n,c |v_t,c| <= 0 on a sliding contact (the relaxed model; the same
// with exact Coulomb friction) and 0 on a sticking or open one. Its quadratic cost w r_c^2 makes
// sliding under load expensive in proportion to the ground's friction: a foot on ice (small mu)
// may slide at little cost where one on rubber may not, and a foot barely touching slides almost
// for free. Jacobians, from the step's contact derivatives (Stepper::contactDerivatives):
//   d r_c = (y_t,c^T d f_t,c + f_t,c^T d y_t,c) / dt
// in x and u. r_c is continuous across the regimes and its derivative jumps at the stick/slide
// boundary (where r_c = 0, so the cost is C^1).
//
// Scenario key `friction_power` (running), one mapping or a list:
//   {weight: w [1/W^2] >= 0, contacts: [names] (default: every contact point of the robot),
//    windows: [[t0, t1], ...] [s] (optional), name: (default "friction_power")}
// With `weight_unit: robot` the weight is per (m g sqrt(g L))^2.
#include <vector>

#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class FrictionPowerTerm final : public CostTerm {
 public:
  /// Contact points `contacts` (indices, non-empty, each in range) of a stepper of time step dt
  /// [s] > 0. Throws std::invalid_argument otherwise.
  FrictionPowerTerm(const Model& model, std::vector<int> contacts, double dt);

  int residualSize() const override { return static_cast<int>(contacts_.size()); }
  bool dependsOnControl() const override { return true; }
  StageNeeds needs() const override;
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;

 private:
  std::vector<int> contacts_;
  double dt_;
};

CostTermType frictionPowerCostType();

}  // namespace glissade
