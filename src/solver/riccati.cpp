#include "glissade/solver/riccati.hpp"

#include <Eigen/Cholesky>

namespace glissade {

namespace {

// Linv = L^-1 for lower-triangular L with nonzero diagonal, by forward substitution column by
// column (for nu ~ 12 this beats Eigen's blocked triangular solves, which are overhead-bound).
void invertLowerTriangular(const Eigen::MatrixXd& L, Eigen::MatrixXd& Linv) {
  const Eigen::Index n = L.rows();
  Linv.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    Linv(j, j) = 1.0 / L(j, j);
    for (Eigen::Index i = j + 1; i < n; ++i)
      Linv(i, j) = -L.row(i).segment(j, i - j).dot(Linv.col(j).segment(j, i - j)) / L(i, i);
  }
}

}  // namespace

RiccatiWorkspace::RiccatiWorkspace(int ndx, int nu)
    : Vx(Eigen::VectorXd::Zero(ndx)),
      Qx(Eigen::VectorXd::Zero(ndx)),
      Qu(Eigen::VectorXd::Zero(nu)),
      QuuK(Eigen::VectorXd::Zero(nu)),
      Vxx(Eigen::MatrixXd::Zero(ndx, ndx)),
      VA(Eigen::MatrixXd::Zero(ndx, ndx)),
      VB(Eigen::MatrixXd::Zero(ndx, nu)),
      Qxx(Eigen::MatrixXd::Zero(ndx, ndx)),
      Qux(Eigen::MatrixXd::Zero(nu, ndx)),
      Quu(Eigen::MatrixXd::Zero(nu, nu)),
      factor(Eigen::MatrixXd::Zero(nu, nu)),
      factorInverse(Eigen::MatrixXd::Zero(nu, nu)),
      QuuInverse(Eigen::MatrixXd::Zero(nu, nu)),
      W(Eigen::MatrixXd::Zero(nu, ndx)) {}

void riccatiBegin(const TerminalDerivatives& terminal, RiccatiWorkspace& ws, RiccatiResult& result) {
  result = RiccatiResult{};
  ws.Vx = terminal.lx;
  ws.Vxx = terminal.lxx;
}

bool riccatiStep(int n, const KnotDerivatives& d, double regularization, RiccatiWorkspace& ws, Eigen::VectorXd& k,
                 Eigen::MatrixXd& K, RiccatiResult& result) {
  using Eigen::Lower;
  const int ndx = static_cast<int>(ws.Vx.size());
  const int nu = static_cast<int>(ws.Qu.size());

  // Gradients of Q, then V'_xx [A B] once and the Hessian blocks from it.
  ws.Qx = d.lx;
  ws.Qx.noalias() += d.A.transpose() * ws.Vx;
  ws.Qu = d.lu;
  ws.Qu.noalias() += d.B.transpose() * ws.Vx;
  ws.VA.noalias() = ws.Vxx * d.A;
  ws.VB.noalias() = ws.Vxx * d.B;
  ws.Qxx.triangularView<Lower>() = d.lxx;
  ws.Qxx.triangularView<Lower>() += d.A.transpose() * ws.VA;
  ws.Qux = d.lux;
  ws.Qux.noalias() += d.B.transpose() * ws.VA;
  ws.Quu.triangularView<Lower>() = d.luu;
  ws.Quu.triangularView<Lower>() += d.B.transpose() * ws.VB;

  // Gains from (Q_uu + mu I)^-1 = L^-T L^-1 with the Cholesky factor L (in place; NaN pivots
  // pass Eigen's test, hence the finiteness check).
  ws.factor.triangularView<Lower>() = ws.Quu;
  ws.factor.diagonal().array() += regularization;
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Lower> llt(ws.factor);
  bool ok = llt.info() == Eigen::Success && ws.factor.diagonal().allFinite();
  if (ok) {
    invertLowerTriangular(ws.factor, ws.factorInverse);
    ws.QuuInverse.noalias() = ws.factorInverse.transpose() * ws.factorInverse;
    k.noalias() = -ws.QuuInverse * ws.Qu;
    K.noalias() = -ws.QuuInverse * ws.Qux;
    ok = k.allFinite() && K.allFinite();
  }
  if (!ok) {
    k.setZero();
    K.setZero();
    result.failedKnot = n;
    return false;
  }

  // Model decrease terms with the unregularized Q_uu (mirrored: nu x nu is cheap, and plain
  // products beat Eigen's small self-adjoint kernels).
  for (int j = 1; j < nu; ++j) ws.Quu.col(j).head(j) = ws.Quu.row(j).head(j).transpose();
  ws.QuuK.noalias() = ws.Quu * k;
  result.gradient += k.dot(ws.Qu);
  result.curvature += k.dot(ws.QuuK);

  // Value function of the policy (V'_x, V'_xx are no longer needed and are overwritten).
  ws.QuuK += ws.Qu;
  ws.Vx = ws.Qx;
  ws.Vx.noalias() += K.transpose() * ws.QuuK;
  ws.Vx.noalias() += ws.Qux.transpose() * k;
  ws.W = ws.Qux;  // 2 Q_ux + Q_uu K = Q_ux - mu K, as (Q_uu + mu I) K = -Q_ux
  ws.W.noalias() -= regularization * K;
  ws.Vxx.triangularView<Lower>() = ws.Qxx;
  ws.Vxx.triangularView<Lower>() += ws.W.transpose() * K;
  for (int j = 1; j < ndx; ++j) ws.Vxx.col(j).head(j) = ws.Vxx.row(j).head(j).transpose();
  if (n == 0) result.success = true;
  return true;
}

RiccatiResult riccatiBackwardPass(std::span<const KnotDerivatives> knots, const TerminalDerivatives& terminal,
                                  double regularization, RiccatiWorkspace& ws, std::span<Eigen::VectorXd> ks,
                                  std::span<Eigen::MatrixXd> Ks) {
  RiccatiResult result;
  riccatiBegin(terminal, ws, result);
  for (int n = static_cast<int>(knots.size()) - 1; n >= 0; --n)
    if (!riccatiStep(n, knots[n], regularization, ws, ks[n], Ks[n], result)) return result;
  result.success = true;
  return result;
}

}  // namespace glissade
