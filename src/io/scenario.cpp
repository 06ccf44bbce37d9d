#include "glissade/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "glissade/contact/terrain.hpp"
#include "glissade/io/terrain_reader.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/model/state.hpp"
#include "glissade/problem/contact_coefficients.hpp"

namespace glissade {

namespace {

namespace fs = std::filesystem;

class ScenarioParser {
 public:
  ScenarioParser(const std::string& file, const YAML::Node& root, const CostTermRegistry& registry)
      : y_(file), root_(root), registry_(registry) {}

  Scenario parse() {
    y_.checkKeys(root_, "", {"name", "robot", "horizon", "dt", "mu", "contact", "input_saturation", "initial_state",
                             "initial_guess", "length_unit", "weight_unit", "costs", "solver", "mpc", "terrain"});
    Scenario s;
    s.file = y_.file();
    s.name = root_["name"] ? y_.name(root_["name"], "name") : fs::path(y_.file()).stem().string();
    const std::string robot = y_.string(y_.required(root_, "", "robot"), "robot");
    const fs::path robotPath = fs::path(y_.file()).parent_path() / robot;
    s.robotFile = robotPath.lexically_normal().string();
    s.model = std::make_shared<const Model>(loadRobot(s.robotFile));
    model_ = s.model.get();
    size_ = robotSize(*model_);

    s.stepper.dt = root_["dt"] ? y_.inRange(root_["dt"], "dt", 1e-5, 1.0) : 0.01;
    s.horizon = y_.positive(y_.required(root_, "", "horizon"), "horizon");
    // The step count is checked as a double: rounded into an int first, a horizon of 2^32 + 100
    // steps would wrap around to a valid-looking 100.
    const double steps = std::round(s.horizon / s.stepper.dt);
    if (steps < 1.0) y_.fail("horizon", "at least one time step dt");
    if (!(steps <= kMaxKnots))
      y_.fail("horizon", "at most " + std::to_string(kMaxKnots) + " time steps (got " + formatNumber(steps) + " of dt " +
                             formatNumber(s.stepper.dt) + " s)");
    s.knots = static_cast<int>(steps);
    s.stepper.contact.mu = root_["mu"] ? y_.inRange(root_["mu"], "mu", kMinFriction, kMaxFriction) : 0.7;
    const ContactCoefficients robotContact = robotContactCoefficients(*model_);
    s.stepper.contact.c2 = robotContact.c2;
    s.stepper.contact.c3 = robotContact.c3;
    if (root_["contact"]) parseContact(root_["contact"], s.stepper.contact);
    if (root_["terrain"]) {
      if (root_["contact"] && root_["contact"]["ground_height"])
        y_.fail("terrain", "either terrain or contact.ground_height, not both");
      const TerrainContext context{y_, fs::path(y_.file()).parent_path().string(), size_, kMaxDistanceInRobotSizes * size_};
      s.stepper.contact.ground = std::make_shared<const Terrain>(parseTerrain(context, root_["terrain"], "terrain"));
    }
    if (root_["input_saturation"]) s.stepper.saturateInputs = y_.boolean(root_["input_saturation"], "input_saturation");

    s.x0 = initialState(root_["initial_state"]);
    x0_ = s.x0;
    if (root_["initial_guess"]) {
      const std::string g = y_.string(root_["initial_guess"], "initial_guess");
      if (g == "zero")
        s.initialGuess = InitialGuess::Zero;
      else if (g == "gravity_compensation")
        s.initialGuess = InitialGuess::GravityCompensation;
      else if (g == "balance")
        s.initialGuess = InitialGuess::Balance;
      else
        y_.fail("initial_guess", "zero, gravity_compensation or balance (got '" + g + "')");
    }
    double lengthUnit = 1.0;
    if (root_["length_unit"]) {
      const std::string unit = y_.string(root_["length_unit"], "length_unit");
      if (unit == "leg_length")
        lengthUnit = model_->legLength();
      else if (unit != "m")
        y_.fail("length_unit", "m or leg_length (got '" + unit + "')");
    }
    WeightUnits weightUnits;
    if (root_["weight_unit"]) {
      const std::string unit = y_.string(root_["weight_unit"], "weight_unit");
      if (unit == "robot")
        weightUnits = WeightUnits::robot(*model_);
      else if (unit != "si")
        y_.fail("weight_unit", "si or robot (got '" + unit + "')");
    }
    const CostParseContext context{y_, *model_, x0_, lengthUnit, weightUnits, s.stepper.dt};
    s.costs = parseCosts(context, y_.required(root_, "", "costs"), "costs", registry_);
    if (root_["solver"]) parseSolver(root_["solver"], s.solver);
    if (root_["mpc"]) s.mpc = mpc(root_["mpc"], s.stepper.dt);
    return s;
  }

