// The ground interface: the contact-frame rule (an orthonormal, right-handed frame with the normal
// last) and its derivatives with respect to the contact position against central differences, on
// a curved ground (the dome of tests/support) where they do not vanish, including normals near the
// x axis where the reference axis switches.
#include <gtest/gtest.h>

#include <random>

#include "dome_ground.hpp"
#include "glissade/contact/flat_ground.hpp"
#include "glissade/contact/ground.hpp"
#include "glissade/numerics/finite_differences.hpp"

namespace glissade {
namespace {

ContactFrame frameAt(const Ground& ground, const Vec3& p, double radius) {
  GroundQuery q;
  ground.query(p, radius, q);
  ContactFrame f;
  contactFrame(q, f);
  return f;
}

TEST(Ground, FrameIsOrthonormalWithTheNormalLast) {
  const testing::DomeGround dome(Vec3(0.1, -0.2, -2.0), 2.0);
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 p = Vec3(0.1, -0.2, -2.0) + 2.1 * Vec3(n(rng), n(rng), n(rng)).normalized();
    const ContactFrame f = frameAt(dome, p, 0.03);
    EXPECT_LT((f.rotation.transpose() * f.rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(f.rotation.determinant(), 1.0, 1e-14);
    EXPECT_LT((f.normal() - (p - Vec3(0.1, -0.2, -2.0)).normalized()).norm(), 1e-14);
    EXPECT_NEAR(f.gap, 0.1 - 0.03, 1e-14);
    EXPECT_FALSE(f.constant);
  }
}

// d R / d p_k and d gap / d p against central differences, for normals all around the dome
// (either side of the switch of the reference axis at |n . x| = 0.9).
TEST(Ground, FrameDerivativesMatchFiniteDifferences) {
  const Vec3 centre(0.1, -0.2, -2.0);
  const testing::DomeGround dome(centre, 2.0);
  const std::vector<Vec3> directions = {Vec3(0, 0, 1), Vec3(0.3, -0.2, 1), Vec3(0.85, 0.0, 0.52), Vec3(0.95, 0.1, 0.29),
                                        Vec3(-0.7, 0.7, 0.14), Vec3(0.0, 0.0, -1.0)};
  for (const Vec3& direction : directions) {
    const Vec3 p = centre + 2.05 * direction.normalized();
    const ContactFrame f = frameAt(dome, p, 0.02);
    const Eigen::MatrixXd dR = fd::centralDifference(
        [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
          const ContactFrame g = frameAt(dome, x, 0.02);
          y = Eigen::Map<const Eigen::VectorXd>(g.rotation.data(), 9);
        },
        Eigen::VectorXd(p), 1e-7);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Map<const Eigen::VectorXd> analytic(f.rotationDerivative[k].data(), 9);
      EXPECT_LT(fd::relativeError(analytic, dR.col(k)), 1e-7) << "direction " << direction.transpose() << ", k " << k;
    }
    const Eigen::MatrixXd dGap = fd::centralDifference(
        [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = Eigen::VectorXd::Constant(1, frameAt(dome, x, 0.02).gap); },
        Eigen::VectorXd(p));
    EXPECT_LT(fd::relativeError(f.gapGradient.transpose(), dGap), 1e-8);
  }
}

TEST(Ground, FlatGroundFrameIsConstant) {
  const FlatGround flat(-0.3);
  const ContactFrame f = frameAt(flat, Vec3(1.0, 2.0, -0.25), 0.02);
  EXPECT_TRUE(f.constant);
  EXPECT_NEAR(f.gap, 0.03, 1e-15);
  for (const Mat3& D : f.rotationDerivative) EXPECT_TRUE(D.isZero(0.0));
}

}  // namespace
}  // namespace glissade
