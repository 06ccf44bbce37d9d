// Projection onto K_mu and its Jacobian (contact/cone_projection.hpp).
#include "glissade/contact/cone_projection.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

namespace glissade {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr std::array<double, 3> kMus = {0.05, 0.7, 2.0};

double tangential(const Vector3d& z) { return std::hypot(z[0], z[1]); }

// A random point of the requested region, its angle to the normal axis drawn inside the
// region's angular range shrunk by 10% of the range on both sides (K: [0, atan mu]; slide:
// [atan mu, atan mu + pi/2]; polar: [atan mu + pi/2, pi]), its norm in [0.5, 2].
Vector3d randomPointIn(ConeRegion region, double mu, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = std::atan(mu), pi = 3.141592653589793;
  double lo = 0.0, hi = a;
  if (region == ConeRegion::Boundary) lo = a, hi = a + 0.5 * pi;
  if (region == ConeRegion::Polar) lo = a + 0.5 * pi, hi = pi;
  const double width = hi - lo;
  const double theta = lo + width * (0.1 + 0.8 * u(rng));
  const double phi = 2.0 * pi * u(rng), r = 0.5 + 1.5 * u(rng);
  return r * Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

TEST(ConeProjection, RegionsOfHandMadePoints) {
  const double mu = 0.5;
  EXPECT_EQ(coneRegion({0.1, 0.0, 1.0}, mu), ConeRegion::Interior);
  EXPECT_EQ(coneRegion({0.0, 0.0, 0.0}, mu), ConeRegion::Interior);  // tie: the apex is Interior
  EXPECT_EQ(coneRegion({0.5, 0.0, 1.0}, mu), ConeRegion::Interior);  // on the surface of K
  EXPECT_EQ(coneRegion({0.1, 0.0, -1.0}, mu), ConeRegion::Polar);
  EXPECT_EQ(coneRegion({2.0, 0.0, -1.0}, mu), ConeRegion::Polar);    // on the polar surface
  EXPECT_EQ(coneRegion({1.0, 0.0, 0.0}, mu), ConeRegion::Boundary);
  EXPECT_EQ(coneRegion({0.0, 3.0, 1.0}, mu), ConeRegion::Boundary);
}

TEST(ConeProjection, ClosedFormOfTheSlideRegion) {
  // z = (1, 0, 0), mu = 0.5: the ray (mu, 0, 1)/|.| gets (z . ray) ray = 0.4 (0.5, 0, 1).
  const Vector3d p = projectOntoCone({1.0, 0.0, 0.0}, 0.5);
  EXPECT_NEAR(p[0], 0.2, 1e-15);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_NEAR(p[2], 0.4, 1e-15);
}

// Moreau: p = Pi_K(z) iff p in K, z - p in the polar cone, p . (z - p) = 0. This characterizes the
// projection independently of the formula.
TEST(ConeProjection, SatisfiesTheMoreauConditionsInEveryRegion) {
  std::mt19937 rng(11);
  for (double mu : kMus) {
    for (ConeRegion region : {ConeRegion::Interior, ConeRegion::Polar, ConeRegion::Boundary}) {
      for (int k = 0; k < 200; ++k) {
        const Vector3d z = randomPointIn(region, mu, rng);
        const Vector3d p = projectOntoCone(z, mu);
        const Vector3d r = z - p;
        const double tol = 1e-14 * z.norm();
        EXPECT_LE(tangential(p) - mu * p[2], tol) << "p not in K";
        EXPECT_LE(mu * tangential(r) + r[2], tol) << "z - p not in the polar cone";
        EXPECT_LE(std::abs(p.dot(r)), tol * z.norm());
        EXPECT_LE((projectOntoCone(p, mu) - p).norm(), tol) << "not idempotent";
        if (region == ConeRegion::Interior) {
          EXPECT_EQ(p, z);
        }
        if (region == ConeRegion::Polar) {
          EXPECT_EQ(p, Vector3d::Zero());
        }
        if (region == ConeRegion::Boundary) {
          EXPECT_NEAR(tangential(p), mu * p[2], tol);
        }
      }
    }
  }
}

TEST(ConeProjection, JacobianMatchesCentralDifferencesInEachRegion) {
  std::mt19937 rng(12);
  const double h = 1e-6;
  for (double mu : kMus) {
    for (ConeRegion region : {ConeRegion::Interior, ConeRegion::Polar, ConeRegion::Boundary}) {
      for (int k = 0; k < 100; ++k) {
        const Vector3d z = randomPointIn(region, mu, rng);
        const ConeProjection proj = projectOntoConeWithJacobian(z, mu);
        ASSERT_EQ(proj.region, region);
        EXPECT_EQ(proj.point, projectOntoCone(z, mu));
        Matrix3d fd;
        for (int j = 0; j < 3; ++j) {
          const Vector3d dz = h * Vector3d::Unit(j);
          // both sides stay in the region (angular margin >> h)
          ASSERT_EQ(coneRegion(z + dz, mu), region);
          ASSERT_EQ(coneRegion(z - dz, mu), region);
          fd.col(j) = (projectOntoCone(z + dz, mu) - projectOntoCone(z - dz, mu)) / (2.0 * h);
        }
        EXPECT_LE((proj.jacobian - fd).cwiseAbs().maxCoeff(), 1e-8)
            << "mu " << mu << " region " << static_cast<int>(region) << "\n" << proj.jacobian
            << "\nfd\n" << fd;
      }
    }
  }
}

TEST(ConeProjection, JacobianStructure) {
  std::mt19937 rng(13);
  for (double mu : kMus) {
    EXPECT_EQ(projectOntoConeWithJacobian(randomPointIn(ConeRegion::Interior, mu, rng), mu).jacobian,
              Matrix3d::Identity());
    EXPECT_EQ(projectOntoConeWithJacobian(randomPointIn(ConeRegion::Polar, mu, rng), mu).jacobian,
              Matrix3d::Zero());
    for (int k = 0; k < 100; ++k) {
      const Vector3d z = randomPointIn(ConeRegion::Boundary, mu, rng);
      const Matrix3d D = projectOntoConeWithJacobian(z, mu).jacobian;
      EXPECT_LE((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-15);
      const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Matrix3d>(D).eigenvalues();
      EXPECT_NEAR(eig[0], 0.0, 1e-14);  // rank 2
      EXPECT_GT(eig[1], 1e-3);
      EXPECT_LT(eig[1], 1.0);           // k in (0, 1)
      EXPECT_NEAR(eig[2], 1.0, 1e-14);
      const double s = tangential(z);
      const Vector3d normal(z[0] / s, z[1] / s, -mu);  // outward normal of K: the null vector
      EXPECT_LE((D * normal).norm(), 1e-14);
      const Vector3d ray(mu * z[0] / s, mu * z[1] / s, 1.0);
      EXPECT_LE((D * ray - ray).norm(), 1e-14);
    }
  }
}

TEST(ConeProjection, ProductOfConesIsBlockwise) {
  std::mt19937 rng(14);
  const double mu = 0.7;
  Eigen::VectorXd z(12);
  const std::array<ConeRegion, 4> regions = {ConeRegion::Interior, ConeRegion::Boundary,
                                             ConeRegion::Polar, ConeRegion::Boundary};
  for (int i = 0; i < 4; ++i) z.segment<3>(3 * i) = randomPointIn(regions[i], mu, rng);
  Eigen::VectorXd p(12);
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(12, 12, 7.0);  // every entry must be written
  projectOntoConeProduct(z, Eigen::VectorXd::Constant(z.size() / 3, mu), p);
  coneProductProjectionJacobian(z, Eigen::VectorXd::Constant(z.size() / 3, mu), D);
  for (int i = 0; i < 4; ++i) {
    const ConeProjection single = projectOntoConeWithJacobian(z.segment<3>(3 * i), mu);
    EXPECT_EQ(Vector3d(p.segment<3>(3 * i)), single.point);
    for (int j = 0; j < 4; ++j) {
      const Matrix3d block = D.block<3, 3>(3 * i, 3 * j);
      EXPECT_EQ(block, i == j ? single.jacobian : Matrix3d::Zero());
    }
  }
  Eigen::VectorXd inPlace = z;  // p may alias z
  projectOntoConeProduct(inPlace, Eigen::VectorXd::Constant(inPlace.size() / 3, mu), inPlace);
  EXPECT_EQ(inPlace, p);
}

TEST(ConeProjection, EnforceInsideConeMakesTheFloatingPointTestPass) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
  const double eps = std::numeric_limits<double>::epsilon();
  int projectionsOutside = 0;
  for (double mu : kMus) {
    for (int k = 0; k < 20000; ++k) {
      const Vector3d z = std::pow(10.0, e(rng)) * Vector3d(u(rng), u(rng), u(rng));
      const Vector3d p = projectOntoCone(z, mu);
      Vector3d f = p;
      enforceInsideCone(f, mu);
      ASSERT_TRUE(insideCone(f, mu)) << f.transpose();
      EXPECT_LE((f - p).norm(), 64.0 * eps * p.norm());
      if (!insideCone(p, mu)) ++projectionsOutside;
      if (insideCone(p, mu)) {
        EXPECT_EQ(f, p);  // no-op when the test already passes
      }
    }
  }
  // The raw projection misses the test by rounding now and then: that is why this exists.
  EXPECT_GT(projectionsOutside, 0);
  Vector3d bad(std::nan(""), 1.0, 1.0);
  enforceInsideCone(bad, 0.7);
  EXPECT_EQ(bad, Vector3d::Zero());
  Vector3d infinite(1.0, 0.0, std::numeric_limits<double>::infinity());
  enforceInsideCone(infinite, 0.7);
  EXPECT_EQ(infinite, Vector3d::Zero());
  Vector3d far(0.5, -0.3, -2.0);  // far outside, in the polar cone of K_0.7
  enforceInsideCone(far, 0.7);
  EXPECT_EQ(far, Vector3d::Zero());
}

TEST(ConeProjection, DoesNotAllocate) {
  Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(24, -1.0, 2.0), p(24);
  Eigen::MatrixXd D(24, 24);
  const Eigen::VectorXd mu = Eigen::VectorXd::Constant(8, 0.7);
  testing::AllocationCounter counter;
  projectOntoConeProduct(z, mu, p);
  coneProductProjectionJacobian(z, mu, D);
  Vector3d f = p.head<3>();
  enforceInsideCone(f, 0.7);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace glissade
