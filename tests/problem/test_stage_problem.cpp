// The problem layer: every registered cost-term type against finite differences (the shared
// helper of problem/cost_term_check.hpp, on random states), the stage problem's cost model and
// named parts, absolute time, the validation of stacks and stages and allocation-free evaluation
// (the standing initial guess: test_initial_guess.cpp).
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "allocation_counter.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/model/state.hpp"
#include "glissade/numerics/finite_differences.hpp"
#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term_check.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/problem/stage_problem.hpp"
#include "glissade/problem/terms/control_term.hpp"
#include "glissade/problem/terms/state_term.hpp"
#include "glissade/solver/ilqr.hpp"

namespace glissade {
namespace {

const Model& quadruped() {
  static const Model m = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/anymal.yaml");
  return m;
}

Eigen::VectorXd nominalState(const Model& m) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nq() + m.nv());
  x.head(m.nq()) = m.qNominal();
  return x;
}

Eigen::VectorXd randomVector(int n, std::mt19937& rng, double scale) {
  std::normal_distribution<double> d(0.0, scale);
  return Eigen::VectorXd::NullaryExpr(n, [&] { return d(rng); });
}

// A state near the standing pose, moving: base pose and joints perturbed, random velocities.
Eigen::VectorXd randomState(const Model& m, std::mt19937& rng) {
  Eigen::VectorXd x(m.nq() + m.nv());
  stateIntegrate(m, nominalState(m), randomVector(2 * m.nv(), rng, 0.2), x);
  x.segment(7, m.nu()) += randomVector(m.nu(), rng, 0.2);
  x.tail(m.nv()) = randomVector(m.nv(), rng, 0.5);
  return x;
}

// The terms every registered type makes of its example (CostTermType::example).
std::vector<ParsedCostTerm> parseExample(const CostTermRegistry& registry, const std::string& key) {
  const Model& m = quadruped();
  const YamlReader yaml("example of '" + key + "'");
  const Eigen::VectorXd x0 = nominalState(m);
  const CostParseContext context{yaml, m, x0, 1.0, WeightUnits{}};
  std::vector<ParsedCostTerm> parsed;
  registry.find(key)->parse(context, YAML::Load(registry.find(key)->example), "costs." + key, parsed);
  return parsed;
}

// Every cost term of every registered type, in both stacks, as a scenario would have them.
ScenarioCosts everyTerm() {
  const CostTermRegistry registry = CostTermRegistry::builtin();
  ScenarioCosts costs;
  for (const std::string& key : registry.keys())
    for (ParsedCostTerm& p : parseExample(registry, key))
      (p.placement == StagePlacement::Terminal ? costs.terminal : costs.running).add(std::move(p.entry));
  return costs;
}

