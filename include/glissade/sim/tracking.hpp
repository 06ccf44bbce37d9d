#pragma once
// Physical consistency of a plan (paper II-C, III-D, Table I, Fig. 8): the plan executed open loop
// by the tracking controller (sim/tracking_controller.hpp) on a plant (sim/plant.hpp), and how
// well the execution follows it. `glissade track` is this plus file handling (docs/tracking.md).
//
// Execution
//   The plant starts at the plan's initial state x[0]. Every control period T (engine mujoco:
//   1 / rate, rate * dt an integer; engine internal: the plan's dt) the controller reads the state,
//   computes the torque at the current plan time and holds it, clipped at the effort limits, for T.
//   Feedback (TrackingFeedback):
//     JointPd  the paper's controller (sim/tracking_controller.hpp): planned torque plus a joint PD
//              on the interpolated joint references; no base feedback;
//     Policy   the optimizer's feedback policy (Plan::feedback, solver/feedback_policy.hpp) on the
//              whole state, base included: tau = u[n] + feedback[n] (x (-) x_ref(t)), x_ref the
//              plan's states interpolated on the manifold, feedback[n] held over plan step n.
//   With loops K > 1 the plan is replayed K times back to back: the joint references and torques
//   repeat, and loop k is compared with the plan moved to the base pose the loop started from
//   (horizontal position and heading). With JointPd that changes only what the execution is
//   compared with; with Policy the policy's reference states are moved the same way, so the base
//   feedback acts relative to where the loop started. The run stops at the end of the plan step in which the robot fell, and
//   immediately if the simulation breaks down.
//
// Task metric (Table I): the forward displacement (along the initial heading) or the turned angle
// (heading change, unwrapped), executed vs planned, relative error |executed - planned| / |planned|.
// Auto picks the turned angle when the plan turns: |planned yaw| [rad] * l >= turnRatio * |planned
// horizontal displacement|, l = the contact points' mean horizontal distance from the base origin at the
// plan's start (the distance they travel when the robot turns vs when it translates).
// Over K loops the planned value is the plan's motion composed K times.
//
// Joint tracking: |q_ref - q| of every joint at every control tick and at the end (Fig. 8).
// Fall: base height above the ground below minHeightFraction of the plan's lowest, or tilt (angle
// of the base z axis from the vertical) above maxTilt, at any control tick.
// Contact forces: the normal force (along the ground normal) of every plan step, planned vs
// executed (the plant's force averaged over the step).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glissade/contact/contact_model.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/result_files.hpp"
#include "glissade/model/model.hpp"
#include "glissade/problem/plan.hpp"
#include "glissade/sim/mujoco_plant.hpp"
#include "glissade/sim/tracking_controller.hpp"
#include "glissade/sim/tracking_metrics.hpp"

