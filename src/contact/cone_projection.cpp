#include "glissade/contact/cone_projection.hpp"

#include <limits>

namespace glissade {

void enforceInsideCone(Eigen::Vector3d& f, double mu) {
  if (!f.allFinite()) {  // before the test: (1, 0, inf) passes it
    f.setZero();
    return;
  }
  if (insideCone(f, mu)) return;
  f = projectOntoCone(f, mu);
  // Rounding of the projection can leave sqrt(fx^2 + fy^2) a few ulps above mu fz; shrink the
  // tangential part geometrically. A handful of steps always suffices; the last resort (drop
  // the tangential part) keeps the guarantee even for squares that overflow.
  constexpr double kShrink = 1.0 - 4.0 * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < 8 && !insideCone(f, mu); ++k) {
    f[0] *= kShrink;
    f[1] *= kShrink;
  }
  if (!insideCone(f, mu)) {
    f[0] = 0.0;
    f[1] = 0.0;
    if (!(f[2] >= 0.0)) f[2] = 0.0;
  }
}

void projectOntoConeProduct(const Eigen::Ref<const Eigen::VectorXd>& z,
                            const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::VectorXd> p) {
  for (Eigen::Index i = 0; i < z.size() / 3; ++i) {
    const Eigen::Vector3d zi = z.segment<3>(3 * i);
    p.segment<3>(3 * i) = projectOntoCone(zi, mu[i]);
  }
}

void coneProductProjectionJacobian(const Eigen::Ref<const Eigen::VectorXd>& z,
                                   const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::MatrixXd> D) {
  D.setZero();
  for (Eigen::Index i = 0; i < z.size() / 3; ++i) {
    const Eigen::Vector3d zi = z.segment<3>(3 * i);
    D.block<3, 3>(3 * i, 3 * i) = projectOntoConeWithJacobian(zi, mu[i]).jacobian;
  }
}

}  // namespace glissade
