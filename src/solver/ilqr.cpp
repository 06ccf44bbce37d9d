#include "glissade/solver/ilqr.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace glissade {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Messages are only composed on failure: the checks run on every solve() and must not allocate.
[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

void require(bool condition, const char* message) {
  if (!condition) fail(message);
}

const SolverOptions& validated(const SolverOptions& o) {
  require(o.maxIterations >= 1, "SolverOptions.maxIterations must be >= 1");
  require(o.threads >= 0, "SolverOptions.threads must be >= 0");
  require(o.costTolerance >= 0.0, "SolverOptions.costTolerance must be >= 0");
  require(o.expectedDecreaseTolerance >= 0.0, "SolverOptions.expectedDecreaseTolerance must be >= 0");
  require(o.regularizationMin > 0.0 && o.regularizationMin <= o.regularizationMax,
          "SolverOptions.regularizationMin must be in (0, regularizationMax]");
  require(std::isfinite(o.regularizationMax), "SolverOptions.regularizationMax must be finite");
  require(o.regularizationInitial >= 0.0 && o.regularizationInitial <= o.regularizationMax,
          "SolverOptions.regularizationInitial must be in [0, regularizationMax]");
  require(o.stationaryWindow >= 1, "SolverOptions.stationaryWindow must be >= 1");
  require(o.stationaryTolerance >= 0.0, "SolverOptions.stationaryTolerance must be >= 0");
  require(o.controlStepTolerance >= 0.0, "SolverOptions.controlStepTolerance must be >= 0");
  require(o.regularizationFactor > 1.0 && std::isfinite(o.regularizationFactor),
          "SolverOptions.regularizationFactor must be > 1");
  require(o.maxStepSize > 0.0 && o.maxStepSize <= 1.0, "SolverOptions.maxStepSize must be in (0, 1]");
  require(o.stepShrink > 0.0 && o.stepShrink < 1.0, "SolverOptions.stepShrink must be in (0, 1)");
  require(o.lineSearchMaxTrials >= 1, "SolverOptions.lineSearchMaxTrials must be >= 1");
  require(o.armijo >= 0.0 && o.armijo < 1.0, "SolverOptions.armijo must be in [0, 1)");
  return o;
}

// x / |scale|, finite for finite x (a zero scale counts as the smallest normal number).
double relative(double x, double scale) {
  const double r = x / std::max(std::abs(scale), std::numeric_limits<double>::min());
  return std::clamp(r, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
}

int positive(int value, const char* what) {
  if (value < 1) fail(std::string("ShootingProblem.") + what + "() must be >= 1");
  return value;
}

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware == 0 ? 1 : static_cast<int>(hardware);
}

// Element i of a guess sequence padded with its last element.
template <class T>
const T& padded(std::span<const T> sequence, int i) {
  return sequence[std::min<std::size_t>(static_cast<std::size_t>(i), sequence.size() - 1)];
}

template <class T>
void requireSequence(std::span<const T> sequence, int maxLength, Eigen::Index rows, Eigen::Index cols,
                     const char* what) {
  if (sequence.size() > static_cast<std::size_t>(maxLength))
    fail(std::string("WarmStart.") + what + " is longer than the trajectory");
  for (const T& e : sequence)
    if (e.rows() != rows || e.cols() != cols || !e.allFinite())
      fail(std::string("WarmStart.") + what + ": an element has the wrong size or is not finite");
}

}  // namespace

const char* toString(SolverStatus status) {
  switch (status) {
    case SolverStatus::ConvergedExpectedDecrease: return "converged (expected decrease)";
    case SolverStatus::ConvergedCostDecrease: return "converged (cost decrease)";
    case SolverStatus::ConvergedCostStationary: return "converged (cost stationary)";
    case SolverStatus::ConvergedControlStep: return "converged (control step)";
    case SolverStatus::IterationLimit: return "iteration limit";
    case SolverStatus::FailedInitialRollout: return "failed (initial rollout)";
    case SolverStatus::FailedLinearization: return "failed (linearization)";
    case SolverStatus::Stalled: return "stalled (no descent at maximum regularization)";
    case SolverStatus::FailedRegularization: return "failed (regularization limit)";
  }
  return "unknown";
}

