#pragma once
// iLQR (Gauss-Newton DDP) by single shooting, the solver of paper II-B.
//
// One iteration, from the nominal trajectory (xbar, ubar) that is a rollout of ubar from x_0:
//  1. linearize every knot at (xbar_n, ubar_n), in parallel (skipped when the nominal did not change);
//  2. Riccati backward pass (riccati.hpp) with regularization mu on Q_uu, giving k_n, K_n and the
//     model change DeltaJ(alpha) = alpha g + 1/2 alpha^2 c. The pass runs behind the linearization:
//     knots are linearized from the last to the first, and the thread that finishes a knot runs
//     the pass's steps that have become possible (one thread at a time, in knot order), so on
//     several threads the serial pass overlaps the parallel linearization; a repeated pass (a
//     larger mu, a reused linearization) runs after it as a whole;
//  3. backtracking line search over alpha_j = maxStepSize * stepShrink^j, j < lineSearchMaxTrials,
//     each trial a closed-loop rollout from x_0:
//        u_n = ubar_n + alpha k_n + K_n (x_n (-) xbar_n),   x_{n+1} = f_n(x_n, u_n),
//     accepting the first trial that is numerically valid and passes the Armijo test
//        J(ubar) - J(alpha) >= armijo * (-DeltaJ(alpha)).
//     The accepted trial becomes the nominal trajectory of the next iteration.
//
// Regularization mu (units of l_uu: cost / control^2), kept in [regularizationMin,
// regularizationMax] once raised (a start value below the minimum, e.g. 0, is kept until the
// first increase):
//  - increase  mu <- min(max(mu * factor, regularizationMin), regularizationMax) when the Cholesky
//    factorization fails (the backward pass is repeated), when no trial is accepted (the next
//    iteration reuses the linearization) and when the linearization of a just-accepted
//    trajectory fails (that step is undone);
//  - decrease  mu <- max(mu / factor, regularizationMin) after accepting the first trial alpha_0;
//    shorter accepted steps leave mu unchanged;
//  - an increase requested with mu already at regularizationMax ends the solve: after a line
//    search whose valid trials do not decrease the cost, as ConvergedControlStep or Stalled (the
//    rules below), also when every trial failed numerically once a step has been accepted in the
//    solve (the nominal trajectory is then a valid result: trials fail when the feedback gains
//    amplify a tiny deviation through a contact switch); as FailedRegularization when a backward
//    pass cannot be factorized, or every trial failed before any step was accepted.
//
// Stopping rules, checked in this order within an iteration (J relative to |J|, controls relative
// to the largest |u| of the trajectory, so that the tolerances need no units):
//  - ConvergedExpectedDecrease: -DeltaJ(1) <= expectedDecreaseTolerance * |J| right after a
//    backward pass with mu <= regularizationMin (a heavily regularized step is small without the
//    trajectory being optimal, so it does not count); no step is taken;
//  - ConvergedCostDecrease: the first trial alpha_0 was accepted and decreased J by at most
//    costTolerance * |J|;
//  - ConvergedCostStationary: after an accepted step in iteration i >= stationaryWindow, the
//    cost fell by at most stationaryTolerance * |J| over the last stationaryWindow iterations:
//    J_(i - window) - J_i <= stationaryTolerance * |J_i| (iterations without an accepted step are
//    part of the window, but only an accepted step ends a solve this way: a run of rejected line
//    searches raises mu and ends by the next rule);
//  - at the end of the regularization range (no trial accepted with mu at regularizationMax):
//    ConvergedControlStep when the last accepted step of the solve moved no control by more than
//    controlStepTolerance * max_n |u_n|_inf: the trajectory has stopped moving and no step of the
//    model decreases the cost at any regularization up to the maximum (a local minimum up to the
//    non-smoothness of contact dynamics); Stalled when the last accepted step was larger (the
//    cost is not stationary, yet nothing decreases it) or there was none;
//  - IterationLimit after maxIterations iterations (after 1 for iterate()).
// stopCriterion() gives the measured quantity of the rule that ended the solve and its threshold.
//
// Numerical failure never reaches an output: a trial that fails (the problem returns false, or
// any state or cost is not finite) is rejected like a trial that increases the cost and counted;
// a failed factorization raises mu; a failed linearization after a step undoes the step. A solve
// whose initial rollout fails returns FailedInitialRollout with the guess' controls and the states
// up to the failure, the later ones held at the last valid state, and cost() = +infinity.
//
// Determinism: knots are linearized independently and written to per-knot storage; all sums run
// sequentially in knot order; each rollout runs on one thread. Results (trajectories, costs,
// statistics other than timings) are therefore bit-identical for any number of threads. With
// speculativeLineSearch, up to threads() trials are rolled out concurrently and then scanned in
// order, so the accepted step is the one the sequential rule picks.
//
// Memory: everything is sized by the constructor (including the statistics of maxIterations
// iterations and one problem workspace per thread); solve() and iterate() do not allocate and
// start no threads, provided the problem's methods do not allocate.
#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "glissade/solver/riccati.hpp"
#include "glissade/problem/shooting_problem.hpp"
#include "glissade/solver/thread_pool.hpp"

