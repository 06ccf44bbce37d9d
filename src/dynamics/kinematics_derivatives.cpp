#include "glissade/dynamics/kinematics_derivatives.hpp"

namespace glissade {

void contactVelocityDerivative(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v) {
  data.dContactVelocity_dq.setZero();
  for (int f = 0; f < model.ncontacts(); ++f) {
    const ContactPoint& foot = model.contacts()[f];
    const std::vector<int>& support = model.supportDofs(foot.body);
    const Vec3 p = data.contactPosition.col(f);
    // Twist of the foot's body.
    Vec6 vb = data.J.leftCols<6>() * v.head<6>();
    for (std::size_t s = 6; s < support.size(); ++s) vb += data.J.col(support[s]) * v[support[s]];
    const Vec3 wb = vb.tail<3>();
    // d(Jv)/dq_m = [S_m x (v_b - v_parent(m))] at p + w_b x J_m. The base DoFs all support each
    // other (v_parent = 0); a joint's parent twist is the sum over the DoFs before it.
    Vec6 vParent = Vec6::Zero();
    for (std::size_t s = 0; s < support.size(); ++s) {
      const int m = support[s];
      if (s >= 6) {
        if (s > 6) vParent += data.J.col(support[s - 1]) * v[support[s - 1]];
        else vParent = data.J.leftCols<6>() * v.head<6>();
      }
      const Vec6 w = crossMotion(data.J.col(m), vb - vParent);
      const Vec3 Jm = data.contactJacobian.block<3, 1>(3 * f, m);
      data.dContactVelocity_dq.block<3, 1>(3 * f, m) = w.head<3>() + w.tail<3>().cross(p) + wb.cross(Jm);
    }
  }
}

void contactForceDerivative(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& contactForces) {
  data.dContactForce_dq.setZero();
  for (int f = 0; f < model.ncontacts(); ++f) {
    const ContactPoint& foot = model.contacts()[f];
    const std::vector<int>& support = model.supportDofs(foot.body);
    const Vec3 p = data.contactPosition.col(f);
    const Vec3 F = contactForces.segment<3>(3 * f);
    const Vec3 pxF = p.cross(F);
    const int n = static_cast<int>(support.size());
    for (int a = 0; a < n; ++a) {      // row: column k of J
      const int k = support[a];
      const Vec6 Sk = data.J.col(k);
      const Vec3 Fxwk = F.cross(Sk.tail<3>());
      for (int b = 0; b < n; ++b) {    // derivative direction m
        const int m = support[b];
        // F . (w_k x J_m): the foot point moves.
        double value = data.contactJacobian.block<3, 1>(3 * f, m).dot(Fxwk);
        // m supports k: all base DoFs support each other; a joint supports the DoFs after it.
        if (b < 6 || b < a) {
          const Vec6 X = crossMotion(data.J.col(m), Sk);
          value += F.dot(X.head<3>()) + X.tail<3>().dot(pxF);
        }
        data.dContactForce_dq(k, m) += value;
      }
    }
  }
}

}  // namespace glissade
