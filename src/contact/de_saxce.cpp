#include "glissade/contact/de_saxce.hpp"

namespace glissade {

void deSaxceVelocities(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                       Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index i = 0; i < y.size() / 3; ++i) {
    const Eigen::Vector3d yi = y.segment<3>(3 * i);
    out.segment<3>(3 * i) = deSaxceVelocity(yi, mu[i]);
  }
}

void deSaxceJacobians(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                      Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  for (Eigen::Index i = 0; i < y.size() / 3; ++i) {
    const Eigen::Vector3d yi = y.segment<3>(3 * i);
    J.block<3, 3>(3 * i, 3 * i) = deSaxceJacobian(yi, mu[i]);
  }
}

}  // namespace glissade
