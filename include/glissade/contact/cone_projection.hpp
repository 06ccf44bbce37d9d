#pragma once
// Euclidean projection onto the Coulomb friction cone and its Jacobian.
//
//   K_mu = { z = (z_t1, z_t2, z_n) : ||z_t|| <= mu z_n },   mu > 0 (dimensionless)
//
// Components are in contact order (t1, t2, n); on the flat ground of glissade (normal +z) that is
// world (x, y, z). The dual cone is K_mu* = { y : mu ||y_t|| <= y_n } = K_(1/mu), the polar cone
// is K_mu° = -K_mu*. Every z splits uniquely as z = Pi(z) + Pi_K°(z) with the two parts
// orthogonal (Moreau), which is what makes  f = Pi(f - rho y)  equivalent to the complementarity
// conditions  f in K, y in K*, f^T y = 0  for every rho > 0 (paper eq. (1), NOTES-derivatives F2).
//
// With s = ||z_t|| and u = z_t / s, Pi(z) = argmin_{p in K_mu} ||p - z|| and D = dPi/dz are
//
//   Interior (stick)      s <= mu z_n   :  Pi(z) = z                                  D = I
//   Polar    (separated)  mu s <= -z_n  :  Pi(z) = 0                                  D = 0
//   Boundary (slide)      otherwise     :  Pi(z) = (z_n + mu s)/(1 + mu^2) (mu u, 1)
//
//        D = 1/(1+mu^2) [ mu^2 u u^T + k (1+mu^2) (I - u u^T)   mu u ]    k = mu (z_n + mu s)
//                       [ mu u^T                                  1  ]        / ((1+mu^2) s)
//
// On the boundary region Pi(z) is the orthogonal projection of z onto the ray of the cone's
// surface through z_t; D is symmetric, has eigenvalue 1 along that ray (mu u, 1), k in (0, 1)
// along the tangential direction orthogonal to u, and 0 along the outward normal (u, -mu):
// rank 2. In every region 0 <= D <= I.
//
// Ties: a point on a region boundary belongs to the first region of the list above whose
// inequality holds (z = 0 is Interior). At those points D is one consistent element of the
// generalized Jacobian, not "the" derivative (the projection is not differentiable there).
//
// The single-cone kernels are inline: the cone solver calls them in its inner loops. The norms
// use sqrt(x^2 + y^2) (no hypot), valid for |z| < 1e150.
#include <cmath>

#include <Eigen/Core>

namespace glissade {

enum class ConeRegion { Interior, Polar, Boundary };

/// Region of z (see the table above).
inline ConeRegion coneRegion(const Eigen::Vector3d& z, double mu) {
  const double s = std::sqrt(z[0] * z[0] + z[1] * z[1]);
  if (s <= mu * z[2]) return ConeRegion::Interior;
  if (mu * s <= -z[2]) return ConeRegion::Polar;
  return ConeRegion::Boundary;
}

/// Pi(z): projection of z onto K_mu.
inline Eigen::Vector3d projectOntoCone(const Eigen::Vector3d& z, double mu) {
  const double s = std::sqrt(z[0] * z[0] + z[1] * z[1]);
  if (s <= mu * z[2]) return z;
  if (mu * s <= -z[2]) return Eigen::Vector3d::Zero();
  // s > 0 here: s = 0 falls in one of the first two cases. Same arithmetic as
  // projectOntoConeWithJacobian, so the two agree to the last bit.
  const double pn = (z[2] + mu * s) * (1.0 / (1.0 + mu * mu));
  const double ux = z[0] / s, uy = z[1] / s;
  return {mu * pn * ux, mu * pn * uy, pn};
}

struct ConeProjection {
  ConeRegion region = ConeRegion::Interior;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     ///< Pi(z)
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  ///< D = dPi/dz
};

/// Pi(z), D = dPi/dz and the region, computed together.
inline ConeProjection projectOntoConeWithJacobian(const Eigen::Vector3d& z, double mu) {
  ConeProjection out;
  const double s = std::sqrt(z[0] * z[0] + z[1] * z[1]);
  if (s <= mu * z[2]) {
    out.region = ConeRegion::Interior;
    out.point = z;
    out.jacobian.setIdentity();
    return out;
  }
  if (mu * s <= -z[2]) {
    out.region = ConeRegion::Polar;
    return out;  // point and jacobian are zero
  }
  out.region = ConeRegion::Boundary;
  const double inv = 1.0 / (1.0 + mu * mu);
  const double pn = (z[2] + mu * s) * inv;
  const double ux = z[0] / s, uy = z[1] / s;
  out.point = {mu * pn * ux, mu * pn * uy, pn};
  // Tangential block: mu^2/(1+mu^2) u u^T + k (I - u u^T), with k = mu pn / s.
  const double k = mu * pn / s;
  const double a = mu * mu * inv - k;  // coefficient of u u^T once k I is split off
  Eigen::Matrix3d& D = out.jacobian;
  D(0, 0) = k + a * ux * ux;
  D(1, 1) = k + a * uy * uy;
  D(0, 1) = D(1, 0) = a * ux * uy;
  D(0, 2) = D(2, 0) = mu * inv * ux;
  D(1, 2) = D(2, 1) = mu * inv * uy;
  D(2, 2) = inv;
  return out;
}

/// The floating-point membership test that every force returned by glissade satisfies:
/// sqrt(f_x^2 + f_y^2) <= mu f_z, evaluated exactly as written.
inline bool insideCone(const Eigen::Vector3d& f, double mu) {
  return std::sqrt(f[0] * f[0] + f[1] * f[1]) <= mu * f[2];
}

/// Makes insideCone(f, mu) hold by the smallest practical change: a no-op when it already holds
/// and f is finite; otherwise f is first projected onto K_mu and the tangential part is then shrunk by a few ulps
/// until the test passes (the projection alone can miss it by rounding). Non-finite f becomes 0.
/// The change is O(eps |f|) for f within rounding of K_mu, e.g. any output of projectOntoCone.
void enforceInsideCone(Eigen::Vector3d& f, double mu);

/// Pi for the product of the nc cones K_mu_0 x .. x K_mu_(nc-1), each contact with its own
/// coefficient mu_i = mu[i] (mu has nc entries, each > 0): z, p have 3 nc entries, contact i at
/// [3i, 3i + 3). p may alias z.
void projectOntoConeProduct(const Eigen::Ref<const Eigen::VectorXd>& z,
                            const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::VectorXd> p);

/// D = dPi/dz for the product of cones (mu as for projectOntoConeProduct): writes the full
/// 3nc x 3nc matrix (block diagonal, zero off the 3x3 diagonal blocks).
void coneProductProjectionJacobian(const Eigen::Ref<const Eigen::VectorXd>& z,
                                   const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::MatrixXd> D);

}  // namespace glissade