 private:
  int nv() const { return model_->nv(); }
  int nu() const { return model_->nu(); }

  int joint(const std::string& name, const std::string& key) const {
    const int j = model_->jointIndex(name);
    if (j < 0) y_.fail(key, "a joint of robot '" + model_->name() + "' (no joint '" + name + "')");
    return j;
  }

  void parseContact(const YAML::Node& n, ContactOptions& c) const {
    y_.checkKeys(n, "contact", {"c1", "c2", "c3", "drift_compensation", "ground_height", "friction", "solver"});
    if (n["c1"]) c.c1 = y_.inRange(n["c1"], "contact.c1", -kMaxContactExponent, kMaxContactExponent);
    if (n["c2"]) {
      c.c2 = y_.nonNegative(n["c2"], "contact.c2");
      if (!(c.c2 <= kMaxContactSharpness / size_))
        y_.fail("contact.c2", "at most " + formatNumber(kMaxContactSharpness / size_) + " 1/m (" + formatNumber(kMaxContactSharpness) +
                                  " / L, L = " + formatNumber(size_) + " m the size of robot '" + model_->name() + "'; got " +
                                  formatNumber(c.c2) + ")");
    }
    if (n["c3"]) {
      c.c3 = y_.positive(n["c3"], "contact.c3");
      const double m = model_->totalMass(), lo = m / kContactMassRatio, hi = m * kContactMassRatio;
      if (!(c.c3 >= lo && c.c3 <= hi))
        y_.fail("contact.c3", "a mass in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] kg (" +
                                  formatNumber(kContactMassRatio) + " times less or more than the " + formatNumber(m) +
                                  " kg of robot '" + model_->name() + "'; got " + formatNumber(c.c3) + ")");
    }
    if (n["drift_compensation"]) c.driftCompensation = y_.boolean(n["drift_compensation"], "contact.drift_compensation");
    if (n["ground_height"]) c.ground = std::make_shared<const FlatGround>(distance(n["ground_height"], "contact.ground_height"));
    if (n["friction"]) {
      const std::string f = y_.string(n["friction"], "contact.friction");
      const std::optional<FrictionModel> model = frictionModelFromString(f);
      if (!model) y_.fail("contact.friction", "relaxed or coulomb (got '" + f + "')");
      c.friction = *model;
    }
    if (const YAML::Node q = n["solver"]) {
      y_.checkKeys(q, "contact.solver", {"tolerance", "max_iterations"});
      if (q["tolerance"]) c.qp.tolerance = y_.inRange(q["tolerance"], "contact.solver.tolerance", 1e-16, 1e-3);
      if (q["max_iterations"]) c.qp.maxIterations = y_.integer(q["max_iterations"], "contact.solver.max_iterations", 1, 1000);
    }
  }

  /// " (k L<per>, L = ... m the size of robot '...')": how a limit derives from the robot's size.
  std::string sizes(double k, const std::string& per = "") const {
    return " (" + formatNumber(k) + " L" + per + ", L = " + formatNumber(size_) + " m the size of robot '" + model_->name() + "')";
  }

  /// A world coordinate [m] within kMaxDistanceInRobotSizes robot sizes of the origin.
  double distance(const YAML::Node& n, const std::string& key) const {
    return y_.bounded(n, key, kMaxDistanceInRobotSizes * size_, "m from the origin" + sizes(kMaxDistanceInRobotSizes));
  }

  /// A 3-vector whose entries are each at most `limit` in magnitude (`what`: its unit and origin).
  Eigen::Vector3d bounded(const YAML::Node& n, const std::string& key, double limit, const std::string& what) const {
    return y_.bounded(n, key, 3, limit, what);
  }

  static Eigen::Quaterniond yawRotation(double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vec3::UnitZ()));
  }