namespace glissade {

struct SolverOptions {
  int maxIterations = 100;                   ///< [1, inf): iterations of solve(); statistics sized for this
  int threads = 0;                           ///< [0, inf): threads including the caller; 0 = hardware concurrency
  double costTolerance = 1e-9;               ///< [0, inf): relative, see ConvergedCostDecrease
  double expectedDecreaseTolerance = 1e-12;  ///< [0, inf): relative, see ConvergedExpectedDecrease
  double regularizationInitial = 1e-9;       ///< [0, inf): mu at the start of solve()
  double regularizationMin = 1e-9;           ///< (0, regularizationMax]
  double regularizationMax = 1e9;            ///< [regularizationMin, inf)
  int stationaryWindow = 10;                 ///< [1, inf): iterations, see ConvergedCostStationary
  double stationaryTolerance = 1e-7;         ///< [0, inf): relative, see ConvergedCostStationary
  double controlStepTolerance = 1e-5;        ///< [0, inf): relative, see ConvergedControlStep
  double regularizationFactor = 10.0;        ///< (1, inf): multiplier of an increase / divisor of a decrease
  double maxStepSize = 1.0;                  ///< (0, 1]: alpha_0, the first line-search trial
  double stepShrink = 0.5;                   ///< (0, 1): alpha_{j+1} = stepShrink * alpha_j
  int lineSearchMaxTrials = 10;              ///< [1, inf): trials per iteration (default down to alpha ~ 0.002)
  double armijo = 0.1;                       ///< [0, 1): fraction of the predicted decrease required
  bool speculativeLineSearch = true;         ///< roll out several trials concurrently on idle threads
  /// [0, inf), units of l_uu (cost / control^2): mu of the feedback policy computed at the
  /// solution (computePolicy) for executing the plan; docs/tracking.md has how it was chosen.
  double policyRegularization = 0.02;
};

enum class SolverStatus {
  ConvergedExpectedDecrease,  ///< the model predicted a negligible decrease
  ConvergedCostDecrease,      ///< an accepted first trial gave a negligible decrease
  ConvergedCostStationary,    ///< the cost changed negligibly over the stationarity window
  ConvergedControlStep,       ///< no descent at regularizationMax after a negligible control step
  IterationLimit,             ///< maxIterations done (iterate(): its one iteration done)
  FailedInitialRollout,       ///< the rollout of the initial guess from x_0 failed
  FailedLinearization,        ///< the linearization failed with no earlier trajectory to return to
  Stalled,                    ///< no descent at regularizationMax after a non-negligible step (not a failure)
  FailedRegularization,       ///< mu would exceed regularizationMax after numerical failures
};

const char* toString(SolverStatus status);
bool converged(SolverStatus status);
bool failed(SolverStatus status);

/// Statistics of one iteration (costs in the problem's units, times in ms).
struct IterationStatistics {
  int iteration = 0;                      ///< 0-based, within the last solve() / iterate()
  double cost = 0.0;                      ///< J of the nominal trajectory after the iteration
  Eigen::VectorXd costParts;              ///< its parts (ShootingProblem::costPartName)
  double stepSize = 0.0;                  ///< accepted alpha; 0 when no trial was accepted
  double regularization = 0.0;            ///< mu of the backward pass that gave the direction
  double expectedFullStepDecrease = 0.0;  ///< -DeltaJ(alpha_0)
  double expectedDecrease = 0.0;          ///< -DeltaJ(alpha) of the accepted trial (0 if none)
  double actualDecrease = 0.0;            ///< J before - J after the accepted trial (0 if none)
  double controlStep = 0.0;               ///< max_n |u_n(after) - u_n(before)|_inf of the accepted step (0 if none)
  double controlMagnitude = 0.0;          ///< max_n |u_n|_inf after the accepted step (0 if none)
  int lineSearchTrials = 0;               ///< trials of the sequential rule, including the accepted one
  int rolloutFailures = 0;                ///< among those, trials that failed numerically
  int factorizationFailures = 0;          ///< backward passes repeated with a larger mu
  int linearizationFailures = 0;          ///< knots whose linearization failed (the previous step was undone)
  double rolloutMs = 0.0;                 ///< rollout of the initial guess (iteration 0 only)
  double linearizationMs = 0.0;          ///< including the backward-pass steps run behind the linearization
  double backwardPassMs = 0.0;           ///< the backward pass after the linearization (0 when it ran behind it)
  double lineSearchMs = 0.0;
};

/// An initial guess. Shorter sequences are padded by repeating their last element, so the
/// previous solution shifted by s knots is {us().subspan(s), xs().subspan(s), Ks().subspan(s)};
/// the spans may alias the solver's own trajectory like this (forward shifts only).
struct WarmStart {
  std::span<const Eigen::VectorXd> us = {};  ///< <= N controls (nu); empty: all zero
  /// States (nx) and gains (nu x ndx) of a previous plan, both or neither. With them the first
  /// rollout is closed-loop, u_n = us_n + Ks_n (x_n (-) xs_n), which keeps it near the previous
  /// plan when x_0 differs from xs_0 (MPC); without them it is open-loop.
  std::span<const Eigen::VectorXd> xs = {};
  std::span<const Eigen::MatrixXd> Ks = {};
};

/// What the rule that ended a solve measured, in the units of its tolerance: the relative expected
/// decrease, cost decrease, cost change over the window or control step; both 0 for the statuses
/// that have no tolerance (IterationLimit, failures). Stalled reports the last control step.
struct StopCriterion {
  double value = 0.0;
  double threshold = 0.0;
};

using IterationCallback = std::function<void(const IterationStatistics&)>;

class IlqrSolver {
 public:
  /// Sizes everything for `problem`, which must outlive the solver and keep its dimensions and
  /// horizon. Throws std::invalid_argument for options out of range or an empty problem.
  IlqrSolver(const ShootingProblem& problem, const SolverOptions& options = {});
  ~IlqrSolver();
  IlqrSolver(const IlqrSolver&) = delete;
  IlqrSolver& operator=(const IlqrSolver&) = delete;