TEST(CostTerms, EveryRegisteredTypeMatchesFiniteDifferences) {
  const Model& m = quadruped();
  const CostTermRegistry registry = CostTermRegistry::builtin();
  const auto stepper = std::make_shared<const Stepper>(m, StepperOptions{});
  std::mt19937 rng(11);
  int checked = 0;
  for (const std::string& key : registry.keys()) {
    const std::vector<ParsedCostTerm> parsed = parseExample(registry, key);
    ASSERT_FALSE(parsed.empty()) << key;
    for (const ParsedCostTerm& p : parsed) {
      for (int trial = 0; trial < 2; ++trial) {
        const Eigen::VectorXd x = randomState(m, rng), u = randomVector(m.nu(), rng, 10.0);
        const CostTermCheck c = checkCostTerm(stepper, p.entry, 0.0, x, u);
        ASSERT_TRUE(c.evaluated) << key << " / " << p.entry.name;
        EXPECT_GT(c.value, 0.0) << key << " / " << p.entry.name << ": the test point must be in the term's active region";
        EXPECT_LT(c.worst(), 1e-6) << key << " / " << p.entry.name << ": Rx " << c.residualX << ", Ru " << c.residualU
                                   << ", lx " << c.gradientX << ", lu " << c.gradientU << ", Gauss-Newton "
                                   << c.gaussNewton;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 2 * static_cast<int>(registry.keys().size()));
}

TEST(StageProblem, CostGradientsMatchFiniteDifferencesWithEveryTerm) {
  const Model& m = quadruped();
  const ScenarioCosts costs = everyTerm();
  const StageProblem problem(m, StepperOptions{}, costs.running, costs.terminal, 10);
  auto ws = problem.createWorkspace();
  const int nx = problem.nx(), ndx = problem.ndx(), nu = problem.nu();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = randomState(m, rng), u = randomVector(nu, rng, 10.0);
    const int n = 3;  // t = 0.03 s: inside the examples' windows
    KnotDerivatives d(ndx, nu);
    ASSERT_TRUE(problem.linearize(n, x, u, *ws, d));
    auto costOf = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& uu) {
      Eigen::VectorXd next(nx), parts = Eigen::VectorXd::Zero(problem.costPartCount());
      double cost = 0.0;
      EXPECT_TRUE(problem.step(n, xx, uu, *ws, next, cost, parts));
      EXPECT_NEAR(parts.sum(), cost, 1e-12 * (1.0 + std::abs(cost)));
      return cost;
    };
    const Eigen::MatrixXd lxFd = fd::centralDifference(
        [&](const Eigen::VectorXd& xx, Eigen::VectorXd& y) { y = Eigen::VectorXd::Constant(1, costOf(xx, u)); }, x, ndx,
        fd::stateRetraction(m), 1, fd::euclideanDifference());
    const Eigen::MatrixXd luFd = fd::centralDifference(
        [&](const Eigen::VectorXd& uu, Eigen::VectorXd& y) { y = Eigen::VectorXd::Constant(1, costOf(x, uu)); }, u);
    EXPECT_LT(fd::relativeError(d.lx.transpose(), lxFd), 1e-6);
    EXPECT_LT(fd::relativeError(d.lu.transpose(), luFd), 1e-6);
    // The Gauss-Newton model is symmetric positive semidefinite.
    Eigen::MatrixXd H(ndx + nu, ndx + nu);
    H << d.lxx, d.lux.transpose(), d.lux, d.luu;
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), -1e-9 * H.norm());

    TerminalDerivatives t(ndx);
    ASSERT_TRUE(problem.linearizeTerminal(x, *ws, t));
    const Eigen::MatrixXd ltFd = fd::centralDifference(
        [&](const Eigen::VectorXd& xx, Eigen::VectorXd& y) {
          Eigen::VectorXd parts = Eigen::VectorXd::Zero(problem.costPartCount());
          double cost = 0.0;
          problem.terminalCost(xx, *ws, cost, parts);
          y = Eigen::VectorXd::Constant(1, cost);
        },
        x, ndx, fd::stateRetraction(m), 1, fd::euclideanDifference());
    EXPECT_LT(fd::relativeError(t.lx.transpose(), ltFd), 1e-6);
  }
}

// summary.json reports every term by its name: the problem's parts are the running terms, then
// the terminal ones, each name once.
TEST(StageProblem, CostPartsAreTheTermNames) {
  const Model& m = quadruped();
  const ScenarioCosts costs = everyTerm();
  const StageProblem problem(m, StepperOptions{}, costs.running, costs.terminal, 4);
  ASSERT_EQ(problem.costPartCount(), costs.running.size() + costs.terminal.size());
  for (int i = 0; i < costs.running.size(); ++i) EXPECT_EQ(problem.costPartName(i), costs.running.entries()[i].name);
  for (int i = 0; i < costs.terminal.size(); ++i)
    EXPECT_EQ(problem.costPartName(costs.running.size() + i), costs.terminal.entries()[i].name);
}

