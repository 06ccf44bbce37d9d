#include "glissade/sim/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/state.hpp"
#include "glissade/model/state_manifold.hpp"
#include "glissade/solver/feedback_policy.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "glissade/sim/stepper_plant.hpp"

namespace glissade {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("TrackingOptions: " + what);
}

void validate(const TrackingOptions& o) {
  require(o.engine != TrackingEngine::Mujoco || (std::isfinite(o.rate) && o.rate > 0.0), "rate must be > 0 Hz");
  require(o.loops >= 1, "loops must be >= 1");
  require(std::isfinite(o.turnRatio) && o.turnRatio > 0.0, "turnRatio must be > 0");
  require(o.fall.minHeightFraction > 0.0 && o.fall.minHeightFraction <= 1.0, "fall.minHeightFraction must be in (0, 1]");
  require(o.fall.maxTilt > 0.0 && o.fall.maxTilt < 180.0, "fall.maxTilt must be in (0, 180) deg");
}

double heading(const Eigen::VectorXd& q) {
  const Mat3 R = baseRotation(q);
  return std::atan2(R(1, 0), R(0, 0));
}

Mat3 yawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix(); }

// A planar base pose (position and heading [rad]) and the pose after `m` from it.
struct Pose {
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;
};
Pose after(const Pose& start, const BaseMotion& m) {
  return {start.p + yawRotation(start.yaw) * m.displacement, start.yaw + m.yaw * kDegree};
}

// Mean horizontal distance of the contact points from the base origin at configuration q [m].
double feetReach(const Model& model, const Eigen::VectorXd& q) {
  Data data = model.createData();
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  double sum = 0.0;
  for (int f = 0; f < model.ncontacts(); ++f) sum += (data.contactPosition.col(f) - q.head<3>()).head<2>().norm();
  return sum / model.ncontacts();
}

// The reference states of the optimizer's policy around `plan` (Plan::feedback), the plan's states
// moved so that knot 0's base lies at the horizontal position and heading of the configuration
// `start` (height, tilt, joints and the velocities, which are in the base frame, unchanged), into
// xs (N + 1 states).
void anchorReference(const Plan& plan, const Eigen::VectorXd& start, std::vector<Eigen::VectorXd>& xs) {
  const double turn = heading(start) - heading(plan.q[0]);
  const Mat3 R = yawRotation(turn);
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(turn, Vec3::UnitZ()));
  Vec3 shift = start.head<3>() - plan.q[0].head<3>();
  shift.z() = 0.0;
  xs.resize(plan.q.size());
  for (std::size_t n = 0; n < plan.q.size(); ++n) {
    Eigen::VectorXd& x = xs[n];
    x.resize(plan.q[n].size() + plan.v[n].size());
    x << plan.q[n], plan.v[n];
    x.head<3>() = R * (plan.q[n].head<3>() - plan.q[0].head<3>()) + plan.q[0].head<3>() + shift;
    const Eigen::Quaterniond orientation(plan.q[n][6], plan.q[n][3], plan.q[n][4], plan.q[n][5]);
    x.segment<4>(3) = (rotation * orientation).normalized().coeffs();  // x y z w
  }
}

double taskValue(TaskMetric metric, const BaseMotion& m) {
  return metric == TaskMetric::Yaw ? m.yaw : m.displacement.x();
}

std::optional<double> relativeError(double planned, double executed) {
  if (!(std::abs(planned) > 0.0)) return std::nullopt;
  return std::abs(executed - planned) / std::abs(planned);
}

