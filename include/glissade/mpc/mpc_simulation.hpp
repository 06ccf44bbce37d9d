#pragma once
// `glissade mpc`: a scenario's robot driven by the receding-horizon controller (mpc/mpc.hpp) on a
// plant (sim/plant.hpp), with base disturbances, and how well it rejects them (docs/mpc.md).
//
// Set-up: the scenario's problem (io/optimization.hpp: scenarioProblem) with drift compensation
// off; a full solve from the scenario's initial state x0 at time 0 and its initial guess gives the
// first policy (not timed as an update). The costs' time windows are in absolute time: the
// controller advances the problem's start time with every update (mpc/mpc.hpp), so a window
// [1, 2) s acts on the knots of every update that fall in it.
//
// Loop, in simulated time; plant period T = 1 / plantRate, update period P (mpc settings):
//   at t_k = k P, k = 0, 1, ...:  measure x = plant state; update(x, knots since the last update);
//   then for the P / T plant ticks j: base force = sum of the disturbances active at t_k + j T
//   (start <= t < start + duration), u = control(j T, x_measured), tau = clip(u_hat(u)) (the
//   saturation (7) when the scenario saturates its inputs, then the tracking controller's
//   clipping to the effort limits), plant advance.
// Delay (mpc.delay, default 0): the plan of the update at t_k acts from t_k + delay, rounded up to
// a plant tick, with the delay fixed or the update's own measured compute time (`measured`);
// until then the plant runs on the previous policy (its law at the time since its own
// measurement), never waiting. A plan still pending at the next slot t_k' drops that slot's update
// (counted as dropped, no iteration), so an update that takes longer than P delays the next one
// instead of stalling the plant; the next update then shifts the policy by the knots elapsed
// since the last one. With delay 0 the new policy acts from t_k, as if computed in no time.
// Whether the loop would keep up on this machine is judged from the compute times: realtime share
// = fraction of the updates run whose compute time is <= P; it keeps up when that share is >= 95%
// (the bar).
// Fall (checked at every tick, sim/tracking.hpp FallBounds): base height above the ground below
// minHeightFraction of the initial one, or tilt above maxTilt; the run stops at the end of that
// update, and at once when the simulation breaks down.
//
// Executed trajectory (plan.json layout, dt = P): the states at the update times, per update the
// mean applied torque (u), the mean control before saturation (control) and the plant's mean
// contact forces; contact kinematics and modes as in tracking (addContactKinematics).
//
// Recovery metrics, from the base position p at the update times (p0: the initial one):
//   deviation(t) = |p(t) - p0|; peak = its maximum, at the peak time;
//   release = the end of the last disturbance; recovery time = the first update time >= release
//     after which the deviation stays <= recoveryTolerance, minus release (none if never);
//   overshoot = max after release of (-(p - p0) . e)+, e = the unit direction of the peak
//     deviation (how far the base swings past the nominal position), also as a fraction of peak;
//   drift = deviation at the end.
// Contact load: per contact point, the longest run of consecutive updates with the normal force
// below classification.openForceFraction of the body weight, executed (plant, mean over the
// update) and planned (the policy's first step after the update).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glissade/io/result_files.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc.hpp"
#include "glissade/problem/plan.hpp"
#include "glissade/sim/mujoco_plant.hpp"
#include "glissade/sim/tracking.hpp"
#include "glissade/sim/tracking_metrics.hpp"

