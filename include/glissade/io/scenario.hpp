#pragma once
// Scenario files: everything one optimization needs, in YAML (scenarios/*.yaml). Schema (every
// key is checked: unknown keys and wrong types are InputErrors naming file, key and expectation):
//
//   name: emerging_gait                  # optional; default: the file name without extension (<= kMaxNameBytes)
//   robot: ../models/anymal/anymal.yaml  # robot YAML, relative to this file
//   horizon: 2.0                         # [s] > 0; N = round(horizon / dt) knots, 1 to kMaxKnots
//   dt: 0.01                             # [s] > 0, default 0.01
//   mu: 0.7                              # friction coefficient > 0, default 0.7
//   contact:                             # optional: eq. (2) coefficients and drift compensation
//     {c1: 8, c2: 20, c3: 10, drift_compensation: true,   # c2 [1/m] and c3 [kg] default to the
//                                        # robot's (problem/contact_coefficients.hpp; ANYmal: 20, 10)
//      ground_height: 0.0,               # the flat ground z = h (contact/flat_ground.hpp) [m]
//                                        # (default 0; or a terrain, below)
//      friction: relaxed,                # relaxed (the paper's convex problem (1), default) or
//                                        # coulomb (exact Coulomb friction, contact/cone_qp.hpp)
//      solver: {tolerance: 1e-11, max_iterations: 50}}
//   input_saturation: true               # eq. (7), default true
//   initial_state:                       # optional; default: the robot's nominal pose at rest
//     {base_position: [x, y, z], base_yaw: deg, joints: {name: rad},          # joints within their limits
//      base_pitch: deg (in [-90, 90], about world y before the yaw: the base orientation is
//        R_z(yaw) R_y(pitch) R_nominal; a negative pitch raises the nose, e.g. on a slope),
//      base_linear_velocity: [3] (base frame), base_angular_velocity: [3], joint_velocities: {name: rad/s}}
//     (the limits on these values, and on the contact coefficients, are below: kMaxDistanceInRobotSizes ...)
//   initial_guess: gravity_compensation  # or zero (paper III-A), or balance (io/optimization.hpp)
//   length_unit: m                       # or leg_length: the costs' lengths (base displacements,
//                                        # contact heights, clearances; linear velocity commands
//                                        # per second) in the robot's leg length (Model::legLength),
//                                        # so one file serves robots of any size
//   weight_unit: si                      # or robot: every cost weight per robot unit of its
//                                        # residual (lengths in leg lengths L, velocities in
//                                        # sqrt(g L) and sqrt(g / L), torques in m g L; WeightUnits,
//                                        # problem/cost_registry.hpp), so one file's weights serve
//                                        # robots of any mass and size; the solver's
//                                        # regularizations stay in SI (cost / (N m)^2)
//   costs:                             # cost terms by key (problem/cost_registry.hpp), in file order;
//                                      # each term reports its value under its name
//     regularization: WEIGHTS           # running (x - x_nom)^T Q (x - x_nom), x_nom = initial pose at rest
//     input: w | {joint pattern: w}     # R (diagonal), on the controls before saturation
//     goal:                             # final (x - x_goal)^T R_f (x - x_goal)
//       base_displacement: [dx, dy, dz] # [length_unit], world frame, from the initial base position (default 0)
//       base_yaw: deg                   # turn from the initial heading (default 0)
//       weights: WEIGHTS
//     references:                       # time-activated terms a[n] (x - x_ref[n])^T Q_a (...)
//       - {name: ..., windows: [[t0, t1], ...] (s),
//          joints: {joint: rad}, weight: w, joint_velocity_weight: w   # joint targets (weights on them)
//          base_displacement: [3], base_yaw: deg, weights: WEIGHTS}     # and/or a base pose target
//         x_ref is x_nom with the listed joints and base pose replaced.
//     foot_heights:                     # time-activated w (z_c - h)^2 of a contact sphere's centre
//       - {name: ..., contact: LF (or foot: LF), height: m, weight: w, windows: [[t0, t1], ...]}
//     joint_limits: {weight: w, margin: rad}     # optional penalties (bounds activation)
//     torque_limits: {weight: w, fraction: f}
//     base_velocity:                    # commanded base twist in the heading frame (terms/base_velocity_term.hpp)
//       - {name: walk, linear: [vx, vy, vz], angular: [wx, wy, wz], weights: {linear: [3], angular: [3]},
//          windows: [[t0, t1], ...]}
//     foot_clearance:                   # swing-foot clearance (terms/foot_clearance_term.hpp)
//       {clearance: m, weight: w, contacts: [LF, ...], windows: [[t0, t1], ...]}
//     friction_power:                   # power of the friction forces (terms/friction_power_term.hpp)
//       {weight: w, contacts: [LF, ...], windows: [[t0, t1], ...]}
//     Time windows are in absolute time (knot n at t0 + n dt; t0 = 0 offline, advanced by the MPC).
//     Term names are unique within the running and within the terminal costs.
//   solver: {max_iterations, threads, cost_tolerance, expected_decrease_tolerance,
//            regularization_initial, regularization_min, regularization_max, line_search_trials,
//            stationary_window, stationary_tolerance, control_step_tolerance,
//            policy_regularization}   (solver/ilqr.hpp)
//   mpc:                                 # optional: receding-horizon settings (glissade mpc, mpc/mpc.hpp)
//     update_period: 0.01                # [s] between solver updates, a multiple of dt and of 1/plant_rate, <= 10 s
//     plant_rate: 400                    # [Hz] control rate of the simulated robot, in [1, 1e5]
//     iterations_per_update: 1           # solver iterations per update, in [1, 100]
//     delay: 0                           # [s] from a measurement to its plan acting (<= 10 s), or
//                                        # `measured`: the update's compute time (mpc_simulation.hpp)
//     duration: 5.0                      # [s] > 0 simulated, <= 3600 s and <= 1e7 ticks at plant_rate
//     disturbances:                      # external forces on the base (world frame, at the base
//       - {force: [0, 80, 0], start: 1.0, duration: 1.0}   # body's COM): [N], [s] >= 0, [s] > 0
//   terrain:                             # optional: slopes, boxes, heightfields and friction
//     {planes, boxes, heightfields, patches}   # patches (io/terrain_reader.hpp, contact/terrain.hpp)
//                                        # instead of the flat ground
//
//   WEIGHTS (each optional, default 0): base_position [3], base_orientation [3] (roll, pitch,
//   yaw components of the log error), base_linear_velocity [3], base_angular_velocity [3],
//   joint_position and joint_velocity: a number for every joint or a mapping from joint names or
//   patterns to numbers ("*_HFE", "LF_*", "*"; later entries override earlier ones).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "glissade/model/model.hpp"
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/solver/ilqr.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