bool converged(SolverStatus status) {
  return status == SolverStatus::ConvergedExpectedDecrease || status == SolverStatus::ConvergedCostDecrease ||
         status == SolverStatus::ConvergedCostStationary || status == SolverStatus::ConvergedControlStep;
}

bool failed(SolverStatus status) {
  return status == SolverStatus::FailedInitialRollout || status == SolverStatus::FailedLinearization ||
         status == SolverStatus::FailedRegularization;
}

IlqrSolver::IlqrSolver(const ShootingProblem& problem, const SolverOptions& options)
    : problem_(problem),
      options_(validated(options)),
      nx_(positive(problem.nx(), "nx")),
      ndx_(positive(problem.ndx(), "ndx")),
      nu_(positive(problem.nu(), "nu")),
      N_(positive(problem.horizon(), "horizon")),
      parts_(problem.costPartCount()),
      pool_(resolveThreads(options.threads)),
      x0_(Eigen::VectorXd::Zero(nx_)),
      terminalDerivatives_(ndx_),
      riccati_(ndx_, nu_),
      mu_(options.regularizationInitial) {
  require(parts_ >= 0, "ShootingProblem.costPartCount() must be >= 0");
  for (int t = 0; t < pool_.size(); ++t) workspaces_.push_back(problem.createWorkspace());

  auto sized = [this] {
    Trajectory t;
    t.xs.assign(static_cast<std::size_t>(N_) + 1, Eigen::VectorXd::Zero(nx_));
    t.us.assign(static_cast<std::size_t>(N_), Eigen::VectorXd::Zero(nu_));
    t.parts = Eigen::VectorXd::Zero(parts_);
    t.cost = std::numeric_limits<double>::infinity();
    return t;
  };
  nominal_ = sized();
  backup_ = sized();
  const int slots = options_.speculativeLineSearch ? pool_.size() : 1;
  for (int s = 0; s < slots; ++s) {
    trials_.push_back(sized());
    trialDx_.push_back(Eigen::VectorXd::Zero(ndx_));
  }
  ks_.assign(static_cast<std::size_t>(N_), Eigen::VectorXd::Zero(nu_));
  Ks_.assign(static_cast<std::size_t>(N_), Eigen::MatrixXd::Zero(nu_, ndx_));
  derivatives_.assign(static_cast<std::size_t>(N_), KnotDerivatives(ndx_, nu_));
  knotReady_ = std::make_unique<std::atomic<int>[]>(static_cast<std::size_t>(N_) + 1);
  statistics_.resize(static_cast<std::size_t>(options_.maxIterations));
  for (IterationStatistics& s : statistics_) s.costParts = Eigen::VectorXd::Zero(parts_);
}

IlqrSolver::~IlqrSolver() = default;

std::span<const IterationStatistics> IlqrSolver::iterations() const {
  return {statistics_.data(), static_cast<std::size_t>(iterationsDone_)};
}

SolverStatus IlqrSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess) {
  mu_ = options_.regularizationInitial;
  return run(x0, guess, options_.maxIterations);
}

SolverStatus IlqrSolver::iterate(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess) {
  return run(x0, guess, 1);
}

bool IlqrSolver::loadGuess(const WarmStart& guess) {
  require(guess.xs.empty() == guess.Ks.empty(), "WarmStart: xs and Ks must be given together");
  requireSequence(guess.us, N_, nu_, 1, "us");
  requireSequence(guess.xs, N_ + 1, nx_, 1, "xs");
  requireSequence(guess.Ks, N_, nu_, ndx_, "Ks");
  // Forward copies: a guess aliasing our own storage shifted forward reads indices >= n only.
  for (int n = 0; n < N_; ++n) {
    if (guess.us.empty())
      nominal_.us[n].setZero();
    else
      nominal_.us[n] = padded(guess.us, n);
    ks_[n].setZero();
  }
  const bool closedLoop = !guess.xs.empty();
  for (int n = 0; n < N_; ++n) {
    if (closedLoop)
      Ks_[n] = padded(guess.Ks, n);
    else
      Ks_[n].setZero();
  }
  if (closedLoop)
    for (int n = 0; n <= N_; ++n) nominal_.xs[n] = padded(guess.xs, n);
  return closedLoop;
}