  Eigen::VectorXd initialState(const YAML::Node& n) const {
    const int nq = model_->nq();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nq + nv());
    x.head(nq) = model_->qNominal();
    if (!n) return x;
    const std::string key = "initial_state";
    y_.checkKeys(n, key, {"base_position", "base_yaw", "base_pitch", "joints", "base_linear_velocity",
                          "base_angular_velocity", "joint_velocities"});
    if (n["base_position"])
      x.head<3>() = bounded(n["base_position"], joinKey(key, "base_position"), kMaxDistanceInRobotSizes * size_,
                            "m from the origin" + sizes(kMaxDistanceInRobotSizes));
    if (n["base_yaw"] || n["base_pitch"]) {  // q = R_z(yaw) R_y(pitch) q_nominal
      const double yaw = n["base_yaw"] ? y_.inRange(n["base_yaw"], joinKey(key, "base_yaw"), -kMaxYawDegrees, kMaxYawDegrees) : 0.0;
      const double pitch = n["base_pitch"] ? y_.inRange(n["base_pitch"], joinKey(key, "base_pitch"), -90.0, 90.0) : 0.0;
      const Eigen::Quaterniond q = yawRotation(yaw) *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(pitch * std::numbers::pi / 180.0, Vec3::UnitY())) *
                                   Eigen::Quaterniond(x[6], x[3], x[4], x[5]);
      x.segment<4>(3) << q.x(), q.y(), q.z(), q.w();
    }
    if (const YAML::Node j = n["joints"])
      for (const auto& [name, value] : y_.entries(j, joinKey(key, "joints"))) {
        const std::string k = joinKey(joinKey(key, "joints"), name);
        const int index = joint(name, k);
        const double q = y_.number(value, k), lower = model_->positionLower()[index], upper = model_->positionUpper()[index];
        if (!(q >= lower - kJointLimitTolerance && q <= upper + kJointLimitTolerance))
          y_.fail(k, "a value within the joint limits [" + formatNumber(lower) + ", " + formatNumber(upper) + "] of robot '" +
                         model_->name() + "' (got " + formatNumber(q) + ")");
        x[7 + index] = q;
      }
    if (n["base_linear_velocity"]) {
      const double limit = kMaxBaseSpeedInRobotSizes * size_;
      x.segment<3>(nq) = bounded(n["base_linear_velocity"], joinKey(key, "base_linear_velocity"), limit,
                                 "m/s" + sizes(kMaxBaseSpeedInRobotSizes, " per second"));
    }
    if (n["base_angular_velocity"])
      x.segment<3>(nq + 3) =
          bounded(n["base_angular_velocity"], joinKey(key, "base_angular_velocity"), kMaxBaseAngularSpeed, "rad/s");
    if (const YAML::Node j = n["joint_velocities"])
      for (const auto& [name, value] : y_.entries(j, joinKey(key, "joint_velocities"))) {
        const std::string k = joinKey(joinKey(key, "joint_velocities"), name);
        const int index = joint(name, k);
        const double v = y_.number(value, k), limit = model_->velocityLimit()[index];
        if (!(std::abs(v) <= limit))
          y_.fail(k, "a speed within the velocity limit " + formatNumber(limit) + " of robot '" + model_->name() + "' (got " +
                         formatNumber(v) + ")");
        x[nq + 6 + index] = v;
      }
    return x;
  }

  void parseSolver(const YAML::Node& n, SolverOptions& o) const {
    const std::string k = "solver";
    y_.checkKeys(n, k, {"max_iterations", "threads", "cost_tolerance", "expected_decrease_tolerance",
                        "regularization_initial", "regularization_min", "regularization_max", "line_search_trials",
                        "stationary_window", "stationary_tolerance", "control_step_tolerance",
                        "policy_regularization"});
    if (n["max_iterations"]) o.maxIterations = y_.integer(n["max_iterations"], "solver.max_iterations", 1, kMaxIterations);
    if (n["threads"]) o.threads = y_.integer(n["threads"], "solver.threads", 0, kMaxThreads);
    if (n["cost_tolerance"]) o.costTolerance = y_.inRange(n["cost_tolerance"], "solver.cost_tolerance", 0.0, 1.0);
    if (n["expected_decrease_tolerance"])
      o.expectedDecreaseTolerance = y_.inRange(n["expected_decrease_tolerance"], "solver.expected_decrease_tolerance", 0.0, 1.0);
    if (n["regularization_initial"]) o.regularizationInitial = y_.nonNegative(n["regularization_initial"], "solver.regularization_initial");
    if (n["regularization_min"]) o.regularizationMin = y_.positive(n["regularization_min"], "solver.regularization_min");
    if (n["regularization_max"]) o.regularizationMax = y_.positive(n["regularization_max"], "solver.regularization_max");
    // The bounds must not contradict each other (ilqr.hpp keeps mu in [min, max] and starts it
    // at initial <= max); the message names a key the file sets, with the value it contradicts.
    const std::string min = formatNumber(o.regularizationMin), max = formatNumber(o.regularizationMax);
    if (o.regularizationMax < o.regularizationMin) {
      if (n["regularization_max"])
        y_.fail("solver.regularization_max", "a value >= solver.regularization_min (" + min + "; got " + max + ")");
      y_.fail("solver.regularization_min", "a value <= solver.regularization_max (" + max + "; got " + min + ")");
    }
    if (o.regularizationInitial > o.regularizationMax)
      y_.fail(n["regularization_initial"] ? "solver.regularization_initial" : "solver.regularization_max",
              "solver.regularization_initial <= solver.regularization_max (got " + formatNumber(o.regularizationInitial) +
                  " > " + max + ")");
    if (n["line_search_trials"]) o.lineSearchMaxTrials = y_.integer(n["line_search_trials"], "solver.line_search_trials", 1, 60);
    if (n["stationary_window"])
      o.stationaryWindow = y_.integer(n["stationary_window"], "solver.stationary_window", 1, kMaxIterations);
    if (n["stationary_tolerance"])
      o.stationaryTolerance = y_.inRange(n["stationary_tolerance"], "solver.stationary_tolerance", 0.0, 1.0);
    if (n["control_step_tolerance"])
      o.controlStepTolerance = y_.inRange(n["control_step_tolerance"], "solver.control_step_tolerance", 0.0, 1.0);
    if (n["policy_regularization"])
      o.policyRegularization = y_.inRange(n["policy_regularization"], "solver.policy_regularization", 0.0, 1e6);
  }

  MpcSettings mpc(const YAML::Node& n, double dt) const {
    const std::string k = "mpc";
    y_.checkKeys(n, k, {"update_period", "plant_rate", "iterations_per_update", "delay", "duration", "disturbances"});
    MpcSettings m;
    m.present = true;
    if (n["iterations_per_update"])
      m.iterationsPerUpdate =
          y_.integer(n["iterations_per_update"], "mpc.iterations_per_update", 1, kMaxIterationsPerUpdate);
    if (const YAML::Node d = n["delay"]) {
      if (d.IsScalar() && d.Scalar() == "measured")
        m.measuredDelay = true;
      else
        m.delay = y_.inRange(d, "mpc.delay", 0.0, kMaxUpdatePeriod);
    }
    if (n["plant_rate"]) m.plantRate = y_.inRange(n["plant_rate"], "mpc.plant_rate", 1.0, kMaxPlantRate);
    if (n["update_period"]) m.updatePeriod = y_.positive(n["update_period"], "mpc.update_period");
    if (m.updatePeriod > kMaxUpdatePeriod)
      y_.fail("mpc.update_period", "at most " + formatNumber(kMaxUpdatePeriod) + " s (got " + formatNumber(m.updatePeriod) + ")");
    const auto multiple = [](double ratio) { return std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio && std::round(ratio) >= 1; };
    if (!multiple(m.updatePeriod * m.plantRate))
      y_.fail("mpc.update_period", "a multiple of the plant period 1/plant_rate (" + formatNumber(1.0 / m.plantRate) + " s)");
    if (!multiple(m.updatePeriod / dt))  // the warm start is shifted by whole knots
      y_.fail("mpc.update_period", "a multiple of dt (" + formatNumber(dt) + " s)");
    if (n["duration"]) m.duration = y_.positive(n["duration"], "mpc.duration");
    if (const std::string problem = simulatedWorkProblem(m.duration, m.plantRate); !problem.empty())
      y_.fail(n["duration"] ? "mpc.duration" : "mpc.plant_rate", problem);
    if (const YAML::Node d = n["disturbances"]) {
      if (!d.IsSequence()) y_.fail("mpc.disturbances", "a list of disturbances" + YamlReader::found(d));
      for (std::size_t i = 0; i < d.size(); ++i) {
        const std::string dk = indexKey("mpc.disturbances", i);
        y_.checkKeys(d[i], dk, {"force", "start", "duration"});
        BaseDisturbance b;
        b.force = y_.numbers(y_.required(d[i], dk, "force"), joinKey(dk, "force"), 3);
        const double weight = model_->totalMass() * model_->gravity().norm(), limit = kMaxPushInRobotWeights * weight;
        if (!(b.force.norm() <= limit))
          y_.fail(joinKey(dk, "force"), "a force of at most " + formatNumber(limit) + " N (" +
                                            formatNumber(kMaxPushInRobotWeights) + " times the " + formatNumber(weight) +
                                            " N weight of robot '" + model_->name() + "'; got " + formatNumber(b.force.norm()) +
                                            " N)");
        b.start = y_.inRange(y_.required(d[i], dk, "start"), joinKey(dk, "start"), 0.0, kMaxSimulatedTime);
        b.duration = y_.positive(y_.required(d[i], dk, "duration"), joinKey(dk, "duration"));
        if (!(b.duration <= kMaxSimulatedTime))
          y_.fail(joinKey(dk, "duration"),
                  "at most " + formatNumber(kMaxSimulatedTime) + " s (got " + formatNumber(b.duration) + ")");
        m.disturbances.push_back(b);
      }
    }
    return m;
  }

  YamlReader y_;
  const YAML::Node& root_;
  const CostTermRegistry& registry_;
  const Model* model_ = nullptr;
  double size_ = 1.0;  ///< robotSize(*model_) [m]
  Eigen::VectorXd x0_;
};

}  // namespace

