#include "test_problems.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace glissade::testing {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct NoWorkspace final : ProblemWorkspace {};

Mat3 skew(const Vec3& w) {
  Mat3 s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

// SO(3) maps on unit quaternions (rotation vectors in rad).
Eigen::Quaterniond quaternionExp(const Vec3& w) {
  const double t = w.norm();
  const double s = t < 1e-8 ? 0.5 - t * t / 48.0 : std::sin(0.5 * t) / t;
  return Eigen::Quaterniond(std::cos(0.5 * t), s * w.x(), s * w.y(), s * w.z());
}

Vec3 quaternionLog(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec() / q.w();
  return 2.0 * std::atan2(s, q.w()) / s * q.vec();
}

// Right Jacobian of Exp and its inverse.
Mat3 rightJacobian(const Vec3& w) {
  const double t2 = w.squaredNorm();
  const Mat3 W = skew(w);
  if (t2 < 1e-10) return Mat3::Identity() - 0.5 * W + W * W / 6.0;
  const double t = std::sqrt(t2);
  return Mat3::Identity() - (1.0 - std::cos(t)) / t2 * W + (t - std::sin(t)) / (t2 * t) * W * W;
}

Mat3 rightJacobianInverse(const Vec3& w) {
  const double t2 = w.squaredNorm();
  const Mat3 W = skew(w);
  if (t2 < 1e-10) return Mat3::Identity() + 0.5 * W + W * W / 12.0;
  const double t = std::sqrt(t2);
  return Mat3::Identity() + 0.5 * W + (1.0 / t2 - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t))) * W * W;
}

Eigen::Quaterniond orientation(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
}

void setOrientation(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Quaterniond& q) {
  x.head<4>() = q.coeffs();  // Eigen stores (x, y, z, w)
}

}  // namespace

// --- Pendulum ---------------------------------------------------------------------------------

std::unique_ptr<ProblemWorkspace> PendulumProblem::createWorkspace() const { return std::make_unique<NoWorkspace>(); }

bool PendulumProblem::step(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&, VectorRef xnext,
                           double& cost, VectorRef parts) const {
  const double omega = x[1] + dt * (-(g / l) * std::sin(x[0]) - b * x[1] + u[0] / (m * l * l));
  xnext[0] = x[0] + dt * omega;
  xnext[1] = omega;
  cost = 0.5 * r * u[0] * u[0];
  parts[0] += cost;
  return true;
}

bool PendulumProblem::terminalCost(const ConstVectorRef& x, ProblemWorkspace&, double& cost, VectorRef parts) const {
  const double e = x[0] - std::numbers::pi;
  cost = 0.5 * w * (e * e + x[1] * x[1]);
  parts[1] += cost;
  return true;
}

bool PendulumProblem::linearize(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&,
                                KnotDerivatives& out) const {
  // Row 0: theta+ = theta + dt omega+; row 1: omega+.
  const double dW_dTheta = -dt * (g / l) * std::cos(x[0]);
  const double dW_dOmega = 1.0 - dt * b;
  const double dW_dU = dt / (m * l * l);
  out.A << 1.0 + dt * dW_dTheta, dt * dW_dOmega, dW_dTheta, dW_dOmega;
  out.B << dt * dW_dU, dW_dU;
  out.lx.setZero();
  out.lu[0] = r * u[0];
  out.lxx.setZero();
  out.luu(0, 0) = r;
  out.lux.setZero();
  return true;
}

bool PendulumProblem::linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace&, TerminalDerivatives& out) const {
  out.lx << w * (x[0] - std::numbers::pi), w * x[1];
  out.lxx = w * Eigen::Matrix2d::Identity();
  return true;
}

// --- Rigid body in SO(3) ------------------------------------------------------------------------

RigidBodyProblem::RigidBodyProblem() : target(Eigen::AngleAxisd(2.6, Vec3(1.0, 2.0, -1.0).normalized())) {}

std::unique_ptr<ProblemWorkspace> RigidBodyProblem::createWorkspace() const { return std::make_unique<NoWorkspace>(); }

Eigen::VectorXd RigidBodyProblem::state(const Eigen::Quaterniond& q, const Vec3& omega) {
  Eigen::VectorXd x(7);
  setOrientation(x, q.normalized());
  x.tail<3>() = omega;
  return x;
}

void RigidBodyProblem::integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const {
  setOrientation(out, (orientation(x) * quaternionExp(dx.head<3>())).normalized());
  out.tail<3>() = x.tail<3>() + dx.tail<3>();
}

void RigidBodyProblem::difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const {
  out.head<3>() = quaternionLog(orientation(x0).conjugate() * orientation(x1));
  out.tail<3>() = x1.tail<3>() - x0.tail<3>();
}

