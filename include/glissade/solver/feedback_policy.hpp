#pragma once
// A time-varying affine feedback policy around a trajectory, the form of iLQR's result
// (solver/ilqr.hpp): N + 1 states xs (knot n at time n dt), N feedforward terms us and N gains Ks
// (nu x ndx). Between knots, at time t = (n + a) dt since knot 0 (n an integer, 0 <= a <= 1):
//   n     = min(floor(t / dt), N - 1),  a = min(t / dt - n, 1)
//   x_ref = xs[n] (+) a (xs[n+1] (-) xs[n])        the trajectory interpolated on the manifold
//   u     = us[n] + Ks[n] (x (-) x_ref)            the solver's convention: dx = difference(x_ref, x)
// At a knot (a = 0) with x = xs[n] it gives us[n]. The law is written once, here: the
// receding-horizon controller applies it to the solver's controls between updates
// (mpc/mpc.hpp), and plan execution applies it to the planned torques with the gains on the
// applied torque (sim/tracking.hpp, Plan::feedback).
#include <vector>

#include <Eigen/Core>

#include "glissade/model/state_manifold.hpp"
#include "glissade/problem/shooting_problem.hpp"

namespace glissade {

struct FeedbackPolicy {
  std::vector<Eigen::VectorXd> xs;  ///< N + 1 states (nx)
  std::vector<Eigen::VectorXd> us;  ///< N feedforward terms (nu)
  std::vector<Eigen::MatrixXd> Ks;  ///< N gains (nu x ndx)
  int knots() const { return static_cast<int>(us.size()); }
};

/// Evaluates the law above; sized once by the constructor, control() does not allocate.
class FeedbackLaw {
 public:
  /// `manifold` must outlive the law.
  explicit FeedbackLaw(const StateManifold& manifold);

  /// u (nu) for the measured state x at `knotTime` = t / dt >= 0 knots after knot 0 of `policy`
  /// (N >= 1; times past the end use the last step's gain and the final state as reference).
  void control(const FeedbackPolicy& policy, double knotTime, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> u);

  /// x_ref of the last control() call (nx).
  const Eigen::VectorXd& reference() const { return xRef_; }

 private:
  const StateManifold& manifold_;
  Eigen::VectorXd segment_, xRef_, dx_;
};

/// The finite-horizon LQR of `problem` about the constant trajectory (x, u): every knot n
/// linearized at (x, u) (at its own time, so time-windowed terms count), the terminal cost at x,
/// and the Riccati pass (solver/riccati.hpp) with regularization mu >= 0, giving Ks (N gains,
/// nu x ndx, resized). The gains that hold a standing robot at x, for a closed-loop rollout of a
/// standing guess (the `balance` initial guess, io/optimization.hpp). Returns false, with zero
/// gains, when a linearization or a factorization fails.
bool regulatorGains(const ShootingProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                    double regularization, std::vector<Eigen::MatrixXd>& Ks);

}  // namespace glissade
