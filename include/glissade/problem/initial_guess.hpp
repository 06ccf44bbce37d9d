#pragma once
// Initial guesses of the paper (III-A): standing at the nominal pose with zero or
// gravity-compensating controls.
//
// gravityCompensation: the joint torques that hold configuration q still on the contact points
// that touch the ground: those whose gap (ground.hpp) is below kSupportGap (all of them when none
// is; a knee or hand contact in the air carries nothing): the contact forces F (3 per supporting
// contact, world) of least norm that balance the base rows of the gravity term,
// J_base^T F = g_base(q), and tau = g_joints(q) - J_joints^T F.
//
// Standing on constant torques is open-loop unstable (a small drift grows by about 2x every
// 0.1 s on the quadruped), so the gravity-compensating guess is rolled out once in closed loop,
// u = u_grav + K (x (-) x0) with a joint PD K; the solver starts from the controls that rollout
// applied (a standing trajectory) and discards K afterwards.
#include <vector>

#include <Eigen/Core>

#include "glissade/contact/ground.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

enum class InitialGuess { Zero, GravityCompensation };

/// Gap below which a contact point supports the robot in the standing guess [m].
inline constexpr double kSupportGap = 0.01;

/// tau (nu) [N m] as described above.
Eigen::VectorXd gravityCompensation(const Model& model, const Eigen::VectorXd& q, const Ground& ground);

/// Joint PD that holds the pose during the closed-loop rollout of the guess.
struct StandingGains {
  double stiffness = 200.0;  ///< [N m/rad]
  double damping = 5.0;      ///< [N m s/rad]
};

/// The guess as solver warm start data: N controls (before saturation) - zero, or those whose
/// saturated value is gravityCompensation(q0) - and for the gravity-compensating guess the states
/// x0 and PD gains K (nu x 2 nv, in control units) of its closed-loop first rollout.
struct StandingGuess {
  std::vector<Eigen::VectorXd> us, xs;
  std::vector<Eigen::MatrixXd> Ks;
};

StandingGuess standingGuess(const Model& model, const Eigen::VectorXd& x0, InitialGuess guess, int horizon,
                            bool saturated, const Ground& ground, const StandingGains& gains = {});

}  // namespace glissade