Vec3 RigidBodyProblem::attitudeError(const ConstVectorRef& x) const {
  return quaternionLog(target.conjugate() * orientation(x));
}

bool RigidBodyProblem::step(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&, VectorRef xnext,
                            double& cost, VectorRef parts) const {
  const Vec3 omega = x.tail<3>();
  const Vec3 I = inertia;
  const Vec3 omegaNext = omega + dt * (u.head<3>() - omega.cross(I.cwiseProduct(omega))).cwiseQuotient(I);
  setOrientation(xnext, (orientation(x) * quaternionExp(dt * omegaNext)).normalized());
  xnext.tail<3>() = omegaNext;
  cost = 0.5 * r * u.squaredNorm() + 0.5 * v * omega.squaredNorm();
  parts[0] += cost;
  return true;
}

bool RigidBodyProblem::terminalCost(const ConstVectorRef& x, ProblemWorkspace&, double& cost, VectorRef parts) const {
  cost = 0.5 * wR * attitudeError(x).squaredNorm() + 0.5 * wW * x.tail<3>().squaredNorm();
  parts[1] += cost;
  return true;
}

bool RigidBodyProblem::linearize(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&,
                                 KnotDerivatives& out) const {
  const Vec3 omega = x.tail<3>();
  const Mat3 I = inertia.asDiagonal();
  const Mat3 Iinv = inertia.cwiseInverse().asDiagonal();
  const Vec3 omegaNext = omega + dt * Iinv * (u.head<3>() - omega.cross(I * omega));
  const Vec3 phi = dt * omegaNext;
  // d omega+ / d omega: the gyroscopic term -omega x I omega varies by [I omega]x - [omega]x I.
  const Mat3 dW_dW = Mat3::Identity() + dt * Iinv * (skew(I * omega) - skew(omega) * I);
  const Mat3 dW_dU = dt * Iinv;
  // q Exp(d) Exp(phi) = q Exp(phi) Exp(R(phi)^T d);  Exp(phi + dphi) = Exp(phi) Exp(Jr(phi) dphi).
  const Mat3 Jr = rightJacobian(phi);
  out.A.setZero();
  out.A.topLeftCorner<3, 3>() = quaternionExp(phi).toRotationMatrix().transpose();
  out.A.topRightCorner<3, 3>() = dt * Jr * dW_dW;
  out.A.bottomRightCorner<3, 3>() = dW_dW;
  out.B.topRows<3>() = dt * Jr * dW_dU;
  out.B.bottomRows<3>() = dW_dU;
  out.lx.head<3>().setZero();
  out.lx.tail<3>() = v * omega;
  out.lu = r * u;
  out.lxx.setZero();
  out.lxx.bottomRightCorner<3, 3>() = v * Mat3::Identity();
  out.luu = r * Eigen::Matrix3d::Identity();
  out.lux.setZero();
  return true;
}

bool RigidBodyProblem::linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace&, TerminalDerivatives& out) const {
  // Log(q_t^-1 q Exp(d)) = e + Jr^-1(e) d to first order.
  const Vec3 e = attitudeError(x);
  const Mat3 J = rightJacobianInverse(e);
  out.lx.head<3>() = wR * J.transpose() * e;
  out.lx.tail<3>() = wW * x.tail<3>();
  out.lxx.setZero();
  out.lxx.topLeftCorner<3, 3>() = wR * J.transpose() * J;
  out.lxx.bottomRightCorner<3, 3>() = wW * Mat3::Identity();
  return true;
}

// --- Scalar problems ----------------------------------------------------------------------------

std::unique_ptr<ProblemWorkspace> ScalarProblem::createWorkspace() const { return std::make_unique<NoWorkspace>(); }

bool ScalarProblem::terminalCost(const ConstVectorRef& x, ProblemWorkspace&, double& cost, VectorRef parts) const {
  cost = 0.5 * x[0] * x[0];
  parts[0] += cost;
  return true;
}

bool ScalarProblem::linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace&, TerminalDerivatives& out) const {
  out.lx[0] = x[0];
  out.lxx(0, 0) = 1.0;
  return true;
}

bool DoubleWellProblem::step(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&, VectorRef xnext,
                             double& cost, VectorRef parts) const {
  const double uu = u[0] * u[0];
  xnext[0] = x[0] + 0.1 * u[0];
  cost = 0.25 * uu * uu - 0.5 * uu + 0.5 * x[0] * x[0];
  parts[0] += cost;
  return true;
}

bool DoubleWellProblem::linearize(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&,
                                  KnotDerivatives& out) const {
  out.A(0, 0) = 1.0;
  out.B(0, 0) = 0.1;
  out.lx[0] = x[0];
  out.lu[0] = u[0] * u[0] * u[0] - u[0];
  out.lxx(0, 0) = 1.0;
  out.luu(0, 0) = 3.0 * u[0] * u[0] - 1.0;
  out.lux(0, 0) = 0.0;
  return true;
}

