// A cost term written outside the library, as docs/extending.md describes it: one file with the
// term, its parser and an example, and one line that registers it on a registry of one's own.
// Its derivatives pass the shared check, a scenario uses it through that registry, and the
// optimized motion does what the term asks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <filesystem>
#include <random>

#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/model/state.hpp"
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term_check.hpp"

namespace glissade {
namespace {

// --- the term: r = z_base - h, the base height above a target [m] -----------------------------

class BaseHeightTerm final : public CostTerm {
 public:
  BaseHeightTerm(const Model& model, double height) : nq_(model.nq()), height_(height) {}
  int residualSize() const override { return 1; }
  bool dependsOnControl() const override { return false; }
  void residual(const StagePoint& p, CostTermData& d) const override { d.r[0] = p.x[2] - height_; }
  void jacobians(const StagePoint& p, CostTermData& d) const override {
    // p' = p + R dp_B (model/state.hpp): d z / d dp_B is the third row of the base rotation.
    d.Rx.setZero();
    d.Rx.block<1, 3>(0, 0) = baseRotation(p.x.head(nq_)).row(2);
  }

 private:
  int nq_;
  double height_;
};

// `base_height: {height: m, weight: w, windows: [[t0, t1], ...]}` (running).
CostTermType baseHeightType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            c.yaml.checkKeys(node, key, {"height", "weight", "windows"});
            const double height = c.yaml.positive(c.yaml.required(node, key, "height"), joinKey(key, "height"));
            const double weight = c.yaml.nonNegative(c.yaml.required(node, key, "weight"), joinKey(key, "weight"));
            out.push_back({StagePlacement::Running, key,
                           CostEntry{"base_height", std::make_shared<const BaseHeightTerm>(c.model, height),
                                     Activation::quadratic(Eigen::VectorXd::Constant(1, weight)),
                                     c.windows(node["windows"], joinKey(key, "windows"))}});
          },
          "{height: 0.45, weight: 1000}"};
}

// --- its use ------------------------------------------------------------------------------------

CostTermRegistry registryWithBaseHeight() {
  CostTermRegistry registry = CostTermRegistry::builtin();
  registry.add("base_height", baseHeightType());  // the one registration line
  return registry;
}

std::string writeScenario(const std::string& name, const std::string& costs) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "glissade_custom_term";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".yaml");
  std::ofstream(file) << "robot: " << GLISSADE_SOURCE_DIR << "/models/anymal/anymal.yaml\n"
                      << "horizon: 0.4\nsolver: {max_iterations: 40, threads: 1}\ncosts:\n"
                      << "  regularization: {base_orientation: [100, 100, 100], joint_position: 1, "
                         "base_linear_velocity: [1, 1, 1], base_angular_velocity: [1, 1, 1], joint_velocity: 0.01}\n"
                      << "  input: 1e-3\n"
                      << costs;
  return file.string();
}

TEST(CustomCostTerm, PassesTheSharedDerivativeCheck) {
  const CostTermRegistry registry = registryWithBaseHeight();
  const Scenario s = loadScenario(writeScenario("check", "  base_height: {height: 0.45, weight: 1000}\n"), {}, registry);
  const auto stepper = std::make_shared<const Stepper>(*s.model, s.stepper);
  const CostEntry& entry = s.costs.running.entries()[s.costs.running.find("base_height")];
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 0.2);
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::VectorXd x = s.x0, dx = Eigen::VectorXd::NullaryExpr(2 * s.model->nv(), [&] { return n(rng); });
    stateIntegrate(*s.model, s.x0, dx, x);
    const CostTermCheck c = checkCostTerm(stepper, entry, 0.0, x, Eigen::VectorXd::Zero(s.model->nu()));
    ASSERT_TRUE(c.evaluated);
    EXPECT_GT(c.value, 0.0);
    EXPECT_LT(c.worst(), 1e-6);
  }
}

TEST(CustomCostTerm, AScenarioUsesItAndTheOptimizedBaseGoesDown) {
  const CostTermRegistry registry = registryWithBaseHeight();
  const double target = 0.45;  // the nominal base height is 0.488 m
  const Scenario s = loadScenario(writeScenario("optimize", "  base_height: {height: 0.45, weight: 20000, windows: [[0.2, 0.4]]}\n"),
                                  {}, registry);
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_FALSE(failed(o.status)) << toString(o.status);
  // Reported under its name, like every term.
  const auto name = std::find(o.costPartNames.begin(), o.costPartNames.end(), "base_height");
  ASSERT_NE(name, o.costPartNames.end());
  EXPECT_GT(o.costParts[name - o.costPartNames.begin()], 0.0);
  // Before the window the base stays up; inside it the base is held near the target.
  EXPECT_GT(o.plan.q[5][2], target + 0.03);
  for (int n = 25; n < 40; ++n) EXPECT_NEAR(o.plan.q[n][2], target, 0.01) << "knot " << n;
  // Without the registration the key is unknown: the scenario is rejected naming the key.
  try {
    loadScenario(writeScenario("unregistered", "  base_height: {height: 0.45, weight: 1}\n"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "costs.base_height");
  }
}

}  // namespace
}  // namespace glissade