// On a purely quadratic residual the Gauss-Newton Hessian is the exact Hessian: on the joint and
// velocity components (Euclidean) the second derivative of a state term is exactly 2 W.
TEST(StageProblem, GaussNewtonHessianOfAStateTermIsTwiceTheWeights) {
  const Model& m = quadruped();
  const int ndx = 2 * m.nv();
  const Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(ndx, 1.0, 2.0);
  CostStack running;
  running.add({"r", std::make_shared<const StateTerm>(m, nominalState(m)), Activation::quadratic(weights), {}});
  const StageProblem problem(m, StepperOptions{}, running, CostStack{}, 5);
  auto ws = problem.createWorkspace();
  KnotDerivatives d(ndx, m.nu());
  ASSERT_TRUE(problem.linearize(0, nominalState(m), Eigen::VectorXd::Zero(m.nu()), *ws, d));
  EXPECT_LT((d.lxx - Eigen::MatrixXd((2.0 * weights).asDiagonal())).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CostTerms, TimeWindowsIncludeTheirStartAndExcludeTheirEnd) {
  EXPECT_TRUE(active({}, 3.0));
  EXPECT_TRUE(active({{0.2, 0.5}}, 0.2));
  EXPECT_TRUE(active({{0.2, 0.5}}, 0.2 - 1e-12));  // a knot time rounded below the start
  EXPECT_FALSE(active({{0.2, 0.5}}, 0.5));
  EXPECT_FALSE(active({{0.2, 0.5}}, 0.5 - 1e-12));  // ... and below the end
  EXPECT_TRUE(active({{0.0, 0.1}, {0.4, 0.6}}, 0.45));
  EXPECT_FALSE(active({{0.0, 0.1}, {0.4, 0.6}}, 0.3));
}

// Knot n is evaluated at startTime() + n dt: moving the start time moves which knots a window
// acts on, as the MPC does when it shifts.
TEST(StageProblem, WindowsAreInAbsoluteTime) {
  const Model& m = quadruped();
  Eigen::VectorXd reference = nominalState(m);
  reference[1] += 0.1;
  CostStack running;
  running.add({"shift", std::make_shared<const StateTerm>(m, reference),
               Activation::quadratic(Eigen::VectorXd::Ones(2 * m.nv())), {{1.0, 1.2}}});
  StageProblem problem(m, StepperOptions{}, running, CostStack{}, 50);
  auto ws = problem.createWorkspace();
  const Eigen::VectorXd x = nominalState(m), u = Eigen::VectorXd::Zero(m.nu());
  auto value = [&](int n) {
    Eigen::VectorXd next(problem.nx()), parts = Eigen::VectorXd::Zero(1);
    double cost = 0.0;
    EXPECT_TRUE(problem.step(n, x, u, *ws, next, cost, parts));
    return parts[0];
  };
  EXPECT_EQ(value(10), 0.0);
  problem.setStartTime(0.95);
  EXPECT_EQ(problem.time(5), 0.95 + 5 * 0.01);
  EXPECT_EQ(value(4), 0.0);   // 0.99 s
  EXPECT_GT(value(5), 0.0);   // 1.00 s
  EXPECT_GT(value(24), 0.0);  // 1.19 s
  EXPECT_EQ(value(25), 0.0);  // 1.20 s
  EXPECT_THROW(problem.setStartTime(std::nan("")), std::invalid_argument);
}

TEST(CostStack, RejectsInvalidEntries) {
  const Model& m = quadruped();
  const auto term = std::make_shared<const ControlTerm>(m);
  const Activation weights = Activation::quadratic(Eigen::VectorXd::Ones(m.nu()));
  CostStack stack;
  stack.add({"input", term, weights, {}});
  EXPECT_THROW(stack.add({"input", term, weights, {}}), std::invalid_argument);              // name used
  EXPECT_THROW(stack.add({"", term, weights, {}}), std::invalid_argument);                   // no name
  EXPECT_THROW(stack.add({"other", nullptr, weights, {}}), std::invalid_argument);           // no term
  EXPECT_THROW(stack.add({"small", term, Activation::quadratic(Eigen::VectorXd::Ones(3)), {}}),
               std::invalid_argument);                                                       // wrong size
  EXPECT_THROW(stack.add({"late", term, weights, {{0.5, 0.5}}}), std::invalid_argument);     // empty window
  EXPECT_THROW(Activation::quadratic(-Eigen::VectorXd::Ones(2)), std::invalid_argument);
  EXPECT_THROW(Activation::bounds(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1)),
               std::invalid_argument);
  // A terminal stage has no control.
  EXPECT_THROW(StageModel(m, std::make_shared<const FlatGround>(0.0), stack), std::invalid_argument);
}

