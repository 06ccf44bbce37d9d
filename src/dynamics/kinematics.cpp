#include "glissade/dynamics/kinematics.hpp"

#include <cmath>

#include "glissade/model/state.hpp"

namespace glissade {

namespace {

// Rotation by angle t about the unit axis a (Rodrigues): cos t 1 + sin t [a]x + (1 - cos t) a a^T.
Mat3 axisRotation(const Vec3& a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Mat3 R = (1.0 - c) * a * a.transpose();
  R.diagonal().array() += c;
  R(0, 1) -= s * a.z();
  R(1, 0) += s * a.z();
  R(0, 2) += s * a.y();
  R(2, 0) -= s * a.y();
  R(1, 2) -= s * a.x();
  R(2, 1) += s * a.x();
  return R;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  SE3& X0 = data.oMi[0];
  X0.R = baseRotation(q);
  X0.p = q.head<3>();
  data.liMi[0] = X0;
  // Base columns: Ad(oM0) e_k. Linear unit twists map to (R e_k, 0), angular to (p x R e_k, R e_k).
  for (int k = 0; k < 3; ++k) {
    const Vec3 r = X0.R.col(k);
    data.J.col(k) << r, Vec3::Zero();
    data.J.col(3 + k) << X0.p.cross(r), r;
  }
  model.body(0).inertia.transformed(X0).spatialMatrix(data.oI[0]);
  for (int i = 1; i < model.nbodies(); ++i) {
    const BodySpec& b = model.body(i);
    const int k = Model::velocityIndex(i);
    const double qi = q[k + 1];
    // liMi = placement * joint motion (a rotation about or a translation along the axis).
    SE3& local = data.liMi[i];
    if (b.jointType == JointType::Revolute) {
      local.R.noalias() = b.placement.R * axisRotation(b.axis, qi);
      local.p = b.placement.p;
    } else {
      local.R = b.placement.R;
      local.p = b.placement.p + qi * (b.placement.R * b.axis);
    }
    const SE3& P = data.oMi[b.parent];
    SE3& X = data.oMi[i];
    X.R.noalias() = P.R * local.R;
    X.p = P.p;
    X.p.noalias() += P.R * local.p;
    const Vec3 axisWorld = X.R * b.axis;
    if (b.jointType == JointType::Revolute)
      data.J.col(k) << X.p.cross(axisWorld), axisWorld;
    else
      data.J.col(k) << axisWorld, Vec3::Zero();
    b.inertia.transformed(X).spatialMatrix(data.oI[i]);
  }
}

void contactKinematics(const Model& model, Data& data) {
  data.contactJacobian.setZero();
  for (int f = 0; f < model.ncontacts(); ++f) {
    const ContactPoint& foot = model.contacts()[f];
    const Vec3 p = data.oMi[foot.body].apply(foot.offset);
    data.contactPosition.col(f) = p;
    for (int k : model.supportDofs(foot.body))
      data.contactJacobian.block<3, 1>(3 * f, k) = data.J.col(k).head<3>() + data.J.col(k).tail<3>().cross(p);
  }
}

}  // namespace glissade