TaskReport taskReport(const Model& model, const Plan& plan, const Plan& executed, const TrackingOptions& options) {
  const int N = plan.knots(), K = options.loops, last = static_cast<int>(executed.q.size()) - 1;
  const BaseMotion planned = baseMotion(plan.q, 0, N);
  TaskReport t;
  t.forced = options.metric != TaskMetric::Auto;
  t.metric = chooseTaskMetric(model, plan, options);
  for (int k = 0; (k + 1) * N <= last; ++k) {
    LoopReport loop{planned, baseMotion(executed.q, k * N, (k + 1) * N), std::nullopt};
    loop.relativeError = relativeError(taskValue(t.metric, planned), taskValue(t.metric, loop.executed));
    t.loops.push_back(loop);
  }
  t.plannedTotal = repeatMotion(planned, K);
  t.executedTotal = baseMotion(executed.q, 0, last);
  t.planned = taskValue(t.metric, t.plannedTotal);
  t.executed = taskValue(t.metric, t.executedTotal);
  t.relativeError = relativeError(t.planned, t.executed);
  if (t.metric == TaskMetric::Yaw) {
    t.plannedCircle = repetitionCircle(plan.q[0].head<2>(), plan.q[N].head<2>(), planned.yaw * kDegree);
    if (t.loops.size() == 1) {
      t.executedCircle = repetitionCircle(executed.q[0].head<2>(), executed.q[N].head<2>(), t.loops[0].executed.yaw * kDegree);
    } else if (t.loops.size() > 1) {
      std::vector<Eigen::Vector2d> starts;
      for (std::size_t k = 0; k <= t.loops.size(); ++k) starts.push_back(executed.q[k * N].head<2>());
      t.executedCircle = fitCircle(starts);
    }
  }
  return t;
}

std::vector<ContactForceReport> contactReports(const Model& model, const Plan& plan, const Plan& executed,
                                               const ContactClassification& classification) {
  const int N = plan.knots(), S = executed.knots();
  const double openForce = classification.openForceFraction * model.totalMass() * model.gravity().norm();
  std::vector<ContactForceReport> contacts;
  for (int f = 0; f < model.ncontacts(); ++f) {
    ContactForceReport r;
    r.contact = model.contact(f).name;
    std::vector<double> planned(S), actual(S);
    double squares = 0.0, impulse = 0.0, distant = 0.0;
    int agree = 0;
    for (int s = 0; s < S; ++s) {
      planned[s] = plan.contactForces[s % N].col(f).dot(plan.contactNormals[s % N].col(f));
      actual[s] = executed.contactForces[s].col(f).dot(executed.contactNormals[s].col(f));
      impulse += std::max(planned[s], 0.0);
      if (plan.gaps[s % N][f] > classification.liftOffGap) distant += std::max(planned[s], 0.0);
      squares += (actual[s] - planned[s]) * (actual[s] - planned[s]);
      agree += (planned[s] >= openForce) == (actual[s] >= openForce);
      r.plannedMean += planned[s] / S;
      r.executedMean += actual[s] / S;
      r.plannedPeak = std::max(r.plannedPeak, planned[s]);
      r.executedPeak = std::max(r.executedPeak, actual[s]);
    }
    if (S > 0) {
      r.rmsError = std::sqrt(squares / S);
      r.contactAgreement = static_cast<double>(agree) / S;
    }
    if (impulse > 0.0) r.plannedAtDistance = distant / impulse;
    r.correlation = correlation(planned, actual);
    contacts.push_back(r);
  }
  return contacts;
}

}  // namespace

void addContactKinematics(const Model& model, const ContactClassification& classification, Plan& p) {
  const int nq = model.nq(), nf = model.ncontacts(), S = p.knots();
  const double openForce = classification.openForceFraction * model.totalMass() * model.gravity().norm();
  const Ground& ground = *p.contact.ground;
  Data data = model.createData();
  std::vector<ContactFrame> frames(nf);
  Eigen::VectorXd qm(nq), velocity(3 * nf);
  for (const Eigen::VectorXd& q : p.q) {
    forwardKinematics(model, data, q);
    contactKinematics(model, data);
    p.contactPositions.push_back(data.contactPosition);
  }
  for (int s = 0; s < S; ++s) {
    halfStepContactFrames(model, data, p.q[s], (0.5 * p.dt) * p.v[s], ground, qm, frames);
    Eigen::VectorXd gaps(nf), friction(nf);
    Matrix3X normals(3, nf);
    for (int f = 0; f < nf; ++f) {
      gaps[f] = frames[f].gap;
      normals.col(f) = frames[f].normal();
      friction[f] = frictionCoefficient(frames[f].friction, p.contact.mu);
    }
    p.gaps.push_back(gaps);
    p.friction.push_back(friction);
    p.contactNormals.push_back(normals);
    forwardKinematics(model, data, p.q[s + 1]);
    contactKinematics(model, data);
    velocity = data.contactJacobian * p.v[s + 1];
    const Matrix3X velocities = Eigen::Map<const Matrix3X>(velocity.data(), 3, nf);
    p.contactVelocities.push_back(velocities);
    std::vector<ContactMode> modes(nf);
    for (int f = 0; f < nf; ++f)
      modes[f] = contactMode(p.contactForces[s].col(f), velocities.col(f), normals.col(f), std::nullopt, openForce,
                             classification);
    p.modes.push_back(std::move(modes));
  }
}