TEST(Activation, BoundsPenalizeOnlyOutsideTheirInterval) {
  const Activation a = Activation::bounds(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(-1.0, -1.0, -1.0),
                                          Eigen::Vector3d(1.0, 1.0, 1.0));
  Eigen::VectorXd g(3), h(3);
  EXPECT_EQ(a.evaluate(Eigen::Vector3d(0.5, -0.5, 1.0), &g, &h), 0.0);
  EXPECT_TRUE(g.isZero(0.0));
  EXPECT_TRUE(h.isZero(0.0));
  EXPECT_DOUBLE_EQ(a.evaluate(Eigen::Vector3d(1.5, -3.0, 0.0), &g, &h), 1.0 * 0.25 + 2.0 * 4.0);
  EXPECT_EQ(g, Eigen::Vector3d(2.0 * 0.5, 2.0 * 2.0 * -2.0, 0.0));
  EXPECT_EQ(h, Eigen::Vector3d(2.0, 4.0, 0.0));
}

TEST(StageProblem, LinearizationDoesNotAllocate) {
  const Model& m = quadruped();
  const ScenarioCosts costs = everyTerm();
  const StageProblem problem(m, StepperOptions{}, costs.running, costs.terminal, 10);
  auto ws = problem.createWorkspace();
  std::mt19937 rng(5);
  KnotDerivatives d(problem.ndx(), problem.nu());
  TerminalDerivatives t(problem.ndx());
  Eigen::VectorXd x = randomState(m, rng), next(problem.nx()), parts = Eigen::VectorXd::Zero(problem.costPartCount());
  const Eigen::VectorXd u = randomVector(problem.nu(), rng, 5.0);
  double cost = 0.0;
  problem.linearize(1, x, u, *ws, d);
  testing::AllocationCounter counter;
  problem.step(1, x, u, *ws, next, cost, parts);
  problem.linearize(1, x, u, *ws, d);
  problem.terminalCost(x, *ws, cost, parts);
  problem.linearizeTerminal(x, *ws, t);
  EXPECT_EQ(counter.count(), 0u);
}

// The solver on the quadruped's problem with every term: rollouts through the contact step,
// linearization, backward pass and line search allocate nothing once the solver exists (one
// thread: the counter sees the calling thread only).
TEST(StageProblem, SolverIterationsDoNotAllocate) {
  const Model& m = quadruped();
  const int knots = 5;
  const ScenarioCosts costs = everyTerm();
  const StageProblem problem(m, StepperOptions{}, costs.running, costs.terminal, knots);
  SolverOptions options;
  options.threads = 1;
  options.maxIterations = 2;
  IlqrSolver solver(problem, options);
  const Eigen::VectorXd x0 = nominalState(m);
  const StandingGuess guess = standingGuess(m, StepperOptions{}, x0, InitialGuess::GravityCompensation, knots);
  {
    testing::AllocationCounter counter;
    solver.solve(x0, WarmStart{guess.us, guess.xs, guess.Ks});
    EXPECT_EQ(counter.count(), 0u);
  }
  ASSERT_FALSE(failed(solver.status())) << toString(solver.status());
  testing::AllocationCounter counter;
  for (int k = 0; k < 2; ++k) solver.iterate(x0, {solver.us(), solver.xs(), solver.Ks()});
  EXPECT_EQ(counter.count(), 0u);
}

// Each thread evaluates knots with its own stage data: the solution and every iteration's cost
// are the same bits for any thread count, with every term type in the stages.
TEST(StageProblem, SolutionsAreBitIdenticalForAnyThreadCount) {
  const Model& m = quadruped();
  const int knots = 8;
  const ScenarioCosts costs = everyTerm();
  const StageProblem problem(m, StepperOptions{}, costs.running, costs.terminal, knots);
  const Eigen::VectorXd x0 = nominalState(m);
  const StandingGuess guess = standingGuess(m, StepperOptions{}, x0, InitialGuess::GravityCompensation, knots);
  auto run = [&](int threads) {
    SolverOptions options;
    options.threads = threads;
    options.maxIterations = 4;
    IlqrSolver solver(problem, options);
    solver.solve(x0, WarmStart{guess.us, guess.xs, guess.Ks});
    std::vector<double> costs;
    for (const IterationStatistics& it : solver.iterations()) costs.push_back(it.cost);
    return std::make_tuple(costs, std::vector<Eigen::VectorXd>(solver.us().begin(), solver.us().end()),
                           std::vector<Eigen::VectorXd>(solver.xs().begin(), solver.xs().end()), solver.costParts());
  };
  const auto one = run(1);
  ASSERT_GE(std::get<0>(one).size(), 2u);
  EXPECT_TRUE(run(2) == one);
}

}  // namespace
}  // namespace glissade