  /// Up to maxIterations iterations from x0 and the guess; mu starts at regularizationInitial.
  /// Throws std::invalid_argument when x0 or the guess has the wrong size or is not finite.
  SolverStatus solve(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess = {});
  /// MPC: rollout of the guess from x0, then one iteration (linearization, backward pass, line
  /// search), with mu carried over from the previous call.
  SolverStatus iterate(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess);

  /// Called after every iteration with its statistics (on the calling thread).
  void setCallback(IterationCallback callback) { callback_ = std::move(callback); }

  // --- Result of the last solve() / iterate() -------------------------------------------------
  SolverStatus status() const { return status_; }
  StopCriterion stopCriterion() const { return stopCriterion_; }
  std::span<const Eigen::VectorXd> xs() const { return nominal_.xs; }  ///< N + 1 states
  std::span<const Eigen::VectorXd> us() const { return nominal_.us; }  ///< N controls
  /// Feedforward and feedback terms of the last backward pass: the policy
  /// u = ubar_n + alpha ks_n + Ks_n (x (-) xbar_n) around the trajectory (xbar, ubar) it linearized, which
  /// is the one before the last accepted step (when a solve ends by ConvergedExpectedDecrease it
  /// is xs(), us() and ks() is negligible). Zero after FailedRegularization in a backward pass.
  std::span<const Eigen::VectorXd> ks() const { return ks_; }
  std::span<const Eigen::MatrixXd> Ks() const { return Ks_; }
  /// Linearizes every knot at xs(), us() and runs the backward pass there with mu =
  /// `regularization` (>= 0, units of l_uu; regularization() is unchanged), so that ks() and Ks()
  /// become the policy around the returned trajectory: the feedback to execute it with. (A solve's
  /// last pass is around the trajectory before its last accepted step, with mu up to
  /// regularizationMax when the solve ended at the end of the range.) A larger mu gives softer
  /// gains: the policy of the same problem with every control's curvature raised by mu. Call after
  /// a solve that did not fail. Returns false, with zero gains, when a linearization or the
  /// factorization fails; throws std::invalid_argument for a negative or non-finite regularization.
  bool computePolicy(double regularization);
  double cost() const { return nominal_.cost; }
  /// Cost of the initial rollout of the guess (+infinity when it failed).
  double initialCost() const { return initialCost_; }
  const Eigen::VectorXd& costParts() const { return nominal_.parts; }
  std::span<const IterationStatistics> iterations() const;
  /// Current mu (carried into the next iterate()).
  double regularization() const { return mu_; }