void IlqrSolver::rollout(Trajectory& out, double alpha, bool feedback, int thread, Eigen::VectorXd& dx) const {
  ProblemWorkspace& ws = *workspaces_[thread];
  out.parts.setZero();
  out.cost = 0.0;
  out.failedKnot = -1;
  out.xs[0] = x0_;
  double stageCost = 0.0;
  for (int n = 0; n < N_; ++n) {
    Eigen::VectorXd& u = out.us[n];
    u = nominal_.us[n];
    if (feedback) {
      problem_.difference(nominal_.xs[n], out.xs[n], dx);
      u.noalias() += Ks_[n] * dx;
      u += alpha * ks_[n];
    }
    if (!u.allFinite() || !problem_.step(n, out.xs[n], u, ws, out.xs[n + 1], stageCost, out.parts) ||
        !std::isfinite(stageCost) || !out.xs[n + 1].allFinite()) {
      out.failedKnot = n;
      return;
    }
    out.cost += stageCost;
  }
  if (!problem_.terminalCost(out.xs[N_], ws, stageCost, out.parts) || !std::isfinite(stageCost)) {
    out.failedKnot = N_;
    return;
  }
  out.cost += stageCost;
  if (!std::isfinite(out.cost) || !out.parts.allFinite()) out.failedKnot = N_;
}

int IlqrSolver::linearizeAll() {
  for (int n = 0; n <= N_; ++n) knotReady_[n].store(0);
  passNext_.store(N_);
  auto task = [this](int i, int thread) {
    const int n = N_ - i;  // the last knot first: the backward pass follows the linearization
    ProblemWorkspace& ws = *workspaces_[thread];
    bool ok;
    if (n < N_) {
      KnotDerivatives& d = derivatives_[n];
      ok = problem_.linearize(n, nominal_.xs[n], nominal_.us[n], ws, d) && d.allFinite();
    } else {
      ok = problem_.linearizeTerminal(nominal_.xs[N_], ws, terminalDerivatives_) && terminalDerivatives_.allFinite();
    }
    knotReady_[n].store(ok ? 1 : 2);
    advanceBackwardPass();
  };
  pool_.parallelFor(N_ + 1, task);
  int failures = 0;
  for (int n = 0; n <= N_; ++n) failures += knotReady_[n].load() == 2;
  return failures;
}

void IlqrSolver::advanceBackwardPass() {
  // Whoever holds passBusy_ runs every step whose knot is ready; a thread that finds it taken
  // leaves, and the holder looks again after releasing it, so no ready knot is left behind.
  for (;;) {
    if (passBusy_.exchange(true)) return;
    int m = passNext_.load();
    while (m >= 0 && knotReady_[m].load() == 1) {
      if (m == N_) {
        riccatiBegin(terminalDerivatives_, riccati_, pipelinedPass_);
      } else if (!riccatiStep(m, derivatives_[m], mu_, riccati_, ks_[m], Ks_[m], pipelinedPass_)) {
        m = -1;  // ended at a failed factorization (pipelinedPass_.failedKnot says where)
        break;
      }
      --m;
    }
    if (m >= 0 && knotReady_[m].load() == 2) m = -2;  // a failed linearization stops the pass
    passNext_.store(m);
    passBusy_.store(false);
    if (m < 0 || knotReady_[m].load() != 1) return;
  }
}

bool IlqrSolver::computePolicy(double regularization) {
  if (!std::isfinite(regularization) || regularization < 0.0)
    throw std::invalid_argument("IlqrSolver::computePolicy: regularization must be finite and >= 0");
  const double mu = mu_;
  mu_ = regularization;  // the pass that runs behind the linearization is the policy's
  const int failures = linearizeAll();
  RiccatiResult pass = pipelinedPass_;
  if (failures == 0 && passNext_.load() != -1)
    pass = riccatiBackwardPass(derivatives_, terminalDerivatives_, mu_, riccati_, ks_, Ks_);
  passNext_.store(-2);
  mu_ = mu;
  if (failures == 0 && pass.success) return true;
  for (int n = 0; n < N_; ++n) {
    ks_[n].setZero();
    Ks_[n].setZero();
  }
  return false;
}