bool KinkProblem::step(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&, VectorRef xnext,
                       double& cost, VectorRef parts) const {
  xnext[0] = x[0] + u[0];
  cost = std::abs(u[0] - target) + 0.5 * x[0] * x[0];
  parts[0] += cost;
  return true;
}

bool KinkProblem::linearize(int, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace&,
                            KnotDerivatives& out) const {
  out.A(0, 0) = 1.0;
  out.B(0, 0) = 1.0;
  out.lx[0] = x[0];
  out.lu[0] = u[0] > target ? 1.0 : -1.0;
  out.lxx(0, 0) = 1.0;
  out.luu(0, 0) = 1.0;
  out.lux(0, 0) = 0.0;
  return true;
}

// --- Failing wrapper -----------------------------------------------------------------------------

bool FailingProblem::step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                          VectorRef xnext, double& cost, VectorRef parts) const {
  if (u.lpNorm<Eigen::Infinity>() <= stepLimit_) return inner_.step(n, x, u, ws, xnext, cost, parts);
  if (!silentNaN_) return false;
  inner_.step(n, x, u, ws, xnext, cost, parts);
  xnext[0] = std::numeric_limits<double>::quiet_NaN();
  return true;
}

bool FailingProblem::linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                               KnotDerivatives& out) const {
  if (u.lpNorm<Eigen::Infinity>() <= linearizeLimit_) {
    if (!inner_.linearize(n, x, u, ws, out)) return false;
    if (invertGradient_) {
      out.lx = -out.lx;
      out.lu = -out.lu;
    }
    return true;
  }
  if (!silentNaN_) return false;
  inner_.linearize(n, x, u, ws, out);
  out.A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  return true;
}

// --- Finite differences --------------------------------------------------------------------------

bool finiteDifferenceKnot(const ShootingProblem& problem, int n, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          ProblemWorkspace& ws, KnotDerivatives& out, double h) {
  const int ndx = problem.ndx(), nu = problem.nu();
  Eigen::VectorXd parts = Eigen::VectorXd::Zero(problem.costPartCount());
  Eigen::VectorXd f0(problem.nx()), fPlus(problem.nx()), fMinus(problem.nx());
  Eigen::VectorXd dPlus(ndx), dMinus(ndx);
  double c0, cPlus, cMinus;
  bool ok = problem.step(n, x, u, ws, f0, c0, parts);
  // Central difference of (f, l) along a perturbed (x, u) pair.
  auto central = [&](const Eigen::VectorXd& xp, const Eigen::VectorXd& up, const Eigen::VectorXd& xm,
                     const Eigen::VectorXd& um, Eigen::Ref<Eigen::VectorXd> column, double& gradient) {
    ok = problem.step(n, xp, up, ws, fPlus, cPlus, parts) && ok;
    ok = problem.step(n, xm, um, ws, fMinus, cMinus, parts) && ok;
    problem.difference(f0, fPlus, dPlus);
    problem.difference(f0, fMinus, dMinus);
    column = (dPlus - dMinus) / (2.0 * h);
    gradient = (cPlus - cMinus) / (2.0 * h);
  };
  Eigen::VectorXd xp(problem.nx()), xm(problem.nx()), e = Eigen::VectorXd::Zero(ndx);
  for (int i = 0; i < ndx; ++i) {
    e[i] = h;
    problem.integrate(x, e, xp);
    problem.integrate(x, -e, xm);
    e[i] = 0.0;
    central(xp, u, xm, u, out.A.col(i), out.lx[i]);
  }
  for (int j = 0; j < nu; ++j) {
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    central(x, up, x, um, out.B.col(j), out.lu[j]);
  }
  return ok;
}

bool finiteDifferenceTerminal(const ShootingProblem& problem, const Eigen::VectorXd& x, ProblemWorkspace& ws,
                              TerminalDerivatives& out, double h) {
  Eigen::VectorXd parts = Eigen::VectorXd::Zero(problem.costPartCount());
  Eigen::VectorXd xp(problem.nx()), xm(problem.nx()), e = Eigen::VectorXd::Zero(problem.ndx());
  bool ok = true;
  for (int i = 0; i < problem.ndx(); ++i) {
    double cPlus = 0.0, cMinus = 0.0;
    e[i] = h;
    problem.integrate(x, e, xp);
    problem.integrate(x, -e, xm);
    e[i] = 0.0;
    ok = problem.terminalCost(xp, ws, cPlus, parts) && problem.terminalCost(xm, ws, cMinus, parts) && ok;
    out.lx[i] = (cPlus - cMinus) / (2.0 * h);
  }
  return ok;
}

}  // namespace glissade::testing
