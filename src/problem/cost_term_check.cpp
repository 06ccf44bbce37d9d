#include "glissade/problem/cost_term_check.hpp"

#include <algorithm>

#include "glissade/numerics/finite_differences.hpp"
#include "glissade/problem/stage.hpp"

namespace glissade {

double CostTermCheck::worst() const { return std::max({residualX, residualU, gradientX, gradientU, gaussNewton}); }

CostTermCheck checkCostTerm(const std::shared_ptr<const Stepper>& stepper, const CostEntry& entry, double t,
                            const Eigen::VectorXd& x, const Eigen::VectorXd& u, double h) {
  const Model& model = stepper->model();
  const int nx = model.nq() + model.nv(), ndx = 2 * model.nv(), nu = model.nu();
  CostEntry always = entry;
  always.windows.clear();
  CostStack stack;
  stack.add(always);
  const StageModel stage(stepper, stack);
  StageData data = stage.createData();
  Eigen::VectorXd next(nx);
  CostTermCheck check;
  double cost = 0.0;
  // r and a(r) at (x, u), as the stage evaluates them.
  auto evaluate = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& uu) {
    return stage.evaluate(t, xx, uu, data, next, cost);
  };
  if (!evaluate(x, u)) return check;
  check.evaluated = true;
  check.value = cost;
  const CostTerm& term = *entry.term;
  CostTermData& d = *data.costs.terms[0];
  const int nr = term.residualSize();

  // Analytic: Jacobians and the term's Gauss-Newton model at (x, u).
  // The step's data as the stage's linearization leaves it (derivatives a term asks for included).
  KnotDerivatives knot(ndx, nu);
  if (!stage.linearize(t, x, u, data, knot)) return check;
  const Eigen::Ref<const Eigen::VectorXd> xr(x), ur(u);
  const StagePoint point{t, xr, ur, &*data.step, data.kinematics, model};
  term.jacobians(point, d);
  const Eigen::MatrixXd Rx = d.Rx, Ru = d.Ru;
  Eigen::VectorXd g(nr), hd(nr);
  entry.activation.evaluate(d.r, &g, &hd);
  Eigen::VectorXd lx = Eigen::VectorXd::Zero(ndx), lu = Eigen::VectorXd::Zero(nu);
  Eigen::MatrixXd lxx = Eigen::MatrixXd::Zero(ndx, ndx), luu = Eigen::MatrixXd::Zero(nu, nu),
                  lux = Eigen::MatrixXd::Zero(nu, ndx);
  CostDerivatives out{lx, lu, lxx, luu, lux};
  term.residual(point, d);
  term.addGaussNewton(point, d, g, hd, out);
  const Eigen::MatrixXd H = hd.asDiagonal();
  const Eigen::MatrixXd RuUsed = term.dependsOnControl() ? Ru : Eigen::MatrixXd::Zero(nr, nu);
  check.gaussNewton = std::max({fd::relativeError(lx, Rx.transpose() * g), fd::relativeError(lu, RuUsed.transpose() * g),
                                fd::relativeError(lxx, Rx.transpose() * H * Rx),
                                fd::relativeError(luu, RuUsed.transpose() * H * RuUsed),
                                fd::relativeError(lux, RuUsed.transpose() * H * Rx)});

  // Central differences of [r; a(r)], one evaluation per point. A term that does not depend on u
  // is compared with Ru = 0 and lu = 0 (the stack never asks it for them): a term that says so
  // wrongly fails here.
  auto residualAndCost = [&](const Eigen::VectorXd& xx, const Eigen::VectorXd& uu, Eigen::VectorXd& y) {
    evaluate(xx, uu);
    y.resize(nr + 1);
    y << d.r, cost;
  };
  const Eigen::MatrixXd xFd = fd::centralDifference(
      [&](const Eigen::VectorXd& xx, Eigen::VectorXd& y) { residualAndCost(xx, u, y); }, x, ndx, fd::stateRetraction(model),
      nr + 1, fd::euclideanDifference(), h);
  check.residualX = fd::relativeError(Rx, xFd.topRows(nr));
  check.gradientX = fd::relativeError(lx.transpose(), xFd.bottomRows(1));
  const Eigen::MatrixXd uFd =
      fd::centralDifference([&](const Eigen::VectorXd& uu, Eigen::VectorXd& y) { residualAndCost(x, uu, y); }, u, h);
  check.residualU = fd::relativeError(RuUsed, uFd.topRows(nr));
  check.gradientU = fd::relativeError(lu.transpose(), uFd.bottomRows(1));
  return check;
}

}  // namespace glissade