namespace glissade {

enum class TrackingEngine { Mujoco, Internal };
enum class TaskMetric { Auto, Displacement, Yaw };
const char* toString(TrackingEngine engine);  ///< "mujoco" | "internal"
const char* toString(TaskMetric metric);      ///< "auto" | "displacement" | "yaw"

/// When the execution counts as a fall (checked at every control tick).
struct FallBounds {
  double minHeightFraction = 0.5;  ///< of the plan's lowest base height above the ground, in (0, 1]
  double maxTilt = 45.0;           ///< [deg], in (0, 180)
};

enum class TrackingFeedback { JointPd, Policy };
const char* toString(TrackingFeedback feedback);  ///< "joint_pd" | "policy"

struct TrackingOptions {
  TrackingEngine engine = TrackingEngine::Mujoco;
  TrackingFeedback feedback = TrackingFeedback::JointPd;  ///< Policy needs a plan with feedback gains
  double rate = 400.0;        ///< control rate of the mujoco engine [Hz]; rate * plan dt must be an integer
  TrackingGains gains;        ///< JointPd: nu entries each; empty kp and kd: TrackingGains::derived(model, control rate)
  int loops = 1;              ///< replays of the plan, >= 1
  TaskMetric metric = TaskMetric::Auto;
  double turnRatio = 0.25;    ///< of the Auto rule (top of this file), > 0
  FallBounds fall;
  MujocoPlantSettings mujoco;             ///< plant of the mujoco engine (mu is the plan's)
  // The internal engine steps with the plan's contact model (Plan::contact, recorded in plan.json).
  ContactClassification classification;  ///< contact modes of the executed trajectory
};

/// Control periods per plan step for `rate` [Hz] and step `dt` [s]: rate * dt when it is an
/// integer >= 1 (to 1e-9 relative), else none.
std::optional<int> controlTicksPerStep(double rate, double dt);

/// The rate [Hz] at which a plan of step `dt` is executed: options.rate with the mujoco engine,
/// 1 / dt with the internal one (it steps at the plan's knots).
double trackingControlRate(const TrackingOptions& options, double dt);

/// Throws InputError naming `file` and the key when `plan` does not belong to `model` (vector
/// sizes of q, v, u, control, gaps, contact forces) or is not a usable plan (non-finite, non-unit
/// quaternion), or, for `feedback` Policy, has no feedback gains (key "feedback").
void checkPlanFits(const Model& model, const Plan& plan, const std::string& file,
                   TrackingFeedback feedback = TrackingFeedback::JointPd);

/// Base motion over a stretch of time, in the frame of its start: the position change rotated by
/// minus the initial heading (x forward, y left, z up) [m] and the heading change, unwrapped [deg].
struct BaseMotion {
  Vec3 displacement = Vec3::Zero();
  double yaw = 0.0;
};

/// The base motion from knot `from` to knot `to` of the configurations q (to >= from).
BaseMotion baseMotion(const std::vector<Eigen::VectorXd>& q, int from, int to);

/// `motion` repeated `times` times, each time from the pose the previous one ended at.
BaseMotion repeatMotion(const BaseMotion& motion, int times);

/// The task metric for `plan` under `options` (options.metric unless Auto; the rule above).
TaskMetric chooseTaskMetric(const Model& model, const Plan& plan, const TrackingOptions& options);

/// Height of the base origin above the ground below it [m] (Ground::height) and tilt of the base z
/// axis from the vertical [deg] at configuration q (the first nq entries; a state x = (q, v) may
/// be passed). The one rule of fall detection (tracking and MPC).
struct BasePosture {
  double height = 0.0;
  double tilt = 0.0;
};
BasePosture basePosture(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const Ground& ground);

/// Completes an executed trajectory that has states, dt, the contact model (its ground) and
/// per-step contact forces with contact positions, velocities, gaps, normals, friction
/// coefficients and contact modes (the definitions of TrackingReport::executed).
void addContactKinematics(const Model& model, const ContactClassification& classification, Plan& p);

struct LoopReport {
  BaseMotion planned, executed;
  std::optional<double> relativeError;  ///< of the task metric over this loop
};

struct TaskReport {
  TaskMetric metric = TaskMetric::Displacement;  ///< the metric used (never Auto)
  bool forced = false;                           ///< chosen by the options rather than by the rule
  double planned = 0.0, executed = 0.0;          ///< forward displacement [m] or turned angle [deg]
  std::optional<double> relativeError;           ///< none when planned is 0
  BaseMotion plannedTotal, executedTotal;        ///< over all loops, from the initial pose
  std::vector<LoopReport> loops;                 ///< the loops that were completed
  /// Turning plans (metric yaw): the circle the base traces when the motion is repeated. Planned:
  /// repetitionCircle of the plan's start and end. Executed: the same of the one loop, or the
  /// least-squares circle through the base positions at the loop boundaries for two loops or more.
  std::optional<Circle> plannedCircle, executedCircle;
};

struct ContactForceReport {
  std::string contact;
  double rmsError = 0.0;                    ///< of the normal force [N]
  std::optional<double> correlation;        ///< Pearson, planned vs executed normal force
  double plannedMean = 0.0, executedMean = 0.0;  ///< [N]
  double plannedPeak = 0.0, executedPeak = 0.0;  ///< [N]
  /// Fraction of the steps where both agree on loaded vs unloaded (classification.openForceFraction).
  double contactAgreement = 0.0;
  /// Fraction of the planned normal impulse applied while the planned gap exceeds
  /// classification.liftOffGap: support from a contact above the ground, which the planner's
  /// complementarity correction (2) allows and a hard-contact plant cannot give.
  double plannedAtDistance = 0.0;
};

struct TrackingReport {
  TrackingEngine engine = TrackingEngine::Mujoco;
  double controlRate = 0.0;  ///< [Hz]
  double timestep = 0.0;     ///< simulation step [s]
  int loops = 1;
  TrackingFeedback feedback = TrackingFeedback::JointPd;
  TrackingGains gains;       ///< of JointPd (empty with Policy)
  bool completed = false;    ///< ran to the end of the last loop
  bool fell = false;
  std::optional<double> fallTime;  ///< [s] first tick out of bounds
  std::string fallReason;          ///< "base height" | "tilt" (empty when it did not fall)
  bool diverged = false;           ///< the simulation broke down
  double fallHeight = 0.0;         ///< the base height bound used [m]
  double minBaseHeight = 0.0;      ///< lowest base height above the ground [m]
  double maxTilt = 0.0;            ///< [deg]
  TaskReport task;
  ErrorStatistics joints;                ///< |q_ref - q| over every joint and tick [rad]
  std::vector<ErrorStatistics> perJoint; ///< nu
  std::vector<ContactForceReport> contacts;
  double saturatedFraction = 0.0;  ///< of the control ticks where clipping changed a torque
  /// The execution in plan layout: states at the plan's knots (K N + 1 of them; fewer after a
  /// fall), per step the mean applied (u) and commanded (control) torques and the mean contact
  /// forces; contact positions, velocities (sphere centres, after the step), gaps and normals (at
  /// the midpoint q (+) dt/2 v, from the plan's ground) and contact modes computed from them with
  /// our kinematics.
  Plan executed;

  /// The work failed (exit code 1 of `glissade track`).
  bool failed() const { return fell || diverged; }
};

/// Executes `plan` on `model` (the plan's robot: checkPlanFits). Throws std::invalid_argument for
/// out-of-range options or Policy feedback with a plan without gains, and MujocoLoadError when
/// MuJoCo rejects the model.
TrackingReport trackPlan(const Model& model, const Plan& plan, const TrackingOptions& options = {});

/// Where the outputs came from, for the JSON header.
struct TrackingSource {
  std::string planFile;   ///< the plan as given
  PlanInfo plan;          ///< its scenario and robot file
};

/// tracking.json (layout in docs/tracking.md).
std::string trackingToJson(const Model& model, const TrackingReport& report, const TrackingSource& source);

/// DIR/tracking.json and DIR/trajectory.json (the executed Plan, io/plan_io.hpp layout), to
/// commit together (io/result_files.hpp).
ResultFiles trackingResultFiles(const std::string& directory, const Model& model, const TrackingReport& report,
                                const TrackingSource& source);

}  // namespace glissade
