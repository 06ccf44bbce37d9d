#include "glissade/mpc/mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>

namespace glissade {

namespace {

template <class T>
void shiftForward(std::vector<T>& items, int knots) {
  const int last = static_cast<int>(items.size()) - 1;
  for (int n = 0; n <= last; ++n) items[n] = items[std::min(n + knots, last)];
}

}  // namespace

void shiftPolicy(FeedbackPolicy& policy, int knots) {
  if (knots < 0) throw std::invalid_argument("shiftPolicy: knots must be >= 0");
  if (knots == 0) return;
  shiftForward(policy.xs, knots);
  shiftForward(policy.us, knots);
  shiftForward(policy.Ks, knots);
}

MpcController::MpcController(ShootingProblem& problem, const SolverOptions& solver, int iterationsPerUpdate)
    : problem_(problem), solver_(problem, solver), law_(problem), iterationsPerUpdate_(iterationsPerUpdate) {
  if (iterationsPerUpdate < 1) throw std::invalid_argument("MpcController: iterationsPerUpdate must be >= 1");
  const int N = problem.horizon();
  policy_.xs.assign(N + 1, Eigen::VectorXd::Zero(problem.nx()));
  policy_.us.assign(N, Eigen::VectorXd::Zero(problem.nu()));
  policy_.Ks.assign(N, Eigen::MatrixXd::Zero(problem.nu(), problem.ndx()));
}

void MpcController::adopt() {
  std::copy(solver_.xs().begin(), solver_.xs().end(), policy_.xs.begin());
  std::copy(solver_.us().begin(), solver_.us().end(), policy_.us.begin());
  std::copy(solver_.Ks().begin(), solver_.Ks().end(), policy_.Ks.begin());
}

SolverStatus MpcController::initialize(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess, double t0) {
  startTime_ = t0;
  knots_ = 0;
  problem_.setStartTime(t0);
  const SolverStatus status = solver_.solve(x0, guess);
  if (!failed(status)) adopt();
  return status;
}

const MpcUpdate& MpcController::update(const Eigen::Ref<const Eigen::VectorXd>& x, int elapsedKnots) {
  const auto start = std::chrono::steady_clock::now();
  shiftPolicy(policy_, elapsedKnots);
  knots_ += elapsedKnots;
  problem_.setStartTime(startTime_ + static_cast<double>(knots_) * problem_.timeStep());
  last_.status = solver_.iterate(x, WarmStart{policy_.us, policy_.xs, policy_.Ks});
  last_.iterations = 1;
  for (; last_.iterations < iterationsPerUpdate_ && !failed(last_.status) && !converged(last_.status); ++last_.iterations)
    last_.status = solver_.iterate(x, WarmStart{solver_.us(), solver_.xs(), solver_.Ks()});
  last_.adopted = !failed(last_.status);
  if (last_.adopted) adopt();
  last_.computeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  last_.cost = solver_.cost();
  const std::span<const IterationStatistics> iterations = solver_.iterations();
  last_.stepSize = iterations.empty() ? 0.0 : iterations.back().stepSize;
  last_.lineSearchTrials = iterations.empty() ? 0 : iterations.back().lineSearchTrials;
  return last_;
}

void MpcController::control(double sinceUpdate, const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> u) {
  law_.control(policy_, sinceUpdate / problem_.timeStep(), x, u);
}

}  // namespace glissade