namespace glissade {

/// One update as recorded.
struct MpcUpdateRecord {
  int index = 0;
  double time = 0.0;                ///< t_k [s]
  MpcUpdate update;
  Matrix3X plannedContactForces;    ///< 3 x nc [N], world: the policy's first step
  Matrix3X plannedContactNormals;   ///< 3 x nc: the ground normals of that step
  Vec3 baseForce = Vec3::Zero();    ///< disturbance at t_k [N]
  bool dropped = false;             ///< no update in this slot: the last one's plan was still pending (update: empty)
  /// The measured base twist in the heading frame at t_k (problem/terms/base_velocity_term.hpp
  /// headingFrameTwist) and the base-velocity command active then (activeVelocityCommand), if any.
  Vec6 baseTwist = Vec6::Zero();
  std::optional<Vec6> command;
  double deviation = 0.0;           ///< |p(t_k) - p0| [m]
};

struct MpcRunOptions {
  TrackingEngine engine = TrackingEngine::Mujoco;  ///< internal: StepperPlant at the plant period
  double duration = -1.0;           ///< [s] simulated; < 0: the scenario's mpc.duration
  int threads = -1;                 ///< solver threads; < 0: the scenario's solver.threads
  FallBounds fall;
  MujocoPlantSettings mujoco;       ///< ground height is the scenario's
  ContactClassification classification;
  double recoveryTolerance = 0.01;  ///< [m], > 0
  std::function<void(const MpcUpdateRecord&)> progress;  ///< called after every update
};

struct RecoveryReport {
  double tolerance = 0.0;           ///< [m] of the recovery time
  double peakDeviation = 0.0;       ///< [m]
  double peakTime = 0.0;            ///< [s]
  double drift = 0.0;               ///< final deviation [m]
  std::optional<double> release;    ///< [s] end of the last disturbance
  std::optional<double> recoveryTime;  ///< [s] after release
  double overshoot = 0.0;           ///< [m]
  double overshootFraction = 0.0;   ///< of peakDeviation (0 when the peak is 0)
};

struct ComputeReport {
  ErrorStatistics ms;               ///< compute time per update [ms] (median, p95, max, ...)
  int overruns = 0;                 ///< updates longer than the period
  double realtimeShare = 0.0;       ///< updates within the period / updates
  bool keptUp = false;              ///< realtimeShare >= 0.95
};

struct ContactLoadReport {
  std::string contact;
  double minNormalForce = 0.0;      ///< executed [N]
  int longestUnloaded = 0;          ///< executed, consecutive updates
  int plannedLongestUnloaded = 0;   ///< planned, consecutive updates
};

struct MpcReport {
  TrackingEngine engine = TrackingEngine::Mujoco;
  double plantRate = 0.0, updatePeriod = 0.0, duration = 0.0;  ///< [Hz], [s], [s] requested
  double horizon = 0.0, dt = 0.0;   ///< [s]
  int knots = 0, threads = 1;
  int iterationsPerUpdate = 1;
  double delay = 0.0;               ///< [s] (settings; see the loop above)
  bool measuredDelay = false;
  SolverStatus initialStatus = SolverStatus::IterationLimit;
  int initialIterations = 0;
  double initialSolveSeconds = 0.0;
  bool completed = false, fell = false, diverged = false;
  std::optional<double> fallTime;
  std::string fallReason;
  std::vector<MpcUpdateRecord> updates;
  int failedUpdates = 0;            ///< updates whose iteration failed (policy kept)
  int droppedUpdates = 0;           ///< slots without an update: the previous plan was still pending
  double saturatedFraction = 0.0;   ///< of the ticks where clipping changed a torque
  Plan initialPlan;  ///< the first solve's plan from the initial state (what the loop starts from)
  Plan executed;
  RecoveryReport recovery;
  ComputeReport compute;
  std::vector<ContactLoadReport> contacts;

  bool failed() const { return fell || diverged; }
};

/// Runs the loop above. Throws std::invalid_argument for out-of-range options, std::runtime_error when the first solve fails,
/// and MujocoLoadError when MuJoCo rejects the model.
MpcReport runMpc(const Scenario& scenario, const MpcRunOptions& options = {});

/// The recovery metrics (above) of base positions sampled every `period` from t = 0.
RecoveryReport recoveryMetrics(const std::vector<Vec3>& basePositions, double period, const Vec3& nominal,
                               std::optional<double> release, double tolerance);

/// Longest run of consecutive true values.
int longestRun(const std::vector<bool>& flags);

/// DIR/mpc.json: the executed trajectory in plan.json layout plus "mpc": per-update arrays (time,
/// compute_ms, cost, status, adopted, step, line_search_trials, base_force, deviation,
/// planned_contact_forces [nc][3]). DIR/plan.json: the first solve's plan (initialPlan), so that
/// `glissade report DIR` shows it with the executed motion overlaid. DIR/summary.json: settings,
/// recovery, compute-time quantiles, realtime share, contact loads, fall. To commit
/// (io/result_files.hpp) with the report.
ResultFiles mpcResultFiles(const std::string& directory, const Scenario& scenario, const MpcReport& report);
std::string mpcSummaryToJson(const Scenario& scenario, const MpcReport& report);

}  // namespace glissade
