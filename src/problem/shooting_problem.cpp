#include "glissade/problem/shooting_problem.hpp"

#include <cmath>
#include <stdexcept>

namespace glissade {

KnotDerivatives::KnotDerivatives(int ndx, int nu)
    : A(Eigen::MatrixXd::Zero(ndx, ndx)),
      B(Eigen::MatrixXd::Zero(ndx, nu)),
      lx(Eigen::VectorXd::Zero(ndx)),
      lu(Eigen::VectorXd::Zero(nu)),
      lxx(Eigen::MatrixXd::Zero(ndx, ndx)),
      luu(Eigen::MatrixXd::Zero(nu, nu)),
      lux(Eigen::MatrixXd::Zero(nu, ndx)) {}

bool KnotDerivatives::allFinite() const {
  return A.allFinite() && B.allFinite() && lx.allFinite() && lu.allFinite() && lxx.allFinite() && luu.allFinite() &&
         lux.allFinite();
}

TerminalDerivatives::TerminalDerivatives(int ndx)
    : lx(Eigen::VectorXd::Zero(ndx)), lxx(Eigen::MatrixXd::Zero(ndx, ndx)) {}

bool TerminalDerivatives::allFinite() const { return lx.allFinite() && lxx.allFinite(); }

void ShootingProblem::setStartTime(double t0) {
  if (!std::isfinite(t0)) throw std::invalid_argument("ShootingProblem::setStartTime: the time must be finite");
  startTime_ = t0;
}

void VectorSpaceProblem::integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const {
  out = x + dx;
}

void VectorSpaceProblem::difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const {
  out = x1 - x0;
}

}  // namespace glissade
