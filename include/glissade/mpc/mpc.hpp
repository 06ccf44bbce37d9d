#pragma once
// Receding-horizon control with one solver iteration per update (paper III-E, Fig. 10).
//
// The controller holds a policy: the last plan (xs: N + 1 states, us: N controls before the
// input saturation (7), Ks: N feedback gains nu x ndx) whose knot 0 is the time of the last update,
// knot n at n dt (dt = the problem's step).
//
// Update (every update period P, a multiple of dt; s = P / dt knots have elapsed since the last one):
//   1. shift the policy by s knots: xs[n] <- xs[min(n + s, N)], us[n], Ks[n] <- [min(n + s, N - 1)]
//      (the tail repeats the last state, control and gain);
//   2. one IlqrSolver::iterate() from the measured state x with the shifted policy as warm start
//      (closed-loop first rollout u_n = us_n + Ks_n (x_n (-) xs_n), then linearization, backward
//      pass and line search: ilqr.hpp); with iterationsPerUpdate I > 1, up to I - 1 more, each
//      warm-started from the previous one's result (its rollout from x reproduces it), stopping
//      early when one fails or converges;
//   3. unless the iteration failed (failed(status)), the solver's xs, us, Ks become the policy;
//      after a failure the shifted previous policy is kept.
//   The compute time of an update is the wall time (steady_clock) of the three steps.
//
// Absolute time: the problem's knot 0 is at its start time (ShootingProblem::startTime). initialize()
// sets it to t0; every update advances it by the elapsed knots, t = t0 + (total knots) dt, so the
// problem's time-windowed terms and schedules are evaluated in absolute time while the horizon
// recedes (knot n of an update at time t_k lies at t_k + n dt).
//
// Control between updates, at time sigma >= 0 since the last update and measured state x: the
// policy's law (solver/feedback_policy.hpp) at sigma / dt knots,
//   x_ref = xs[n] (+) a (xs[n+1] (-) xs[n]),   u = us[n] + Ks[n] (x (-) x_ref).
// u is the problem's control; what the plant applies (saturation, clipping) is the caller's
// mapping (mpc/mpc_simulation.hpp). At sigma = 0 the measured state is the plan's first state, so
// u = us[0].
//
// The controller works on any ShootingProblem with a time step (timeStep()). For the locomotion
// stages the problem should be the planning problem with drift compensation off (paper II-E).
//
// Memory: everything is sized by the constructor; update() and control() do not allocate (with a
// non-allocating problem, as StageProblem).
#include <vector>

#include <Eigen/Core>

#include "glissade/problem/shooting_problem.hpp"
#include "glissade/solver/feedback_policy.hpp"
#include "glissade/solver/ilqr.hpp"

namespace glissade {

/// Step 1 above, in place (forward copies; no allocation). knots >= 0; 0 leaves it unchanged.
/// The policy's us are the problem's controls (before saturation).
void shiftPolicy(FeedbackPolicy& policy, int knots);

/// Outcome of one update.
struct MpcUpdate {
  SolverStatus status = SolverStatus::IterationLimit;
  bool adopted = false;       ///< the solver's plan became the policy
  double cost = 0.0;          ///< J of the solver's trajectory (+inf after a failed initial rollout)
  double computeMs = 0.0;     ///< wall time of the update [ms]
  double stepSize = 0.0;      ///< accepted line-search step (0: none)
  int lineSearchTrials = 0;   ///< of the last iteration
  int iterations = 0;         ///< solver iterations run (1 .. iterationsPerUpdate)
};

class MpcController {
 public:
  /// `problem` must outlive the controller (its start time is the controller's to set). Throws
  /// std::invalid_argument for invalid solver options or iterationsPerUpdate < 1.
  MpcController(ShootingProblem& problem, const SolverOptions& solver, int iterationsPerUpdate = 1);
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  /// The first plan: a full solve() from x0 at absolute time t0 [s] and the guess (not an update).
  /// It becomes the policy unless it failed. Returns the solver status.
  SolverStatus initialize(const Eigen::Ref<const Eigen::VectorXd>& x0, const WarmStart& guess, double t0 = 0.0);
  /// One update from the measured state x after `elapsedKnots` >= 0 knots (steps 1-3 above).
  const MpcUpdate& update(const Eigen::Ref<const Eigen::VectorXd>& x, int elapsedKnots);
  /// The policy's control u (nu) at `sinceUpdate` [s] >= 0 after the last update for the
  /// measured state x (above).
  void control(double sinceUpdate, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> u);

  const FeedbackPolicy& policy() const { return policy_; }
  const MpcUpdate& lastUpdate() const { return last_; }
  const IlqrSolver& solver() const { return solver_; }
  const ShootingProblem& problem() const { return problem_; }
  /// Absolute time of the policy's knot 0 [s] (the time of the last update).
  double time() const { return problem_.startTime(); }

 private:
  void adopt();

  ShootingProblem& problem_;
  IlqrSolver solver_;
  FeedbackPolicy policy_;
  MpcUpdate last_;
  double startTime_ = 0.0;  // t0 of initialize()
  long knots_ = 0;          // knots elapsed since then
  FeedbackLaw law_;
  int iterationsPerUpdate_ = 1;
};

}  // namespace glissade