BasePosture basePosture(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const Ground& ground) {
  return {q[2] - ground.height(q[0], q[1]),
          std::acos(std::clamp(baseRotation(q.head(model.nq()))(2, 2), -1.0, 1.0)) / kDegree};
}

BaseMotion baseMotion(const std::vector<Eigen::VectorXd>& q, int from, int to) {
  double yaw = 0.0;
  for (int n = from; n < to; ++n) yaw += std::remainder(heading(q[n + 1]) - heading(q[n]), 2.0 * std::numbers::pi);
  return {yawRotation(-heading(q[from])) * (q[to].head<3>() - q[from].head<3>()), yaw / kDegree};
}

BaseMotion repeatMotion(const BaseMotion& motion, int times) {
  Pose pose;
  for (int k = 0; k < times; ++k) pose = after(pose, motion);
  return {pose.p, pose.yaw / kDegree};
}

TaskMetric chooseTaskMetric(const Model& model, const Plan& plan, const TrackingOptions& options) {
  if (options.metric != TaskMetric::Auto) return options.metric;
  const BaseMotion planned = baseMotion(plan.q, 0, plan.knots());
  const double turning = std::abs(planned.yaw * kDegree) * feetReach(model, plan.q.front());
  return turning > 0.0 && turning >= options.turnRatio * planned.displacement.head<2>().norm() ? TaskMetric::Yaw
                                                                                               : TaskMetric::Displacement;
}

const char* toString(TrackingFeedback feedback) {
  return feedback == TrackingFeedback::Policy ? "policy" : "joint_pd";
}

const char* toString(TrackingEngine engine) { return engine == TrackingEngine::Mujoco ? "mujoco" : "internal"; }

const char* toString(TaskMetric metric) {
  switch (metric) {
    case TaskMetric::Auto: return "auto";
    case TaskMetric::Displacement: return "displacement";
    case TaskMetric::Yaw: return "yaw";
  }
  return "unknown";
}

double trackingControlRate(const TrackingOptions& options, double dt) {
  return options.engine == TrackingEngine::Mujoco ? options.rate : 1.0 / dt;
}

std::optional<int> controlTicksPerStep(double rate, double dt) {
  const double ticks = rate * dt;
  if (!std::isfinite(ticks) || ticks < 0.5) return std::nullopt;
  const long rounded = std::lround(ticks);
  if (std::abs(ticks - static_cast<double>(rounded)) > 1e-9 * ticks || rounded > 1000000) return std::nullopt;
  return static_cast<int>(rounded);
}

