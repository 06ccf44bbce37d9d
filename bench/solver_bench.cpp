// Solver timings at quadruped size: ndx = 36 (2 nv), nu = 12, N = 100 knots, on a random stable
// linear-quadratic problem (solver/linear_quadratic_problem.hpp), so the problem's own cost is
// negligible and the figures are the solver's; and the backward pass on the quadruped's own
// linearization (the emerging-gait scenario at its standing guess); and one MPC update of walking.
#include <benchmark/benchmark.h>

#include <span>
#include <string>
#include <vector>

#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc.hpp"
#include "glissade/solver/ilqr.hpp"
#include "glissade/solver/linear_quadratic_problem.hpp"
#include "glissade/solver/riccati.hpp"
#include "glissade/solver/thread_pool.hpp"

namespace {

using glissade::IlqrSolver;
using glissade::KnotDerivatives;
using glissade::LinearQuadraticProblem;

constexpr int kNdx = 36;
constexpr int kNu = 12;
constexpr int kKnots = 100;

// Time per knot (CPU time, or real time with UseRealTime(); shown with an SI prefix, e.g. "9.9us",
// in seconds in JSON output).
benchmark::Counter timePerKnot() {
  return benchmark::Counter(kKnots, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Times the backward pass over linearizations made beforehand.
void timeBackwardPass(benchmark::State& state, std::span<const KnotDerivatives> knots,
                      const glissade::TerminalDerivatives& terminal, int ndx, int nu) {
  const auto N = knots.size();
  glissade::RiccatiWorkspace riccati(ndx, nu);
  std::vector<Eigen::VectorXd> ks(N, Eigen::VectorXd::Zero(nu));
  std::vector<Eigen::MatrixXd> Ks(N, Eigen::MatrixXd::Zero(nu, ndx));
  for (auto _ : state) {
    const glissade::RiccatiResult result = glissade::riccatiBackwardPass(knots, terminal, 1e-9, riccati, ks, Ks);
    benchmark::DoNotOptimize(result);
    if (!result.success) state.SkipWithError("backward pass failed");
  }
  state.counters["per_knot"] =
      benchmark::Counter(double(N), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_RiccatiBackwardPass(benchmark::State& state) {
  const LinearQuadraticProblem problem = LinearQuadraticProblem::random(kNdx, kNu, kKnots, 1);
  std::vector<KnotDerivatives> knots(kKnots, KnotDerivatives(kNdx, kNu));
  glissade::TerminalDerivatives terminal(kNdx);
  auto ws = problem.createWorkspace();
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(kNdx), u = Eigen::VectorXd::Zero(kNu);
  for (int n = 0; n < kKnots; ++n) problem.linearize(n, x, u, *ws, knots[n]);
  problem.linearizeTerminal(x, *ws, terminal);
  timeBackwardPass(state, knots, terminal, kNdx, kNu);
}
BENCHMARK(BM_RiccatiBackwardPass)->Unit(benchmark::kMicrosecond);

// The quadruped's linearization: N = 100 knots of the emerging-gait problem (1 s at dt = 0.01)
// at the standing guess, made once before timing.
void BM_RiccatiBackwardPassQuadruped(benchmark::State& state) {
  static const glissade::Scenario scenario = glissade::loadScenario(
      std::string(GLISSADE_SOURCE_DIR) + "/scenarios/emerging_gait.yaml", {{"horizon", "1.0"}});
  static const glissade::StageProblem problem = glissade::scenarioProblem(scenario);
  static const glissade::StandingGuess guess = glissade::scenarioGuess(scenario);
  const int N = problem.horizon(), ndx = problem.ndx(), nu = problem.nu();
  std::vector<KnotDerivatives> knots(N, KnotDerivatives(ndx, nu));
  glissade::TerminalDerivatives terminal(ndx);
  auto ws = problem.createWorkspace();
  for (int n = 0; n < N; ++n)
    if (!problem.linearize(n, guess.xs[n], guess.us[n], *ws, knots[n])) state.SkipWithError("linearization failed");
  problem.linearizeTerminal(guess.xs[N], *ws, terminal);
  timeBackwardPass(state, knots, terminal, ndx, nu);
}
BENCHMARK(BM_RiccatiBackwardPassQuadruped)->Unit(benchmark::kMicrosecond);

// One MPC iteration (iterate(): rollout, parallel linearization, backward pass, line search)
// with a closed-loop warm start shifted by one knot; argument: threads.
void BM_IlqrIteration(benchmark::State& state) {
  const LinearQuadraticProblem problem = LinearQuadraticProblem::random(kNdx, kNu, kKnots, 2);
  glissade::SolverOptions options;
  options.threads = static_cast<int>(state.range(0));
  IlqrSolver solver(problem, options);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(kNdx, 0.1);
  solver.solve(x0);
  for (auto _ : state) {
    solver.iterate(x0, {solver.us().subspan(1), solver.xs().subspan(1), solver.Ks().subspan(1)});
    benchmark::DoNotOptimize(solver.cost());
  }
  state.counters["per_knot"] = timePerKnot();
}
BENCHMARK(BM_IlqrIteration)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// One receding-horizon update of walking (scenarios/mpc_walk.yaml: ANYmal, 0.5 s horizon of 50
// knots, one iteration, one thread, the planning problem with drift compensation off): shift by
// one knot, iterate from the plan's predicted state, adopt. 100 updates (1 s of walking) run
// before timing, then 300 timed ones, the walk's 1 s to 4 s.
void BM_MpcWalkUpdate(benchmark::State& state) {
  glissade::Scenario scenario = glissade::loadScenario(std::string(GLISSADE_SOURCE_DIR) + "/scenarios/mpc_walk.yaml");
  scenario.stepper.contact.driftCompensation = false;
  glissade::StageProblem problem = glissade::scenarioProblem(scenario);
  glissade::MpcController controller(problem, glissade::scenarioSolverOptions(scenario, {}));
  const glissade::StandingGuess guess = glissade::scenarioGuess(scenario);
  if (glissade::failed(controller.initialize(scenario.x0, {guess.us, guess.xs, guess.Ks})))
    state.SkipWithError("the first solve failed");
  Eigen::VectorXd x = controller.policy().xs[1];
  for (int k = 0; k < 100; ++k) {
    controller.update(x, 1);
    x = controller.policy().xs[1];
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller.update(x, 1).cost);
    x = controller.policy().xs[1];
  }
  state.counters["updates_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MpcWalkUpdate)->Iterations(300)->UseRealTime()->Unit(benchmark::kMillisecond);

// Latency of a fork-join over N + 1 empty tasks (the linearization's dispatch).
void BM_ThreadPoolDispatch(benchmark::State& state) {
  glissade::ThreadPool pool(static_cast<int>(state.range(0)));
  std::vector<int> out(kKnots + 1, 0);
  auto task = [&out](int i, int thread) { out[i] = thread; };
  for (auto _ : state) {
    pool.parallelFor(kKnots + 1, task);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ThreadPoolDispatch)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
