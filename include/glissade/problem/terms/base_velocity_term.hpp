#pragma once
// Commanded base velocity: the base twist in the heading frame against a command (6 residuals),
//
//   r = [ Rh^T R v_B - v*,  Rh^T R w_B - w* ]
//
// with R the base orientation, v_B, w_B the base's linear and angular velocity (base frame,
// model/state.hpp), and Rh = Rz(psi) the heading frame: yaw psi = atan2(R_10, R_00) of the base,
// z up. So r[0], r[1] are the forward and lateral velocity errors [m/s], r[2] the vertical one,
// r[3], r[4] the roll and pitch rates about the heading axes and r[5] the yaw rate error [rad/s].
// Jacobians (perturbations on the right, R' = R Exp(dtheta)):
//   d(Rh^T R a)/d dtheta = -Rh^T R [a]x - (e_z x Rh^T R a) (d psi / d dtheta)^T,
//   d(Rh^T R a)/d a = Rh^T R,
//   d psi / d dtheta = [0, R_10 R_02 - R_00 R_12, R_00 R_11 - R_10 R_01] / (R_00^2 + R_10^2)
// (taken as zero where the heading is undefined, R_00 = R_10 = 0). No dependence on u.
//
// Scenario key `base_velocity` (running), one mapping or a list of them (a piecewise-constant
// command is a list with windows):
//   {name: walk (default "base_velocity", or "base_velocity i" in a list),
//    linear: [vx, vy, vz] [m/s] (default 0), angular: [wx, wy, wz] [rad/s] (default 0),
//    weights: {linear: [3] [s^2/m^2], angular: [3] [s^2/rad^2]} (>= 0; some > 0),
//    windows: [[t0, t1], ...] [s] (optional)}
#include <optional>

#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_stack.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class BaseVelocityTerm final : public CostTerm {
 public:
  /// `command`: [v* (3), w* (3)] in the heading frame; finite (std::invalid_argument otherwise).
  BaseVelocityTerm(const Model& model, const Vec6& command);

  const Vec6& command() const { return command_; }

  int residualSize() const override { return 6; }
  bool dependsOnControl() const override { return false; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;

 private:
  int nq_, nv_;
  Vec6 command_;
};

CostTermType baseVelocityCostType();

/// [Rh^T R v_B, Rh^T R w_B]: the base twist of state x = (q, v) in the heading frame (forward,
/// lateral, vertical [m/s]; roll and pitch rates about the heading axes, yaw rate [rad/s]), what
/// the term compares with its command.
Vec6 headingFrameTwist(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x);

/// The command of the first base-velocity entry of `stack` active at absolute time t [s]
/// (its windows, cost_term.hpp `active`), none when no such entry is active.
std::optional<Vec6> activeVelocityCommand(const CostStack& stack, double t);

}  // namespace glissade
