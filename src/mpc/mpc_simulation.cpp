#include "glissade/mpc/mpc_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/problem/terms/base_velocity_term.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "glissade/sim/stepper_plant.hpp"
#include "glissade/sim/tracking_controller.hpp"
#include "glissade/stepper/input_saturation.hpp"

namespace glissade {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MpcRunOptions: " + what);
}

// The number of whole `unit`s in `length` (both > 0), when it is an integer >= 1.
int wholeMultiple(double length, double unit, const char* what) {
  const double ratio = length / unit;
  const long rounded = std::lround(ratio);
  require(std::isfinite(ratio) && rounded >= 1 && std::abs(ratio - static_cast<double>(rounded)) <= 1e-9 * ratio,
          std::string(what));
  return static_cast<int>(rounded);
}

Vec3 activeForce(const std::vector<BaseDisturbance>& disturbances, double t) {
  constexpr double eps = 1e-9;  // tick times are sums of periods
  Vec3 force = Vec3::Zero();
  for (const BaseDisturbance& d : disturbances)
    if (t >= d.start - eps && t < d.start + d.duration - eps) force += d.force;
  return force;
}

ComputeReport computeReport(const std::vector<MpcUpdateRecord>& updates, double period) {
  ComputeReport c;
  std::vector<double> ms;
  int run = 0;
  for (const MpcUpdateRecord& r : updates) {
    if (r.dropped) continue;
    ++run;
    ms.push_back(r.update.computeMs);
    c.overruns += r.update.computeMs > 1e3 * period;
  }
  c.ms = summarize(std::move(ms));
  c.realtimeShare = run == 0 ? 0.0 : 1.0 - static_cast<double>(c.overruns) / run;
  c.keptUp = run > 0 && c.realtimeShare >= 0.95;
  return c;
}

std::vector<ContactLoadReport> contactLoads(const Model& model, const MpcReport& r, double openFraction) {
  const double open = openFraction * model.totalMass() * model.gravity().norm();
  std::vector<ContactLoadReport> contacts;
  const int S = r.executed.knots();
  for (int f = 0; f < model.ncontacts(); ++f) {
    ContactLoadReport c;
    c.contact = model.contact(f).name;
    c.minNormalForce = std::numeric_limits<double>::infinity();
    std::vector<bool> executed(S), planned(r.updates.size());
    for (int s = 0; s < S; ++s) {
      const double fn = r.executed.contactForces[s].col(f).dot(r.executed.contactNormals[s].col(f));
      executed[s] = fn < open;
      c.minNormalForce = std::min(c.minNormalForce, fn);
    }
    for (std::size_t k = 0; k < r.updates.size(); ++k)
      planned[k] = r.updates[k].plannedContactForces.col(f).dot(r.updates[k].plannedContactNormals.col(f)) < open;
    if (S == 0) c.minNormalForce = 0.0;
    c.longestUnloaded = longestRun(executed);
    c.plannedLongestUnloaded = longestRun(planned);
    contacts.push_back(c);
  }
  return contacts;
}

// The torque the plant applies for the policy's control u: saturation (7) when the problem
// saturates, then the tracking controller's clipping; true when clipping changed a torque.
bool appliedTorque(const Stepper& stepper, const Eigen::VectorXd& u, Eigen::VectorXd& uHat, Eigen::VectorXd& tau) {
  if (stepper.options().saturateInputs)
    saturateInput(u, stepper.model().effortLimit(), uHat);
  else
    uHat = u;
  return clipTorque(stepper.model(), uHat, tau);
}

// The policy's first step (xs[0], us[0]) re-simulated: contact forces [N] and normals, world
// (zero when the step fails: never a NaN in the outputs).
void plannedContacts(const Stepper& stepper, StepperData& data, const FeedbackPolicy& policy, Eigen::VectorXd& next,
                     Matrix3X& forces, Matrix3X& normals) {
  if (usable(stepper.step(data, policy.xs[0], policy.us[0], next))) {
    for (int i = 0; i < forces.cols(); ++i) {
      forces.col(i) = data.contacts[i].impulse / stepper.options().dt;
      normals.col(i) = data.contacts[i].normal;
    }
  } else {
    forces.setZero();
    normals.setZero();
    normals.row(2).setOnes();
  }
}

}  // namespace