void checkPlanFits(const Model& model, const Plan& plan, const std::string& file, TrackingFeedback feedback) {
  const std::string robot = " of robot '" + model.name() + "'";
  const auto rows = [&](const std::vector<Eigen::VectorXd>& vectors, const char* key, int size, const char* what) {
    for (std::size_t n = 0; n < vectors.size(); ++n) {
      const std::string at = std::string(key) + "[" + std::to_string(n) + "]";
      if (vectors[n].size() != size)
        throw InputError(file, at, std::to_string(size) + " numbers (" + what + robot + "), got " +
                                       std::to_string(vectors[n].size()));
      if (!vectors[n].allFinite()) throw InputError(file, at, "finite numbers");
    }
  };
  rows(plan.q, "q", model.nq(), "nq");
  rows(plan.v, "v", model.nv(), "nv");
  rows(plan.u, "u", model.nu(), "nu");
  rows(plan.control, "control", model.nu(), "nu");
  rows(plan.gaps, "gaps", model.ncontacts(), "contact points");
  for (std::size_t n = 0; n < plan.q.size(); ++n)
    if (std::abs(plan.q[n].segment<4>(3).norm() - 1.0) > 1e-6)
      throw InputError(file, "q[" + std::to_string(n) + "]", "a unit base quaternion (entries 3..6)");
  for (std::size_t n = 0; n < plan.contactForces.size(); ++n)
    if (plan.contactForces[n].cols() != model.ncontacts() || !plan.contactForces[n].allFinite())
      throw InputError(file, "contact_forces[" + std::to_string(n) + "]",
                       std::to_string(model.ncontacts()) + " finite 3-vectors (one per contact point" + robot + ")");
  for (std::size_t n = 0; n < plan.contactNormals.size(); ++n)
    if (plan.contactNormals[n].cols() != model.ncontacts() || !plan.contactNormals[n].allFinite())
      throw InputError(file, "contact_normals[" + std::to_string(n) + "]",
                       std::to_string(model.ncontacts()) + " finite 3-vectors (one per contact point" + robot + ")");
  if (feedback == TrackingFeedback::Policy && plan.feedback.size() != plan.u.size())
    throw InputError(file, "feedback",
                     "the optimizer's feedback gains, one per step, for feedback policy (glissade optimize writes them "
                     "into plan.json; an executed trajectory has none)");
}

