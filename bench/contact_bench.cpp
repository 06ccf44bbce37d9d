// Time per solve of the contact problem on quadruped-like problems (contact/cone_qp.hpp), for the
// relaxed problem (1) of the paper (coneQpSolve) and the exact Coulomb option (coulombSolve).
//
// Every benchmark cycles over 64 instances of its scenario, generated before timing from the
// Delassus matrix of a standing 30 kg robot (tests/contact/contact_problems.hpp) with the
// complementarity correction and drift compensation added. "cold": no initial guess. "warm":
// the guess is the solution (same friction model) of the same instance with c perturbed by 2%
// (the previous time step of a smooth motion); copying the guess into f is inside the timed loop
// (a few ns).
// Counters: mean interior-point, relaxed Newton, Coulomb Newton and fixed-point iterations per
// solve, and solves that did not converge (must be 0).
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "../tests/contact/contact_problems.hpp"
#include "glissade/contact/cone_qp.hpp"

namespace {

using glissade::ConeQpOptions;
using glissade::ConeQpSolver;
using glissade::FrictionModel;
using glissade::testing::ConeQpProblem;
using glissade::testing::FootState;

void contactSolve(benchmark::State& state, std::vector<FootState> feet, bool warm, FrictionModel model) {
  constexpr int kInstances = 64;
  const glissade::testing::RobotSketch robot =
      glissade::testing::standingRobot(static_cast<int>(feet.size()));
  std::mt19937 rng(2024);
  std::normal_distribution<double> noise(0.0, 0.02);
  ConeQpSolver solver(8);
  std::vector<ConeQpProblem> problems;
  std::vector<Eigen::VectorXd> guesses, mus;
  for (int k = 0; k < kInstances; ++k) {
    problems.push_back(glissade::testing::contactProblem(robot, feet, rng));
    mus.push_back(glissade::testing::uniformMu(problems.back().c, problems.back().mu));
    ConeQpProblem previous = problems.back();
    for (Eigen::Index i = 0; i < previous.c.size(); ++i) previous.c[i] *= 1.0 + noise(rng);
    Eigen::VectorXd guess = Eigen::VectorXd::Zero(previous.c.size());
    solver.solve(previous.G, previous.c, mus.back(), guess, {}, model);
    guesses.push_back(guess);
  }
  ConeQpOptions options;
  options.useInitialGuess = warm;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(feet.size()));
  long iterations = 0, newton = 0, coulomb = 0, fixedPoint = 0, failures = 0, solves = 0;
  for (auto _ : state) {
    const int k = static_cast<int>(solves % kInstances);
    if (warm) f = guesses[k];
    const auto result = solver.solve(problems[k].G, problems[k].c, mus[k], f, options, model);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
    iterations += result.iterations;
    newton += result.newtonIterations;
    coulomb += result.coulombIterations;
    fixedPoint += result.fixedPointIterations;
    failures += result.converged() ? 0 : 1;
    ++solves;
  }
  const double n = static_cast<double>(std::max(solves, 1L));
  state.counters["ipm_it"] = static_cast<double>(iterations) / n;
  state.counters["newton_it"] = static_cast<double>(newton) / n;
  if (model == FrictionModel::Coulomb) {
    state.counters["coulomb_it"] = static_cast<double>(coulomb) / n;
    state.counters["fixed_point_it"] = static_cast<double>(fixedPoint) / n;
  }
  state.counters["failures"] = static_cast<double>(failures);
}

void coneQpSolve(benchmark::State& state, std::vector<FootState> feet, bool warm) {
  contactSolve(state, std::move(feet), warm, FrictionModel::Relaxed);
}

void coulombSolve(benchmark::State& state, std::vector<FootState> feet, bool warm) {
  contactSolve(state, std::move(feet), warm, FrictionModel::Coulomb);
}

constexpr FootState St = FootState::Stick;
constexpr FootState Sl = FootState::Slide;
constexpr FootState Ai = FootState::Air;

}  // namespace

BENCHMARK_CAPTURE(coneQpSolve, quadruped_all_stick_cold, std::vector<FootState>{St, St, St, St}, false);
BENCHMARK_CAPTURE(coneQpSolve, quadruped_two_slide_cold, std::vector<FootState>{Sl, St, St, Sl}, false);
BENCHMARK_CAPTURE(coneQpSolve, quadruped_two_in_air_cold, std::vector<FootState>{Ai, St, St, Ai}, false);
BENCHMARK_CAPTURE(coneQpSolve, octopod_mixed_cold,
                  std::vector<FootState>{St, Ai, St, Sl, St, Ai, Sl, St}, false);
BENCHMARK_CAPTURE(coneQpSolve, octopod_all_stick_cold,
                  std::vector<FootState>{St, St, St, St, St, St, St, St}, false);
BENCHMARK_CAPTURE(coneQpSolve, quadruped_all_stick_warm, std::vector<FootState>{St, St, St, St}, true);
BENCHMARK_CAPTURE(coneQpSolve, quadruped_two_slide_warm, std::vector<FootState>{Sl, St, St, Sl}, true);
BENCHMARK_CAPTURE(coneQpSolve, quadruped_two_in_air_warm, std::vector<FootState>{Ai, St, St, Ai}, true);
BENCHMARK_CAPTURE(coneQpSolve, octopod_mixed_warm,
                  std::vector<FootState>{St, Ai, St, Sl, St, Ai, Sl, St}, true);

BENCHMARK_CAPTURE(coulombSolve, quadruped_all_stick_cold, std::vector<FootState>{St, St, St, St}, false);
BENCHMARK_CAPTURE(coulombSolve, quadruped_two_slide_cold, std::vector<FootState>{Sl, St, St, Sl}, false);
BENCHMARK_CAPTURE(coulombSolve, quadruped_two_in_air_cold, std::vector<FootState>{Ai, St, St, Ai}, false);
BENCHMARK_CAPTURE(coulombSolve, octopod_mixed_cold,
                  std::vector<FootState>{St, Ai, St, Sl, St, Ai, Sl, St}, false);
BENCHMARK_CAPTURE(coulombSolve, quadruped_all_stick_warm, std::vector<FootState>{St, St, St, St}, true);
BENCHMARK_CAPTURE(coulombSolve, quadruped_two_slide_warm, std::vector<FootState>{Sl, St, St, Sl}, true);
BENCHMARK_CAPTURE(coulombSolve, quadruped_two_in_air_warm, std::vector<FootState>{Ai, St, St, Ai}, true);
BENCHMARK_CAPTURE(coulombSolve, octopod_mixed_warm,
                  std::vector<FootState>{St, Ai, St, Sl, St, Ai, Sl, St}, true);
