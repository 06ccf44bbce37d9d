#pragma once
// Initial guesses of the paper (III-A): standing at the nominal pose with zero or
// gravity-compensating controls.
//
// gravityCompensation: the joint torques that hold configuration q still on the contact points
// that support it (supportingContacts; all of them when none does): the contact forces F (3 per
// supporting contact, world) of least norm that balance the base rows of the gravity term, J_base^T F = g_base(q), and
// tau = g_joints(q) - J_joints^T F.
//
// Standing on constant torques is open-loop unstable (a small drift grows by about 2x every
// 0.1 s on the quadruped), so the gravity-compensating guess is rolled out once in closed loop,
// u = u_grav + K (x (-) x0) with a joint PD K; the solver starts from the controls that rollout
// applied (a standing trajectory) and discards K afterwards.
//
// The PD (standingGains) is derived from the robot and the time step dt, so that one design holds
// a 1 kg and a 100 kg robot: one stiffness kp and damping kd for all joints, set on the robot's
// lightest joint (I = lightestJointInertia, dynamics/crba.hpp) as a mass-spring-damper with
//   kd dt / I = dampingStep,   damping ratio zeta = kd / (2 sqrt(kp I)) = dampingRatio,
// then capped by the stability of the explicit step while the supporting contacts hold: with
// L L^T = M(q) and the supporting contacts' Jacobian J_s, the joint accelerations a torque tau
// produces are P tau, P the joint block of M^-1 - M^-1 J_s^T (J_s M^-1 J_s^T)^+ J_s M^-1
// = Z Z^T, Z = L^-T N, N an orthonormal basis of the complement of range(L^-1 J_s^T); lambda =
// the largest eigenvalue of P [1/(kg m^2)] (the largest singular value of Z's joint rows,
// squared). On that mode the stepper's semi-implicit Euler step with the PD is stable for
// a = kd dt lambda in (0, 2) and a + b / 2 < 2, b = kp dt^2 lambda; kd is scaled down to
// a <= stanceStep and kp to b <= stanceStep / 2 (a + b / 2 <= 1.25 at the default). With no
// supporting contact, or when they hold every joint still (lambda = 0), M^-1 is used. Both gains
// are then rounded to two significant digits (numerics/rounding.hpp).
// The design was calibrated on ANYmal, the robot the shipped scenarios were tuned on: at
// dt = 0.01 its lightest joint (the knee, I = 0.01235 kg m^2) gives kp 200 N m/rad and kd 5 N m s/rad
// (a = 0.92 in stance: no cap), the fixed gains of earlier versions, also with its HAA joints
// locked (M_jj does not depend on the joints above). Solo12 (2.5 kg) gets kp 8.7 and kd 0.19
// (kd capped: 0.22 would give a = 1.2); ANYmal's 200 and 5 there give a = 27 and diverge.
#include <vector>

#include <Eigen/Core>

#include "glissade/contact/ground.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

/// Balance: the gravity-compensating controls rolled out with the problem's own regulator gains
/// instead of the joint PD; it needs the problem, so it is made above this layer (scenarioGuess,
/// io/optimization.hpp), and standingGuess gives the gravity-compensating guess for it.
enum class InitialGuess { Zero, GravityCompensation, Balance };

/// Gap below which a contact point supports the robot in the standing guess [m].
inline constexpr double kSupportGap = 0.01;

/// Indices of the contact points whose gap (ground.hpp) is below kSupportGap, from data after
/// forwardKinematics and contactKinematics (a knee or hand contact in the air carries nothing).
std::vector<int> supportingContacts(const Model& model, const Data& data, const Ground& ground);

/// tau (nu) [N m] as described above; with no supporting contact, as if all of them supported.
Eigen::VectorXd gravityCompensation(const Model& model, const Eigen::VectorXd& q, const Ground& ground);

/// Dimensionless design of the guess' joint PD (see above).
struct StandingGainDesign {
  double dampingStep = 4.05;  ///< kd dt / I on the lightest joint
  double dampingRatio = 1.6;  ///< zeta on the lightest joint
  double stanceStep = 1.0;    ///< cap of a = kd dt lambda (and of 2 b), in (0, 2)
};

/// Joint PD that holds the pose during the closed-loop rollout of the guess.
struct StandingGains {
  double stiffness = 0.0;  ///< kp [N m/rad]
  double damping = 0.0;    ///< kd [N m s/rad]
  double mobility = 0.0;   ///< lambda [1/(kg m^2)], the stiffest supported mode's
};

/// kp and kd as described above, at configuration q and time step dt [s] (> 0).
StandingGains standingGains(const Model& model, const Eigen::VectorXd& q, const Ground& ground, double dt,
                            const StandingGainDesign& design = {});

/// The standing robot at rest under the contact model: x0 with its base moved into the ground, along
/// the mean normal of the contact points that support it at x0 (supportingContacts), by the depth
/// at which each rests (restingGap, contact/contact_model.hpp) when they share its weight equally,
/// m |g| dt / n per step. The same x0 with no supporting contact or no drift compensation.
/// The balance guess linearizes its regulator there and holds it there: at x0 itself (every
/// support at gap 0, the kink of the drift compensation) the linearization misses the ground's
/// restoring push, and a light point-footed robot drifts off (Bolt with c3 = 0.73 kg).
Eigen::VectorXd supportState(const Model& model, const StepperOptions& stepper, const Eigen::VectorXd& x0);

/// The guess as solver warm start data: N controls (before saturation) - zero, or those whose
/// saturated value is gravityCompensation(q0) - and for the gravity-compensating guess the states
/// x0 and PD gains K (nu x 2 nv, in control units) of its closed-loop first rollout, with the
/// gains they came from (zero for the zero guess).
struct StandingGuess {
  std::vector<Eigen::VectorXd> us, xs;
  std::vector<Eigen::MatrixXd> Ks;
  StandingGains gains;
};

/// The guess for N = horizon knots of a stepper with these options (dt, saturation, ground).
StandingGuess standingGuess(const Model& model, const StepperOptions& stepper, const Eigen::VectorXd& x0,
                            InitialGuess guess, int horizon);

}  // namespace glissade