int longestRun(const std::vector<bool>& flags) {
  int longest = 0, run = 0;
  for (const bool f : flags) {
    run = f ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

RecoveryReport recoveryMetrics(const std::vector<Vec3>& p, double period, const Vec3& nominal,
                               std::optional<double> release, double tolerance) {
  RecoveryReport r;
  r.tolerance = tolerance;
  r.release = release;
  if (p.empty()) return r;
  Vec3 peakOffset = Vec3::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = (p[k] - nominal).norm();
    if (d > r.peakDeviation) {
      r.peakDeviation = d;
      r.peakTime = k * period;
      peakOffset = p[k] - nominal;
    }
  }
  r.drift = (p.back() - nominal).norm();
  if (!release) return r;
  const std::size_t first = static_cast<std::size_t>(std::max(0.0, std::ceil(*release / period - 1e-9)));
  if (first >= p.size()) return r;
  // The last sample outside the tolerance; recovered from the sample after it.
  std::size_t recovered = first;
  for (std::size_t k = first; k < p.size(); ++k)
    if ((p[k] - nominal).norm() > tolerance) recovered = k + 1;
  if (recovered < p.size()) r.recoveryTime = std::max(0.0, recovered * period - *release);
  if (r.peakDeviation > 0.0) {
    const Vec3 e = peakOffset / r.peakDeviation;
    for (std::size_t k = first; k < p.size(); ++k) r.overshoot = std::max(r.overshoot, -(p[k] - nominal).dot(e));
    r.overshootFraction = r.overshoot / r.peakDeviation;
  }
  return r;
}

MpcReport runMpc(const Scenario& scenario, const MpcRunOptions& options) {
  const Model& model = *scenario.model;
  const MpcSettings& settings = scenario.mpc;
  const double duration = options.duration < 0.0 ? settings.duration : options.duration;
  require(std::isfinite(duration) && duration > 0.0, "duration must be > 0 s");
  require(options.recoveryTolerance > 0.0, "recoveryTolerance must be > 0 m");
  require(options.fall.minHeightFraction > 0.0 && options.fall.minHeightFraction <= 1.0,
          "fall.minHeightFraction must be in (0, 1]");
  require(options.fall.maxTilt > 0.0 && options.fall.maxTilt < 180.0, "fall.maxTilt must be in (0, 180) deg");
  const double period = settings.updatePeriod, tick = 1.0 / settings.plantRate, dt = scenario.stepper.dt;
  const int ticks = wholeMultiple(period, tick, "the update period must be a multiple of the plant period");
  const int shift = wholeMultiple(period, dt, "the update period must be a multiple of dt");
  const int updates = std::max(1, static_cast<int>(std::lround(duration / period)));
  const int nq = model.nq(), nv = model.nv(), nu = model.nu(), nf = model.ncontacts();

  Scenario planning = scenario;
  planning.stepper.contact.driftCompensation = false;  // paper II-E
  StageProblem problem = scenarioProblem(planning);
  const Stepper& stepper = problem.stepper();
  OptimizeOptions solverOverrides;
  solverOverrides.threads = options.threads;
  MpcController controller(problem, scenarioSolverOptions(planning, solverOverrides), settings.iterationsPerUpdate);

  MpcReport r;
  r.engine = options.engine;
  r.plantRate = settings.plantRate;
  r.updatePeriod = period;
  r.iterationsPerUpdate = settings.iterationsPerUpdate;
  r.delay = settings.delay;
  r.measuredDelay = settings.measuredDelay;
  r.duration = duration;
  r.horizon = scenario.horizon;
  r.dt = dt;
  r.knots = scenario.knots;
  r.threads = controller.solver().threads();
  {
    const StandingGuess guess = scenarioGuess(planning, problem);
    const auto start = std::chrono::steady_clock::now();
    r.initialStatus = controller.initialize(scenario.x0, WarmStart{guess.us, guess.xs, guess.Ks});
    r.initialSolveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.initialIterations = static_cast<int>(controller.solver().iterations().size());
    if (failed(r.initialStatus))
      throw std::runtime_error(std::string("the first solve failed: ") + toString(r.initialStatus));
    const std::span<const Eigen::VectorXd> us = controller.solver().us();
    r.initialPlan = rolloutPlan(stepper, scenario.x0, {us.begin(), us.end()});
  }

  std::unique_ptr<Plant> plant;
  const Ground& ground = *scenario.stepper.contact.ground;
  if (options.engine == TrackingEngine::Mujoco)
    plant = std::make_unique<MujocoPlant>(model, scenario.stepper.contact, tick, options.mujoco);
  else
    plant = std::make_unique<StepperPlant>(model, tick, scenario.stepper.contact);
  plant->reset(scenario.x0);
  const double fallHeight = options.fall.minHeightFraction * basePosture(model, scenario.x0, ground).height;

  // Everything the loop writes is sized here.
  Plan& ex = r.executed;
  ex.dt = period;
  ex.contact = planning.stepper.contact;  // the MPC model's contact options
  ex.q.assign(updates + 1, Eigen::VectorXd::Zero(nq));
  ex.v.assign(updates + 1, Eigen::VectorXd::Zero(nv));
  ex.u.assign(updates, Eigen::VectorXd::Zero(nu));
  ex.control.assign(updates, Eigen::VectorXd::Zero(nu));
  ex.contactForces.assign(updates, Matrix3X::Zero(3, nf));
  ex.status.assign(updates, StepStatus::Ok);
  MpcUpdateRecord blank;
  blank.plannedContactForces = Matrix3X::Zero(3, nf);
  blank.plannedContactNormals = Matrix3X::Zero(3, nf);
  r.updates.assign(updates, blank);
  std::vector<Vec3> basePositions(updates + 1, Vec3::Zero());
  Eigen::VectorXd control(nu), uHat(nu), tau(nu), x(nq + nv), next(nq + nv);
  StepperData stepperData = stepper.createData();
  long saturated = 0, total = 0;
  int done = 0;
  // The policy acting on the plant, planned from the measurement at update slot activeSlot; a
  // newer plan is pending from its measurement until `delay` has passed (none with delay 0).
  FeedbackPolicy active = controller.policy();
  FeedbackLaw law(problem);
  int activeSlot = 0, pendingSlot = 0, lastUpdate = 0;
  bool pending = false;
  double applyAt = 0.0;

  for (int k = 0; k < updates && !r.fell && !r.diverged; ++k) {
    const double tk = k * period;
    x = plant->state();
    ex.q[k] = x.head(nq);
    ex.v[k] = x.tail(nv);
    basePositions[k] = x.head<3>();
    MpcUpdateRecord& rec = r.updates[k];
    rec.index = k;
    rec.time = tk;
    if (pending) {
      rec.dropped = true;  // the previous update's plan is not acting yet: no update in this slot
      ++r.droppedUpdates;
    } else {
      rec.update = controller.update(x, shift * (k - lastUpdate));
      lastUpdate = k;
      const double delay = settings.measuredDelay ? 1e-3 * rec.update.computeMs : settings.delay;
      applyAt = tk + std::ceil(delay / tick - 1e-9) * tick;
      pending = true;
      pendingSlot = k;
    }
    plannedContacts(stepper, stepperData, controller.policy(), next, rec.plannedContactForces, rec.plannedContactNormals);
    rec.baseForce = activeForce(settings.disturbances, tk);
    rec.baseTwist = headingFrameTwist(model, x);
    rec.command = activeVelocityCommand(scenario.costs.running, tk);
    rec.deviation = (basePositions[k] - scenario.x0.head<3>()).norm();
    r.failedUpdates += !rec.dropped && !rec.update.adopted;
    if (options.progress) options.progress(rec);

    for (int j = 0; j < ticks; ++j) {
      const Eigen::VectorXd& xm = plant->state();
      const BasePosture posture = basePosture(model, xm, ground);
      if (!r.fell && (posture.height < fallHeight || posture.tilt > options.fall.maxTilt)) {
        r.fell = true;
        r.fallTime = tk + j * tick;
        r.fallReason = posture.height < fallHeight ? "base height" : "tilt";
      }
      if (pending && tk + j * tick >= applyAt - 1e-9 * tick) {
        active = controller.policy();
        activeSlot = pendingSlot;
        pending = false;
      }
      law.control(active, ((k - activeSlot) * period + j * tick) / dt, xm, control);
      saturated += appliedTorque(stepper, control, uHat, tau);
      ++total;
      plant->setBaseForce(activeForce(settings.disturbances, tk + j * tick));
      if (!plant->advance(tau)) {
        r.diverged = true;
        break;
      }
      ex.u[k] += tau / ticks;
      ex.control[k] += control / ticks;
      ex.contactForces[k] += plant->contactForces() / ticks;
    }
    if (r.diverged) break;
    done = k + 1;
  }
  if (!r.diverged) {
    ex.q[done] = plant->state().head(nq);
    ex.v[done] = plant->state().tail(nv);
    basePositions[done] = plant->state().head<3>();
  }
  // Keep the completed updates: all of them unless it fell or diverged (the states up to the
  // start of the update that broke down).
  const int states = done + 1;
  r.updates.resize(done);
  ex.q.resize(states);
  ex.v.resize(states);
  ex.u.resize(done);
  ex.control.resize(done);
  ex.contactForces.resize(done);
  ex.status.resize(done);
  basePositions.resize(states);
  r.completed = done == updates;
  r.saturatedFraction = total > 0 ? static_cast<double>(saturated) / total : 0.0;
  addContactKinematics(model, options.classification, ex);

  std::optional<double> release;
  for (const BaseDisturbance& d : settings.disturbances)
    release = std::max(release.value_or(0.0), d.start + d.duration);
  r.recovery = recoveryMetrics(basePositions, period, scenario.x0.head<3>(), release, options.recoveryTolerance);
  r.compute = computeReport(r.updates, period);
  r.contacts = contactLoads(model, r, options.classification.openForceFraction);
  return r;
}

namespace {

using json = nlohmann::ordered_json;

json vec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json finiteOrNull(double x) { return std::isfinite(x) ? json(x) : json(); }
json optionalNumber(const std::optional<double>& x) { return x && std::isfinite(*x) ? json(*x) : json(); }

json statistics(const ErrorStatistics& s) {
  return {{"samples", s.samples}, {"mean", s.mean}, {"median", s.median}, {"p75", s.p75},
          {"p95", s.p95},         {"max", s.max}};
}

}  // namespace

std::string mpcSummaryToJson(const Scenario& scenario, const MpcReport& r) {
  const Model& model = *scenario.model;
  json j;
  j["format"] = "glissade-mpc-summary-1";
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file;
  j["robot"] = model.name();
  j["engine"] = toString(r.engine);
  if (r.engine == TrackingEngine::Mujoco) j["mujoco_version"] = mujocoVersion();
  j["plant_rate"] = r.plantRate;
  j["update_period"] = r.updatePeriod;
  j["duration"] = r.duration;
  j["horizon"] = r.horizon;
  j["dt"] = r.dt;
  j["knots"] = r.knots;
  j["threads"] = r.threads;
  j["initial_solve"] = {{"status", toString(r.initialStatus)},
                        {"iterations", r.initialIterations},
                        {"wall_time", r.initialSolveSeconds}};
  j["updates"] = r.updates.size();
  j["failed_updates"] = r.failedUpdates;
  j["dropped_updates"] = r.droppedUpdates;
  j["delay"] = r.measuredDelay ? json("measured") : json(r.delay);
  j["completed"] = r.completed;
  j["fell"] = r.fell;
  j["diverged"] = r.diverged;
  j["fall"] = r.fell ? json{{"time", *r.fallTime}, {"reason", r.fallReason}} : json();
  const RecoveryReport& rec = r.recovery;
  j["recovery"] = {{"unit", "m"},
                   {"max_deviation", rec.peakDeviation},
                   {"max_deviation_time", rec.peakTime},
                   {"drift", rec.drift},
                   {"release_time", optionalNumber(rec.release)},
                   {"recovery_tolerance", rec.tolerance},
                   {"recovery_time", optionalNumber(rec.recoveryTime)},
                   {"overshoot", rec.overshoot},
                   {"overshoot_fraction", rec.overshootFraction}};
  const ComputeReport& c = r.compute;
  j["compute"] = {{"unit", "ms"},
                  {"time", statistics(c.ms)},
                  {"overruns", c.overruns},
                  {"realtime_share", c.realtimeShare},
                  {"kept_up", c.keptUp}};
  json contacts = json::object();
  for (const ContactLoadReport& f : r.contacts)
    contacts[f.contact] = {{"min_normal_force", f.minNormalForce},
                           {"longest_unloaded_updates", f.longestUnloaded},
                           {"planned_longest_unloaded_updates", f.plannedLongestUnloaded}};
  j["contacts"] = contacts;
  j["saturated_fraction"] = r.saturatedFraction;
  return j.dump(2) + "\n";
}

ResultFiles mpcResultFiles(const std::string& directory, const Scenario& scenario, const MpcReport& r) {
  const Model& model = *scenario.model;
  const std::string robot = std::filesystem::absolute(scenario.robotFile).lexically_normal().string();
  json j = json::parse(planToJson(model, r.executed, {scenario.name, robot}));
  json time = json::array(), ms = json::array(), cost = json::array(), status = json::array(), adopted = json::array(),
       step = json::array(), trials = json::array(), force = json::array(), deviation = json::array(),
       planned = json::array(), dropped = json::array(), twist = json::array(), command = json::array();
  const auto six = [](const Vec6& v) { return json(std::vector<double>(v.data(), v.data() + 6)); };
  for (const MpcUpdateRecord& u : r.updates) {
    dropped.push_back(u.dropped);
    twist.push_back(six(u.baseTwist));
    command.push_back(u.command ? six(*u.command) : json());
    time.push_back(u.time);
    ms.push_back(u.update.computeMs);
    cost.push_back(finiteOrNull(u.update.cost));
    status.push_back(u.dropped ? "dropped" : toString(u.update.status));
    adopted.push_back(u.update.adopted);
    step.push_back(u.update.stepSize);
    trials.push_back(u.update.lineSearchTrials);
    force.push_back(vec3(u.baseForce));
    deviation.push_back(u.deviation);
    json contacts = json::array();
    for (int f = 0; f < u.plannedContactForces.cols(); ++f) contacts.push_back(vec3(u.plannedContactForces.col(f)));
    planned.push_back(contacts);
  }
  j["mpc"] = {{"update_period", r.updatePeriod},
              {"plant_rate", r.plantRate},
              {"iterations_per_update", r.iterationsPerUpdate},
              {"delay", r.measuredDelay ? json("measured") : json(r.delay)},
              {"time", time},
              {"compute_ms", ms},
              {"cost", cost},
              {"status", status},
              {"adopted", adopted},
              {"dropped", dropped},
              {"step", step},
              {"line_search_trials", trials},
              {"base_force", force},
              {"deviation", deviation},
              {"base_twist", twist},
              {"commanded_twist", command},
              {"planned_contact_forces", planned}};
  ResultFiles files(directory);
  files.set("mpc.json", j.dump(1) + "\n");
  files.set("plan.json", planToJson(model, r.initialPlan, {scenario.name, robot}));
  files.set("summary.json", mpcSummaryToJson(scenario, r));
  return files;
}

}  // namespace glissade
