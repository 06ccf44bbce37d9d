#include "glissade/solver/feedback_policy.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "glissade/solver/riccati.hpp"

namespace glissade {

FeedbackLaw::FeedbackLaw(const StateManifold& manifold)
    : manifold_(manifold), segment_(manifold.ndx()), xRef_(manifold.nx()), dx_(manifold.ndx()) {}

void FeedbackLaw::control(const FeedbackPolicy& policy, double knotTime, const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> u) {
  const int N = policy.knots();
  const double t = std::max(knotTime, 0.0);
  const int n = std::min(static_cast<int>(std::floor(t)), N - 1);
  const double a = std::min(t - n, 1.0);
  manifold_.difference(policy.xs[n], policy.xs[n + 1], segment_);
  segment_ *= a;
  manifold_.integrate(policy.xs[n], segment_, xRef_);
  manifold_.difference(xRef_, x, dx_);
  u = policy.us[n];
  u.noalias() += policy.Ks[n] * dx_;
}

bool regulatorGains(const ShootingProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                    double regularization, std::vector<Eigen::MatrixXd>& Ks) {
  const int N = problem.horizon(), ndx = problem.ndx(), nu = problem.nu();
  Ks.assign(N, Eigen::MatrixXd::Zero(nu, ndx));
  const std::unique_ptr<ProblemWorkspace> ws = problem.createWorkspace();
  std::vector<KnotDerivatives> knots(N, KnotDerivatives(ndx, nu));
  TerminalDerivatives terminal(ndx);
  bool ok = problem.linearizeTerminal(x, *ws, terminal) && terminal.allFinite();
  for (int n = 0; n < N && ok; ++n) ok = problem.linearize(n, x, u, *ws, knots[n]) && knots[n].allFinite();
  if (!ok) return false;
  RiccatiWorkspace riccati(ndx, nu);
  std::vector<Eigen::VectorXd> ks(N, Eigen::VectorXd::Zero(nu));
  if (riccatiBackwardPass(knots, terminal, regularization, riccati, ks, Ks).success) return true;
  for (Eigen::MatrixXd& K : Ks) K.setZero();
  return false;
}

}  // namespace glissade
