#pragma once
// A motion plan: the rollout of the optimized controls through the stepper (so it is physically
// consistent by construction: re-simulating u reproduces x), with the contact outcome of every
// step, and the task metrics the scenarios are judged by.
//
// Contact modes per contact point and step (contactMode; thresholds in ContactClassification).
// Normal and tangential parts are taken with the ground normal n at the contact (F_n = F . n,
// F_t = F - F_n n, likewise the velocity):
//   Open   normal force below openForceFraction of the body weight (m g)
//   Stick  loaded, and the cone solver's regime is stick (tangential velocity after the step 0)
//   Slip   loaded and sliding (regime slide, or tangential speed >= slipSpeed at a regime boundary;
//          without a regime (a simulator's contacts) tangential speed >= slipSpeed)
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "glissade/model/model.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

enum class ContactMode { Open, Stick, Slip };
const char* toString(ContactMode mode);

struct ContactClassification {
  double openForceFraction = 0.01;  ///< of m g: "unloaded" in every acceptance check
  double slipSpeed = 1e-3;          ///< [m/s]
  double liftOffGap = 0.005;        ///< [m]: an open interval counts as a lift-off once the gap exceeds this
};

/// The mode of one contact over one step: from its world force and velocity, the ground normal,
/// the cone solver's regime when there is one, and the open threshold [N].
ContactMode contactMode(const Vec3& force, const Vec3& velocity, const Vec3& normal,
                        std::optional<ContactRegime> regime, double openForce,
                        const ContactClassification& classification);

struct Plan {
  double dt = 0.0;                          ///< [s]
  /// The stepper's contact model: mu, the coefficients of (2), drift compensation, the ground,
  /// friction model (cone-solver settings are not part of plan.json).
  ContactOptions contact;
  std::vector<Eigen::VectorXd> q, v;        ///< N + 1 states
  std::vector<Eigen::VectorXd> u;           ///< N applied torques (after saturation) [N m]
  std::vector<Eigen::VectorXd> control;     ///< N optimizer controls (before saturation)
  std::vector<Matrix3X> contactPositions;   ///< N + 1: sphere centres at the states [m]
  std::vector<Matrix3X> contactForces;      ///< N: ground force on each contact over the step [N], world
  std::vector<Matrix3X> contactVelocities;  ///< N: contact-point velocity after the step [m/s], world
  std::vector<Matrix3X> contactNormals;     ///< N: ground normal at the step's midpoint, world
  std::vector<Eigen::VectorXd> gaps;        ///< N: gap at the step's midpoint [m]
  /// N: each contact's Coulomb coefficient over the step [-], as the step took it at its midpoint
  /// (StepperData::mu: a friction patch's, else the contact options' mu).
  std::vector<Eigen::VectorXd> friction;
  std::vector<std::vector<ContactMode>> modes;  ///< N x ncontacts
  std::vector<StepStatus> status;           ///< N
  /// N gains on the applied torque (nu x 2 nv), or none: the optimizer's feedback policy around
  /// this plan (solver/feedback_policy.hpp) mapped through the input saturation,
  /// feedback[n] = diag(d u_hat / d u at control[n]) K_n, so that the torque the plan's policy
  /// applies at the deviation dx = x (-) x_ref is u[n] + feedback[n] dx to first order.
  std::vector<Eigen::MatrixXd> feedback;
  int knots() const { return static_cast<int>(u.size()); }
};

/// The first step (or knot) at which the plan holds a non-finite number, or -1 when it holds none.
int firstNonFiniteStep(const Plan& plan);

/// Simulates `controls` from x0 with `stepper` and records everything above; with `gains` (the
/// policy's K_n on the controls, one per control, nu x 2 nv) also the feedback.
Plan rolloutPlan(const Stepper& stepper, const Eigen::VectorXd& x0, const std::vector<Eigen::VectorXd>& controls,
                 const ContactClassification& classification = {}, std::span<const Eigen::MatrixXd> gains = {});

/// One interval during which a contact point is open and rises above liftOffGap.
struct LiftOff {
  int contact = 0;
  double start = 0.0, end = 0.0;  ///< [s]
  double clearance = 0.0;         ///< max gap during the interval [m]
};

struct PlanMetrics {
  Vec3 baseDisplacement = Vec3::Zero();  ///< final - initial base position, world [m]
  double baseYaw = 0.0;                  ///< heading change [deg]
  std::vector<LiftOff> liftOffs;
  std::vector<int> liftOffCount;         ///< per contact point
  std::vector<double> maxClearance;      ///< per contact point: max gap over the plan [m]
  std::vector<double> slipDistance;      ///< per contact point: sum of |v_t| dt over loaded steps [m]
  double totalSlipDistance = 0.0;        ///< [m]
  /// Slip distance of contacts carrying more than 10% of the body weight while moving faster than 1 cm/s.
  double loadedSlipDistance = 0.0;       ///< [m]
  int loadedFootSteps = 0;               ///< contact-steps not open
  int slidingFootSteps = 0;              ///< of those, in mode Slip
  int longestFlight = 0;                 ///< most consecutive steps with every contact open
  /// max (|F_t| - mu_i F_n)+ [N], mu_i the contact's Coulomb coefficient over the step (Plan::friction)
  double maxConeViolation = 0.0;
  double maxPenetration = 0.0;           ///< max (-gap)+ [m]
  double comCopDeviation = 0.0;          ///< integral of |COM_xy - COP_xy| dt over loaded steps [m s]
};

PlanMetrics computeMetrics(const Model& model, const Plan& plan, const ContactClassification& classification = {});

}  // namespace glissade