  const SolverOptions& options() const { return options_; }
  const ShootingProblem& problem() const { return problem_; }
  int threads() const { return pool_.size(); }

 private:
  // A trajectory with its cost. The nominal, the backup and the line-search trials change roles
  // by std::swap (O(1), no allocation).
  struct Trajectory {
    std::vector<Eigen::VectorXd> xs, us;  // N + 1 states, N controls
    double cost = 0.0;
    Eigen::VectorXd parts;
    int failedKnot = -1;  // first knot that failed (N: the terminal cost); -1 when valid
  };

  SolverStatus run(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess, int iterationLimit);
  /// Validates the guess (throws) and loads it as the nominal; returns whether it is closed-loop.
  bool loadGuess(const WarmStart& guess);
  /// Rollout from x0_ under u = ubar + alpha k + K (x (-) xbar) (feedback) or u = ubar, into `out`.
  void rollout(Trajectory& out, double alpha, bool feedback, int thread, Eigen::VectorXd& dx) const;
  /// Linearizes every knot of the nominal, the last first, and runs the backward pass with mu_
  /// behind it (pipelinedPass_); returns the number of knots that failed.
  int linearizeAll();
  /// Runs the backward-pass steps whose knots are linearized, on whichever thread gets there first.
  void advanceBackwardPass();
  /// Index of the accepted trial slot (-1 if none); fills the line-search statistics.
  int lineSearch(const RiccatiResult& model, IterationStatistics& stats);
  bool increaseRegularization();
  void decreaseRegularization();
  void finishIteration(IterationStatistics& stats);
  /// Ends the run with `status`, recording what its rule measured.
  SolverStatus stop(SolverStatus status, double value = 0.0, double threshold = 0.0);
  /// Relative cost decrease over the stationarity window ending at iteration `it` (max() before it fills).
  double stationaryChange(int it) const;

  const ShootingProblem& problem_;
  const SolverOptions options_;
  const int nx_, ndx_, nu_, N_, parts_;

  ThreadPool pool_;
  std::vector<std::unique_ptr<ProblemWorkspace>> workspaces_;  // one per thread

  Eigen::VectorXd x0_;
  Trajectory nominal_;
  Trajectory backup_;  // the nominal before the last accepted step
  bool hasBackup_ = false;
  std::vector<Trajectory> trials_;  // one slot per concurrent line-search trial
  std::vector<Eigen::VectorXd> trialDx_;
  std::vector<Eigen::VectorXd> ks_;
  std::vector<Eigen::MatrixXd> Ks_;
  std::vector<KnotDerivatives> derivatives_;
  TerminalDerivatives terminalDerivatives_;
  RiccatiWorkspace riccati_;
  // The linearization and the backward pass behind it: knotReady_[n] is 0 (pending), 1
  // (linearized) or 2 (failed; linearizeAll counts these); passNext_ the next knot of the pass
  // (N: its start from the terminal model), -1 when it ended, -2 when it stopped at a failed
  // linearization or was used; passBusy_ guards the pass.
  std::unique_ptr<std::atomic<int>[]> knotReady_;
  std::atomic<int> passNext_{-2};
  std::atomic<bool> passBusy_{false};
  RiccatiResult pipelinedPass_;

  std::vector<IterationStatistics> statistics_;
  int iterationsDone_ = 0;
  double initialCost_ = 0.0;
  SolverStatus status_ = SolverStatus::IterationLimit;
  StopCriterion stopCriterion_;
  double lastControlStep_ = 0.0;  // relative control step of the last accepted step of the run (-1: none)
  double mu_;
  IterationCallback callback_;
};

}  // namespace glissade