double robotSize(const Model& model) {
  double radius = 0.0;
  for (const ContactPoint& c : model.contacts()) radius = std::max(radius, c.radius);
  return std::max({model.reach() + radius, model.qNominal()[2], 1e-3});
}

std::string simulatedWorkProblem(double duration, double rate) {
  if (!(duration <= kMaxSimulatedTime))
    return "at most " + formatNumber(kMaxSimulatedTime) + " s of simulated time (got " + formatNumber(duration) + " s)";
  if (!(duration * rate <= kMaxPlantTicks))
    return "at most " + formatNumber(kMaxPlantTicks) + " control ticks (duration x rate; got " + formatNumber(duration) +
           " s at " + formatNumber(rate) + " Hz)";
  return "";
}

namespace {

void applyOverride(const YamlReader& y, YAML::Node root, const ScenarioOverride& o) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = o.first.find('.', start);
    parts.push_back(o.first.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // A numeric part indexes a list entry that exists (costs.references.0.weight).
  auto listIndex = [&](const YAML::Node& node, const std::string& part) -> int {
    if (!node.IsSequence()) return -1;
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 9 ||
        std::stoul(part) >= node.size())
      y.fail(o.first, "an index below " + std::to_string(node.size()) + " into the list '" + part + "' refers to");
    return std::stoi(part);
  };
  YAML::Node value;
  try {
    value = YAML::Load(o.second);
  } catch (const YAML::Exception& e) {
    y.fail(o.first, "a YAML value (got '" + o.second + "': " + e.msg + ")");
  }
  YAML::Node node = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) y.fail(o.first, "a dotted key such as costs.goal.base_yaw");
    const bool last = i + 1 == parts.size();
    if (const int index = listIndex(node, part); index >= 0) {
      if (last) node[index] = value;
      else node.reset(node[index]);
      continue;
    }
    if (!node.IsMap()) y.fail(o.first, "a key whose parent is a mapping or a list ('" + part + "')");
    if (last) {
      node[part] = value;
    } else {
      if (!node[part].IsDefined() || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[part]);
    }
  }
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  return loadScenario(path, overrides, CostTermRegistry::builtin());
}

Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides,
                      const CostTermRegistry& registry) {
  YAML::Node root = loadYamlFile(path, "scenario file");
  const YamlReader reader(path);
  for (const ScenarioOverride& o : overrides) applyOverride(reader, root, o);
  return ScenarioParser(path, root, registry).parse();
}

}  // namespace glissade
