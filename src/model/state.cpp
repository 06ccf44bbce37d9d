#include "glissade/model/state.hpp"

#include <cmath>
#include <numbers>

#include "glissade/model/so3.hpp"
#include "glissade/model/state_manifold.hpp"

namespace glissade {

Mat3 baseRotation(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
}

// Unit quaternion of Exp(w).
static Eigen::Quaterniond quaternionExp(const Vec3& w) {
  const double t = w.norm();
  const double half = 0.5 * t;
  const double s = t < 1e-8 ? 0.5 - t * t / 48.0 : std::sin(half) / t;
  return Eigen::Quaterniond(std::cos(half), s * w.x(), s * w.y(), s * w.z());
}

void normalizeConfiguration(Eigen::Ref<Eigen::VectorXd> q) { q.segment<4>(3).normalize(); }

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& dq, Eigen::Ref<Eigen::VectorXd> out) {
  const Mat3 R = baseRotation(q);
  const Vec3 p = q.head<3>() + R * dq.head<3>();
  // Quaternion product keeps the representation continuous (no sign flips).
  const Eigen::Quaterniond q0(q[6], q[3], q[4], q[5]);
  Eigen::Quaterniond q1 = q0 * quaternionExp(dq.segment<3>(3));
  q1.normalize();
  const int nu = model.nu();
  out.tail(nu) = q.tail(nu) + dq.tail(nu);
  out.head<3>() = p;
  out[3] = q1.x();
  out[4] = q1.y();
  out[5] = q1.z();
  out[6] = q1.w();
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> out) {
  const Mat3 R0 = baseRotation(q0);
  const Mat3 R1 = baseRotation(q1);
  const int nu = model.nu();
  out.head<3>() = R0.transpose() * (q1.head<3>() - q0.head<3>());
  out.segment<3>(3) = so3::log(R0.transpose() * R1);
  out.tail(nu) = q1.tail(nu) - q0.tail(nu);
}

void integrateJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& dq,
                        Eigen::Ref<Eigen::MatrixXd> dOut_dq, Eigen::Ref<Eigen::MatrixXd> dOut_ddq) {
  const Vec3 dp = dq.head<3>();
  const Vec3 dth = dq.segment<3>(3);
  const Mat3 Et = so3::exp(dth).transpose();
  dOut_dq.setIdentity();
  dOut_ddq.setIdentity();
  // out_p = p + R dp: in the tangent at out, d out_p = Exp(dth)^T (eta_p - [dp]x eta_th).
  dOut_dq.topLeftCorner<3, 3>() = Et;
  dOut_dq.block<3, 3>(0, 3) = -Et * skew(dp);
  dOut_dq.block<3, 3>(3, 3) = Et;
  dOut_ddq.topLeftCorner<3, 3>() = Et;
  dOut_ddq.block<3, 3>(3, 3) = so3::rightJacobian(dth);
}

void differenceJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                         const Eigen::Ref<const Eigen::VectorXd>& q1,
                         Eigen::Ref<Eigen::MatrixXd> dOut_dq0, Eigen::Ref<Eigen::MatrixXd> dOut_dq1) {
  const Mat3 R0 = baseRotation(q0);
  const Mat3 R1 = baseRotation(q1);
  const Mat3 R01 = R0.transpose() * R1;
  const Vec3 dp = R0.transpose() * (q1.head<3>() - q0.head<3>());
  const Vec3 dth = so3::log(R01);
  const Mat3 JrInv = so3::rightJacobianInverse(dth);
  dOut_dq0.setIdentity();
  dOut_dq0 *= -1.0;
  dOut_dq0.block<3, 3>(0, 3) = skew(dp);
  // Jl^-1(w) = Jr^-1(w)^T
  dOut_dq0.block<3, 3>(3, 3) = -JrInv.transpose();
  dOut_dq1.setIdentity();
  dOut_dq1.topLeftCorner<3, 3>() = R01;
  dOut_dq1.block<3, 3>(3, 3) = JrInv;
}

Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd q(model.nq());
  for (int k = 0; k < 3; ++k) q[k] = unit(rng);
  Eigen::Quaterniond quat(normal(rng), normal(rng), normal(rng), normal(rng));
  quat.normalize();
  q[3] = quat.x();
  q[4] = quat.y();
  q[5] = quat.z();
  q[6] = quat.w();
  for (int j = 0; j < model.nu(); ++j) {
    const double lo = std::max(model.positionLower()[j], -std::numbers::pi);
    const double hi = std::min(model.positionUpper()[j], std::numbers::pi);
    q[7 + j] = lo + 0.5 * (unit(rng) + 1.0) * (hi - lo);
  }
  return q;
}

void stateIntegrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Ref<const Eigen::VectorXd>& dx, Eigen::Ref<Eigen::VectorXd> out) {
  const int nq = model.nq(), nv = model.nv();
  integrate(model, x.head(nq), dx.head(nv), out.head(nq));
  out.tail(nv) = x.tail(nv) + dx.tail(nv);
}

void stateDifference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x0,
                     const Eigen::Ref<const Eigen::VectorXd>& x1, Eigen::Ref<Eigen::VectorXd> out) {
  const int nq = model.nq(), nv = model.nv();
  difference(model, x0.head(nq), x1.head(nq), out.head(nv));
  out.tail(nv) = x1.tail(nv) - x0.tail(nv);
}

}  // namespace glissade

namespace glissade {

void RobotStateManifold::integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const {
  stateIntegrate(model_, x, dx, out);
}

void RobotStateManifold::difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const {
  stateDifference(model_, x0, x1, out);
}

}  // namespace glissade
