#pragma once
// De Saxce's modified velocity: exact Coulomb friction as a cone complementarity problem.
//
// For a contact velocity y = (y_t1, y_t2, y_n) [m/s] and friction coefficient mu > 0,
//
//   y^ = y + mu ||y_t|| e_n          (e_n = (0, 0, 1))
//
// and Coulomb's law with Signorini's condition at the velocity level (the "bipotential" form of
// De Saxce and Feng) is the cone complementarity  f in K_mu, y^ in K_mu*, f^T y^ = 0
// (cone_projection.hpp): y^ in K_mu* reads y_n >= 0 whatever y_t, and f^T y^ = 0 then splits into
// Signorini (f_n y_n = 0) and maximum dissipation (f_t = -mu f_n y_t / ||y_t|| when y_t != 0).
// With y = G f + c this is the Coulomb problem of cone_qp.hpp (FrictionModel::Coulomb); the convex
// problem (1) of the paper is the same complementarity with y in place of y^.
//
// Jacobian. dy^/dy = I + mu e_n u^T on the tangential columns, u = y_t / ||y_t||:
//
//   [ 1       0       0 ]
//   [ 0       1       0 ]          (determinant 1: always invertible)
//   [ mu u_1  mu u_2  1 ]
//
// At y_t = 0 the norm is not differentiable; its generalized gradients are the vectors u with
// ||u|| <= 1. glissade takes u = 0 there (dy^/dy = I, the Jacobian of the relaxed problem). The
// choice cannot change the implicit derivative of a solution away from regime boundaries: y_t = 0
// at a solution means stick or separated; a sticking contact has D = dPi/dz = I, so its rows read
// rho dy^/dy dy = 0 and dy = 0 for any invertible dy^/dy, and a separated one has D = 0, so its
// rows read df = 0 without it. Only at a regime boundary (not differentiable anyway) does it pick
// one side.
//
// The norm uses sqrt(x^2 + y^2) (no hypot), like cone_projection.hpp.
#include <cmath>

#include <Eigen/Core>

namespace glissade {

/// y^ = y + mu ||y_t|| e_n.
inline Eigen::Vector3d deSaxceVelocity(const Eigen::Vector3d& y, double mu) {
  return {y[0], y[1], y[2] + mu * std::sqrt(y[0] * y[0] + y[1] * y[1])};
}

/// d y^ / d y (see above; the identity at y_t = 0).
inline Eigen::Matrix3d deSaxceJacobian(const Eigen::Vector3d& y, double mu) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  const double s = std::sqrt(y[0] * y[0] + y[1] * y[1]);
  if (s > 0.0) {
    J(2, 0) = mu * y[0] / s;
    J(2, 1) = mu * y[1] / s;
  }
  return J;
}

/// y^ for nc contacts, contact i with its own coefficient mu[i] (mu has nc entries, each > 0):
/// y, out have 3 nc entries, contact i at [3i, 3i + 3). out may alias y.
void deSaxceVelocities(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                       Eigen::Ref<Eigen::VectorXd> out);

/// d y^ / d y for nc contacts (mu as for deSaxceVelocities): writes the full 3nc x 3nc matrix
/// (block diagonal, zero off the 3x3 diagonal blocks).
void deSaxceJacobians(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                      Eigen::Ref<Eigen::MatrixXd> J);

}  // namespace glissade