TrackingReport trackPlan(const Model& model, const Plan& plan, const TrackingOptions& options) {
  validate(options);
  const int N = plan.knots(), nq = model.nq(), nv = model.nv(), nu = model.nu(), K = options.loops;
  if (N < 1 || !(plan.dt > 0.0) || static_cast<int>(plan.q.size()) != N + 1 || static_cast<int>(plan.v.size()) != N + 1 ||
      static_cast<int>(plan.contactForces.size()) != N || static_cast<int>(plan.contactNormals.size()) != N ||
      static_cast<int>(plan.gaps.size()) != N || !plan.contact.ground)
    throw std::invalid_argument("trackPlan: incomplete plan (knots, dt, states, contact forces, normals, gaps or ground)");
  const bool mujoco = options.engine == TrackingEngine::Mujoco;
  const std::optional<int> ticksPerStep = mujoco ? controlTicksPerStep(options.rate, plan.dt) : std::optional<int>(1);
  require(ticksPerStep.has_value(), "rate * dt must be an integer >= 1 (the executed trajectory is sampled at the plan's knots)");
  const int ticks = *ticksPerStep;
  const double period = plan.dt / ticks;

  const bool policy = options.feedback == TrackingFeedback::Policy;
  if (policy && static_cast<int>(plan.feedback.size()) != N)
    throw std::invalid_argument("trackPlan: feedback policy needs the plan's feedback gains (one per step)");

  TrackingReport r;
  r.engine = options.engine;
  r.feedback = options.feedback;
  r.controlRate = 1.0 / period;
  r.loops = K;
  if (!policy)
    r.gains = options.gains.kp.size() == 0 && options.gains.kd.size() == 0 ? TrackingGains::derived(model, r.controlRate)
                                                                          : options.gains;
  const std::optional<TrackingController> controller =
      policy ? std::nullopt : std::optional<TrackingController>(std::in_place, model, r.gains);
  const PlanReference reference(model, plan);
  const RobotStateManifold manifold(model);
  FeedbackLaw law(manifold);
  // The policy of the current loop: the plan's torques and gains, its states anchored at the loop's start.
  FeedbackPolicy loopPolicy{{}, policy ? plan.u : std::vector<Eigen::VectorXd>{},
                            policy ? plan.feedback : std::vector<Eigen::MatrixXd>{}};

  std::unique_ptr<Plant> plant;
  const Ground& ground = *plan.contact.ground;
  if (mujoco) {
    plant = std::make_unique<MujocoPlant>(model, plan.contact, period, options.mujoco);
    r.timestep = period / options.mujoco.substeps;
  } else {
    plant = std::make_unique<StepperPlant>(model, plan.dt, plan.contact);
    r.timestep = plan.dt;
  }
  Eigen::VectorXd x0(nq + nv);
  x0 << plan.q[0], plan.v[0];
  plant->reset(x0);

  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& q : plan.q) lowest = std::min(lowest, basePosture(model, q, ground).height);
  r.fallHeight = options.fall.minHeightFraction * lowest;
  r.minBaseHeight = std::numeric_limits<double>::infinity();

  std::vector<std::vector<double>> errors(nu);
  for (std::vector<double>& e : errors) e.reserve(static_cast<std::size_t>(K) * N * ticks + 1);
  // Joint errors and the fall bounds at one tick.
  const auto observe = [&](const Eigen::VectorXd& x, const JointReference& ref, double time) {
    for (int j = 0; j < nu; ++j) errors[j].push_back(std::abs(ref.q[j] - x[nq - nu + j]));
    const auto [height, tilt] = basePosture(model, x, ground);
    r.minBaseHeight = std::min(r.minBaseHeight, height);
    r.maxTilt = std::max(r.maxTilt, tilt);
    if (r.fell || !(height < r.fallHeight || tilt > options.fall.maxTilt)) return;
    r.fell = true;
    r.fallTime = time;
    r.fallReason = height < r.fallHeight ? "base height" : "tilt";
  };

  Plan& ex = r.executed;
  ex.dt = plan.dt;
  ex.contact = plan.contact;
  ex.q.push_back(plant->state().head(nq));
  ex.v.push_back(plant->state().tail(nv));
  JointReference ref;
  Eigen::VectorXd command(nu), applied(nu), appliedSum(nu), commandSum(nu);
  Matrix3X forceSum(3, model.ncontacts());
  long saturated = 0, total = 0;
  int nextKnot = 0;  // the plan knot the execution has reached
  for (int k = 0; k < K && !r.fell && !r.diverged; ++k) {
    if (policy) anchorReference(plan, k == 0 ? plan.q[0] : ex.q.back(), loopPolicy.xs);
    for (int n = 0; n < N && !r.fell && !r.diverged; ++n) {
      appliedSum.setZero();
      commandSum.setZero();
      forceSum.setZero();
      for (int j = 0; j < ticks; ++j) {
        const Eigen::VectorXd& x = plant->state();
        reference.sample(n, static_cast<double>(j) / ticks, ref);
        observe(x, ref, ((static_cast<double>(k) * N + n) * ticks + j) * period);
        if (policy) {
          law.control(loopPolicy, n + static_cast<double>(j) / ticks, x, command);
          saturated += clipTorque(model, command, applied);
        } else {
          saturated += controller->torque(ref, x, command, applied);
        }
        ++total;
        if (!plant->advance(applied)) {
          r.diverged = true;
          break;
        }
        appliedSum += applied;
        commandSum += command;
        forceSum += plant->contactForces();
      }
      if (r.diverged) break;
      ex.u.push_back(appliedSum / ticks);
      ex.control.push_back(commandSum / ticks);
      ex.contactForces.push_back(forceSum / ticks);
      ex.status.push_back(StepStatus::Ok);
      ex.q.push_back(plant->state().head(nq));
      ex.v.push_back(plant->state().tail(nv));
      nextKnot = n + 1;
    }
  }
  if (!r.diverged) {
    reference.sample(nextKnot, 0.0, ref);
    observe(plant->state(), ref, ex.knots() * plan.dt);
  }
  r.completed = ex.knots() == K * N;
  r.saturatedFraction = total > 0 ? static_cast<double>(saturated) / total : 0.0;
  addContactKinematics(model, options.classification, ex);

  std::vector<double> all;
  for (int j = 0; j < nu; ++j) {
    all.insert(all.end(), errors[j].begin(), errors[j].end());
    r.perJoint.push_back(summarize(errors[j]));
  }
  r.joints = summarize(std::move(all));
  r.task = taskReport(model, plan, ex, options);
  r.contacts = contactReports(model, plan, ex, options.classification);
  return r;
}

