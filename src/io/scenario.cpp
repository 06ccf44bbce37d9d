#include "glissade/io/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/model/state.hpp"

namespace glissade {

namespace {

namespace fs = std::filesystem;

class ScenarioParser {
 public:
  ScenarioParser(const std::string& file, const YAML::Node& root, const CostTermRegistry& registry)
      : y_(file), root_(root), registry_(registry) {}

  Scenario parse() {
    y_.checkKeys(root_, "", {"name", "robot", "horizon", "dt", "mu", "contact", "input_saturation", "initial_state",
                             "initial_guess", "costs", "solver", "mpc"});
    Scenario s;
    s.file = y_.file();
    s.name = root_["name"] ? y_.string(root_["name"], "name") : fs::path(y_.file()).stem().string();
    const std::string robot = y_.string(y_.required(root_, "", "robot"), "robot");
    const fs::path robotPath = fs::path(y_.file()).parent_path() / robot;
    s.robotFile = robotPath.lexically_normal().string();
    s.model = std::make_shared<const Model>(loadRobot(s.robotFile));
    model_ = s.model.get();

    s.stepper.dt = root_["dt"] ? y_.inRange(root_["dt"], "dt", 1e-5, 1.0) : 0.01;
    s.horizon = y_.positive(y_.required(root_, "", "horizon"), "horizon");
    s.knots = static_cast<int>(std::lround(s.horizon / s.stepper.dt));
    if (s.knots < 1) y_.fail("horizon", "at least one time step dt");
    if (s.knots > kMaxKnots) y_.fail("horizon", "at most " + std::to_string(kMaxKnots) + " time steps");
    s.stepper.contact.mu = root_["mu"] ? y_.inRange(root_["mu"], "mu", 1e-3, 10.0) : 0.7;
    if (root_["contact"]) parseContact(root_["contact"], s.stepper.contact);
    if (root_["input_saturation"]) s.stepper.saturateInputs = y_.boolean(root_["input_saturation"], "input_saturation");

    s.x0 = initialState(root_["initial_state"]);
    x0_ = s.x0;
    if (root_["initial_guess"]) {
      const std::string g = y_.string(root_["initial_guess"], "initial_guess");
      if (g == "zero")
        s.initialGuess = InitialGuess::Zero;
      else if (g == "gravity_compensation")
        s.initialGuess = InitialGuess::GravityCompensation;
      else
        y_.fail("initial_guess", "zero or gravity_compensation (got '" + g + "')");
    }
    const CostParseContext context{y_, *model_, x0_};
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
    if (n["c1"]) c.c1 = y_.number(n["c1"], "contact.c1");
    if (n["c2"]) c.c2 = y_.nonNegative(n["c2"], "contact.c2");
    if (n["c3"]) c.c3 = y_.positive(n["c3"], "contact.c3");
    if (n["drift_compensation"]) c.driftCompensation = y_.boolean(n["drift_compensation"], "contact.drift_compensation");
    if (n["ground_height"]) c.ground = std::make_shared<const FlatGround>(y_.number(n["ground_height"], "contact.ground_height"));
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

  static Eigen::Quaterniond yawRotation(double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vec3::UnitZ()));
  }

  Eigen::VectorXd initialState(const YAML::Node& n) const {
    const int nq = model_->nq();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nq + nv());
    x.head(nq) = model_->qNominal();
    if (!n) return x;
    const std::string key = "initial_state";
    y_.checkKeys(n, key, {"base_position", "base_yaw", "joints", "base_linear_velocity", "base_angular_velocity",
                          "joint_velocities"});
    if (n["base_position"]) x.head<3>() = y_.numbers(n["base_position"], joinKey(key, "base_position"), 3);
    if (n["base_yaw"]) {
      const Eigen::Quaterniond q = yawRotation(y_.number(n["base_yaw"], joinKey(key, "base_yaw"))) *
                                   Eigen::Quaterniond(x[6], x[3], x[4], x[5]);
      x.segment<4>(3) << q.x(), q.y(), q.z(), q.w();
    }
    if (const YAML::Node j = n["joints"])
      for (const auto& [name, value] : y_.entries(j, joinKey(key, "joints")))
        x[7 + joint(name, joinKey(joinKey(key, "joints"), name))] = y_.number(value, joinKey(joinKey(key, "joints"), name));
    if (n["base_linear_velocity"]) x.segment<3>(nq) = y_.numbers(n["base_linear_velocity"], joinKey(key, "base_linear_velocity"), 3);
    if (n["base_angular_velocity"]) x.segment<3>(nq + 3) = y_.numbers(n["base_angular_velocity"], joinKey(key, "base_angular_velocity"), 3);
    if (const YAML::Node j = n["joint_velocities"])
      for (const auto& [name, value] : y_.entries(j, joinKey(key, "joint_velocities")))
        x[nq + 6 + joint(name, joinKey(joinKey(key, "joint_velocities"), name))] =
            y_.number(value, joinKey(joinKey(key, "joint_velocities"), name));
    return x;
  }

  void parseSolver(const YAML::Node& n, SolverOptions& o) const {
    const std::string k = "solver";
    y_.checkKeys(n, k, {"max_iterations", "threads", "cost_tolerance", "expected_decrease_tolerance",
                        "regularization_initial", "regularization_min", "regularization_max", "line_search_trials"});
    if (n["max_iterations"]) o.maxIterations = y_.integer(n["max_iterations"], "solver.max_iterations", 1, kMaxIterations);
    if (n["threads"]) o.threads = y_.integer(n["threads"], "solver.threads", 0, kMaxThreads);
    if (n["cost_tolerance"]) o.costTolerance = y_.inRange(n["cost_tolerance"], "solver.cost_tolerance", 0.0, 1.0);
    if (n["expected_decrease_tolerance"])
      o.expectedDecreaseTolerance = y_.inRange(n["expected_decrease_tolerance"], "solver.expected_decrease_tolerance", 0.0, 1.0);
    if (n["regularization_initial"]) o.regularizationInitial = y_.nonNegative(n["regularization_initial"], "solver.regularization_initial");
    if (n["regularization_min"]) o.regularizationMin = y_.positive(n["regularization_min"], "solver.regularization_min");
    if (n["regularization_max"]) o.regularizationMax = y_.positive(n["regularization_max"], "solver.regularization_max");
    if (o.regularizationMax < o.regularizationMin) y_.fail("solver.regularization_max", "a value >= solver.regularization_min");
    if (n["line_search_trials"]) o.lineSearchMaxTrials = y_.integer(n["line_search_trials"], "solver.line_search_trials", 1, 60);
  }

  MpcSettings mpc(const YAML::Node& n, double dt) const {
    const std::string k = "mpc";
    y_.checkKeys(n, k, {"update_period", "plant_rate", "duration", "disturbances"});
    MpcSettings m;
    m.present = true;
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
        b.start = y_.nonNegative(y_.required(d[i], dk, "start"), joinKey(dk, "start"));
        b.duration = y_.positive(y_.required(d[i], dk, "duration"), joinKey(dk, "duration"));
        m.disturbances.push_back(b);
      }
    }
    return m;
  }

  YamlReader y_;
  const YAML::Node& root_;
  const CostTermRegistry& registry_;
  const Model* model_ = nullptr;
  Eigen::VectorXd x0_;
};

}  // namespace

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