/// A disturbance for MPC: a constant external force on the base over a time window.
struct BaseDisturbance {
  Vec3 force = Vec3::Zero();  ///< [N], world frame, at the base body's centre of mass (sim/plant.hpp)
  double start = 0.0;         ///< [s]
  double duration = 0.0;      ///< [s]
};

/// Limits on the work an input may ask for, checked at every boundary that takes these values
/// (scenario keys and command-line flags), each failure an InputError naming the key or flag.
inline constexpr int kMaxKnots = 100000;             ///< time steps of a horizon
inline constexpr int kMaxThreads = 1024;             ///< solver threads
inline constexpr int kMaxIterations = 100000;        ///< solver iterations of one run
inline constexpr double kMaxPlantRate = 1e5;         ///< [Hz] simulated control rate
inline constexpr double kMaxUpdatePeriod = 10.0;     ///< [s] between MPC updates
inline constexpr double kMaxSimulatedTime = 3600.0;  ///< [s] of a simulated run (MPC, tracking)
inline constexpr double kMaxPlantTicks = 1e7;        ///< control ticks of a simulated run

/// Limits on values that no type check bounds: each keeps a run's numbers within what the
/// dynamics, the contact solver and the outputs represent (beyond them a run diverges, overflows
/// or means nothing), and the parser refuses what is past them, naming the key. A limit with a
/// unit is derived from the robot: its size L [m] (robotSize below), its mass m [kg], its weight
/// m |g| [N], its joint limits. Every number is also at most kMaxInputMagnitude and every name at
/// most kMaxNameBytes (io/yaml_reader.hpp).
inline constexpr double kMaxDistanceInRobotSizes = 1e4;   ///< initial_state.base_position entries and
                                                          ///< contact.ground_height: |x| <= 1e4 L