int IlqrSolver::lineSearch(const RiccatiResult& model, IterationStatistics& stats) {
  const int slots = static_cast<int>(trials_.size());
  const int maxTrials = options_.lineSearchMaxTrials;
  auto alpha = [this](int j) { return options_.maxStepSize * std::pow(options_.stepShrink, j); };
  for (int first = 0; first < maxTrials; first += slots) {
    const int count = std::min(slots, maxTrials - first);
    auto task = [&](int i, int thread) { rollout(trials_[i], alpha(first + i), true, thread, trialDx_[i]); };
    pool_.parallelFor(count, task);
    // Scan in the sequential order; speculative trials after the accepted one are ignored.
    for (int i = 0; i < count; ++i) {
      ++stats.lineSearchTrials;
      const Trajectory& trial = trials_[i];
      if (trial.failedKnot >= 0) {
        ++stats.rolloutFailures;
        continue;
      }
      const double expected = -model.modelChange(alpha(first + i));
      const double actual = nominal_.cost - trial.cost;
      if (actual >= options_.armijo * expected) {
        stats.stepSize = alpha(first + i);
        stats.expectedDecrease = expected;
        stats.actualDecrease = actual;
        return i;
      }
    }
  }
  return -1;
}

bool IlqrSolver::increaseRegularization() {
  if (mu_ >= options_.regularizationMax) return false;
  mu_ = std::min(std::max(mu_ * options_.regularizationFactor, options_.regularizationMin), options_.regularizationMax);
  return true;
}

void IlqrSolver::decreaseRegularization() {
  if (mu_ > options_.regularizationMin) mu_ = std::max(mu_ / options_.regularizationFactor, options_.regularizationMin);
}

void IlqrSolver::finishIteration(IterationStatistics& stats) {
  stats.cost = nominal_.cost;
  stats.costParts = nominal_.parts;
  if (callback_) callback_(stats);
}

SolverStatus IlqrSolver::stop(SolverStatus status, double value, double threshold) {
  stopCriterion_ = {value, threshold};
  return status_ = status;
}

double IlqrSolver::stationaryChange(int it) const {
  const int window = options_.stationaryWindow;
  if (it < window) return std::numeric_limits<double>::max();
  return relative(statistics_[it - window].cost - statistics_[it].cost, statistics_[it].cost);
}