namespace {

using json = nlohmann::ordered_json;

json optionalNumber(const std::optional<double>& x) {
  return x && std::isfinite(*x) ? json(*x) : json();
}

json vec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json toJson(const ErrorStatistics& s) {
  return {{"samples", s.samples}, {"mean", s.mean},     {"rms", s.rms}, {"p25", s.p25},
          {"median", s.median},   {"p75", s.p75},       {"p95", s.p95}, {"max", s.max}};
}

json toJson(const BaseMotion& m) { return {{"displacement", vec3(m.displacement)}, {"yaw_deg", m.yaw}}; }

json toJson(const std::optional<Circle>& c) {
  if (!c) return json();
  return {{"centre", {c->centre.x(), c->centre.y()}}, {"radius", c->radius}};
}

json vector(const Eigen::VectorXd& v) { return json(std::vector<double>(v.data(), v.data() + v.size())); }

}  // namespace

std::string trackingToJson(const Model& model, const TrackingReport& r, const TrackingSource& source) {
  json j;
  j["format"] = "glissade-tracking-1";
  j["plan"] = source.planFile;
  j["scenario"] = source.plan.scenario;
  j["robot"] = model.name();
  j["engine"] = toString(r.engine);
  if (r.engine == TrackingEngine::Mujoco) j["mujoco_version"] = mujocoVersion();
  j["control_rate"] = r.controlRate;
  j["timestep"] = r.timestep;
  j["loops"] = r.loops;
  j["duration"] = r.executed.knots() * r.executed.dt;
  j["feedback"] = toString(r.feedback);
  j["gains"] = r.feedback == TrackingFeedback::JointPd
                   ? json{{"joints", model.jointNames()}, {"kp", vector(r.gains.kp)}, {"kd", vector(r.gains.kd)}}
                   : json();
  j["completed"] = r.completed;
  j["fell"] = r.fell;
  j["diverged"] = r.diverged;
  j["fall"] = r.fell ? json{{"time", *r.fallTime}, {"reason", r.fallReason}} : json();
  j["base"] = {{"min_height", r.minBaseHeight},
               {"max_tilt_deg", r.maxTilt},
               {"fall_height", r.fallHeight}};

  const TaskReport& t = r.task;
  json loops = json::array();
  for (const LoopReport& l : t.loops)
    loops.push_back({{"planned", toJson(l.planned)},
                     {"executed", toJson(l.executed)},
                     {"relative_error", optionalNumber(l.relativeError)}});
  j["task"] = {{"metric", toString(t.metric)},
               {"forced", t.forced},
               {"unit", t.metric == TaskMetric::Yaw ? "deg" : "m"},
               {"planned", t.planned},
               {"executed", t.executed},
               {"relative_error", optionalNumber(t.relativeError)},
               {"planned_total", toJson(t.plannedTotal)},
               {"executed_total", toJson(t.executedTotal)},
               {"loops", loops},
               {"planned_circle", toJson(t.plannedCircle)},
               {"executed_circle", toJson(t.executedCircle)}};

  json joints = json::object();
  for (int k = 0; k < model.nu(); ++k) joints[model.jointNames()[k]] = toJson(r.perJoint[k]);
  j["joint_tracking"] = {{"unit", "rad"}, {"overall", toJson(r.joints)}, {"joints", joints}};

  json contacts = json::object();
  for (const ContactForceReport& f : r.contacts)
    contacts[f.contact] = {{"rms_error", f.rmsError},
                    {"correlation", optionalNumber(f.correlation)},
                    {"planned_mean", f.plannedMean},
                    {"executed_mean", f.executedMean},
                    {"planned_peak", f.plannedPeak},
                    {"executed_peak", f.executedPeak},
                    {"contact_agreement", f.contactAgreement},
                    {"planned_at_distance", f.plannedAtDistance}};
  j["contact_forces"] = {{"unit", "N"}, {"contacts", contacts}};
  j["saturated_fraction"] = r.saturatedFraction;
  return j.dump(2) + "\n";
}

ResultFiles trackingResultFiles(const std::string& directory, const Model& model, const TrackingReport& report,
                                const TrackingSource& source) {
  ResultFiles files(directory);
  files.set("trajectory.json", planToJson(model, report.executed, source.plan));
  files.set("tracking.json", trackingToJson(model, report, source));
  return files;
}

}  // namespace glissade