inline constexpr double kMaxBaseSpeedInRobotSizes = 100;  ///< initial_state.base_linear_velocity: |v| <= 100 L/s
inline constexpr double kMaxBaseAngularSpeed = 100.0;     ///< [rad/s] initial_state.base_angular_velocity: |w|
inline constexpr double kMaxYawDegrees = 360.0;           ///< [deg] |initial_state.base_yaw|
inline constexpr double kJointLimitTolerance = 1e-6;      ///< [rad or m] initial_state.joints lie within the
                                                          ///< robot's position limits widened by this;
                                                          ///< initial_state.joint_velocities within its velocity limits
inline constexpr double kMinFriction = 1e-3;              ///< Coulomb coefficients (mu, terrain patches' mu,
inline constexpr double kMaxFriction = 10.0;              ///< plans' friction) lie in [1e-3, 10]
inline constexpr double kMaxContactExponent = 50.0;       ///< |contact.c1| (eq. (2): exp(50) ~ 5e21 already
                                                          ///< spans the correction from contact to flight)
inline constexpr double kMaxContactSharpness = 1e6;       ///< contact.c2 <= 1e6 / L [1/m] (the switch of eq. (2)
                                                          ///< no narrower than a millionth of the robot)
inline constexpr double kContactMassRatio = 1e6;          ///< contact.c3 in [m / 1e6, 1e6 m] [kg]
inline constexpr double kMaxPushInRobotWeights = 100.0;   ///< mpc.disturbances[i].force: |F| <= 100 m |g|; its
                                                          ///< start and duration at most kMaxSimulatedTime
// solver: regularization_min <= regularization_max and regularization_initial <= regularization_max.

/// The robot's size L [m]: the longest chain of joint placements, prismatic travel, contact
/// offsets and radii from the base origin (no point of the robot is further from it in any pose),
/// and at least the nominal base height and 1 mm.
double robotSize(const Model& model);

/// Empty if `duration` [s] at `rate` [Hz] is simulated work within the limits above; otherwise
/// what is expected, for the message of the key or flag that set it.
std::string simulatedWorkProblem(double duration, double rate);

inline constexpr int kMaxIterationsPerUpdate = 100;      ///< mpc.iterations_per_update
/// Receding-horizon settings (scenario key `mpc`).
struct MpcSettings {
  bool present = false;       ///< the scenario has an `mpc` section
  double updatePeriod = 0.01; ///< [s] between solver updates, a multiple of the plant period and of dt
  int iterationsPerUpdate = 1; ///< solver iterations per update, in [1, kMaxIterationsPerUpdate]
  double delay = 0.0;         ///< [s] in [0, kMaxUpdatePeriod]: a new plan acts this long after its measurement
  bool measuredDelay = false; ///< the delay is each update's own compute time (overrides `delay`)
  double plantRate = 400.0;   ///< [Hz]
  double duration = 5.0;      ///< [s] simulated
  std::vector<BaseDisturbance> disturbances;
};

struct Scenario {
  std::string file;                    ///< path as given
  std::string name;
  std::string robotFile;               ///< resolved path of the robot YAML
  std::shared_ptr<const Model> model;
  double horizon = 0.0;                ///< [s]
  int knots = 0;                       ///< N
  StepperOptions stepper;
  Eigen::VectorXd x0;                  ///< initial state (nq + nv)
  InitialGuess initialGuess = InitialGuess::GravityCompensation;
  ScenarioCosts costs;                 ///< running and terminal cost stacks
  SolverOptions solver;
  MpcSettings mpc;
};

/// A "key=value" override of a scenario entry (dotted key, YAML value), as `glissade sweep --set`
/// and the CLI flags use them. A numeric part indexes an existing list entry
/// (costs.references.0.weight).
using ScenarioOverride = std::pair<std::string, std::string>;

/// Loads and validates a scenario; overrides are applied to the YAML before validation (missing
/// intermediate mappings are created). Cost entries are parsed by the types of `registry` (the
/// built-in ones by default). Throws InputError.
Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});
Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides,
                      const CostTermRegistry& registry);

}  // namespace glissade