SolverStatus IlqrSolver::run(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess, int iterationLimit) {
  require(x0.size() == nx_ && x0.allFinite(), "x0 has the wrong size or is not finite");
  const bool closedLoop = loadGuess(guess);
  x0_ = x0;
  iterationsDone_ = 0;
  hasBackup_ = false;
  lastControlStep_ = -1.0;

  // Initial rollout (with the guess' feedback around its states, if any).
  const Clock::time_point rolloutStart = Clock::now();
  Trajectory& first = trials_[0];
  rollout(first, 0.0, closedLoop, 0, trialDx_[0]);
  const double rolloutMs = msSince(rolloutStart);
  initialCost_ = first.failedKnot >= 0 ? std::numeric_limits<double>::infinity() : first.cost;
  if (first.failedKnot >= 0) {
    // Keep the guess' controls and the valid states, holding the last one.
    const int lastValid = std::min(first.failedKnot, N_);
    for (int n = 0; n <= N_; ++n) nominal_.xs[n] = first.xs[std::min(n, lastValid)];
    nominal_.cost = std::numeric_limits<double>::infinity();
    nominal_.parts.setZero();
    return stop(SolverStatus::FailedInitialRollout);
  }
  std::swap(nominal_, first);

  bool linearized = false;
  for (int it = 0; it < iterationLimit; ++it) {
    IterationStatistics& stats = statistics_[it];
    {
      // Reset every field but keep the preallocated parts vector (moves of Eigen vectors swap).
      Eigen::VectorXd parts = std::move(stats.costParts);
      stats = IterationStatistics{};
      stats.costParts = std::move(parts);
    }
    stats.iteration = it;
    stats.rolloutMs = it == 0 ? rolloutMs : 0.0;
    iterationsDone_ = it + 1;

    // 1. Linearization; a failure undoes the step that led here.
    if (!linearized) {
      const Clock::time_point start = Clock::now();
      int failures = linearizeAll();
      while (failures > 0) {
        stats.linearizationFailures += failures;
        if (!hasBackup_) {
          stats.linearizationMs = msSince(start);
          finishIteration(stats);
          return stop(SolverStatus::FailedLinearization);
        }
        std::swap(nominal_, backup_);
        hasBackup_ = false;
        if (!increaseRegularization()) {
          stats.linearizationMs = msSince(start);
          finishIteration(stats);
          return stop(SolverStatus::FailedRegularization);
        }
        failures = linearizeAll();
      }
      stats.linearizationMs = msSince(start);
      linearized = true;
    }

    // 2. Backward pass (already run behind a fresh linearization), raising mu until Q_uu + mu I
    // factorizes; backwardPassMs counts the passes run here.
    RiccatiResult model = pipelinedPass_;
    auto backwardPass = [&] {
      const Clock::time_point start = Clock::now();
      model = riccatiBackwardPass(derivatives_, terminalDerivatives_, mu_, riccati_, ks_, Ks_);
      stats.backwardPassMs += msSince(start);
    };
    if (passNext_.load() != -1) backwardPass();
    passNext_.store(-2);  // used: a reused linearization runs the pass again
    stats.regularization = mu_;
    while (!model.success) {
      ++stats.factorizationFailures;
      if (!increaseRegularization()) {
        for (int n = 0; n < N_; ++n) {
          ks_[n].setZero();
          Ks_[n].setZero();
        }
        finishIteration(stats);
        return stop(SolverStatus::FailedRegularization);
      }
      backwardPass();
      stats.regularization = mu_;
    }
    stats.expectedFullStepDecrease = -model.modelChange(options_.maxStepSize);
    const double relativeExpected = relative(-model.modelChange(1.0), nominal_.cost);
    if (mu_ <= options_.regularizationMin && relativeExpected <= options_.expectedDecreaseTolerance) {
      finishIteration(stats);
      return stop(SolverStatus::ConvergedExpectedDecrease, relativeExpected, options_.expectedDecreaseTolerance);
    }

    // 3. Line search.
    const Clock::time_point searchStart = Clock::now();
    const int accepted = lineSearch(model, stats);
    stats.lineSearchMs = msSince(searchStart);
    if (accepted < 0) {
      const bool raised = increaseRegularization();
      finishIteration(stats);
      if (!raised) {
        // Every trial failed numerically: a failure when no step was ever accepted; after accepted
        // steps the nominal trajectory is a valid result, and the rules below say how it ends.
        if (stats.rolloutFailures == stats.lineSearchTrials && lastControlStep_ < 0.0)
          return stop(SolverStatus::FailedRegularization);
        const double tolerance = options_.controlStepTolerance;
        if (lastControlStep_ >= 0.0 && lastControlStep_ <= tolerance)
          return stop(SolverStatus::ConvergedControlStep, lastControlStep_, tolerance);
        return stop(SolverStatus::Stalled, std::max(lastControlStep_, 0.0), tolerance);
      }
      continue;
    }
    std::swap(backup_, nominal_);
    std::swap(nominal_, trials_[accepted]);
    hasBackup_ = true;
    linearized = false;
    for (int n = 0; n < N_; ++n) {
      stats.controlStep = std::max(stats.controlStep, (nominal_.us[n] - backup_.us[n]).lpNorm<Eigen::Infinity>());
      stats.controlMagnitude = std::max(stats.controlMagnitude, nominal_.us[n].lpNorm<Eigen::Infinity>());
    }
    lastControlStep_ = relative(stats.controlStep, stats.controlMagnitude);
    const bool firstTrial = stats.lineSearchTrials == 1;
    if (firstTrial) decreaseRegularization();
    finishIteration(stats);
    const double relativeDecrease = relative(stats.actualDecrease, nominal_.cost);
    if (firstTrial && relativeDecrease <= options_.costTolerance)
      return stop(SolverStatus::ConvergedCostDecrease, relativeDecrease, options_.costTolerance);
    if (const double change = stationaryChange(it); change <= options_.stationaryTolerance)
      return stop(SolverStatus::ConvergedCostStationary, change, options_.stationaryTolerance);
  }
  return stop(SolverStatus::IterationLimit);
}

}  // namespace glissade
