// The terrain ground (contact/terrain.hpp): gap, normal and their derivatives against central
// finite differences on every primitive (a slope, boxes on a face, an edge, a corner, inside, a
// yawed box, heightfield cells, near and across cell boundaries and at the border), the choice of
// the nearest primitive, heights, friction patches, and the validation of the geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "glissade/contact/terrain.hpp"
#include "glissade/numerics/finite_differences.hpp"

namespace glissade {
namespace {

constexpr double kRadius = 0.02;

GroundQuery queryAt(const Ground& g, const Vec3& p) {
  GroundQuery q;
  g.query(p, kRadius, q);
  return q;
}

// d gap / d p and d normal / d p of `g` at p against central differences (relative error).
void expectDerivatives(const Ground& g, const Vec3& p, const std::string& where, double tolerance = 1e-7) {
  const GroundQuery q = queryAt(g, p);
  auto gapAndNormal = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    const GroundQuery r = queryAt(g, x);
    y.resize(4);
    y << r.gap, r.normal;
  };
  const Eigen::MatrixXd fd = fd::centralDifference(gapAndNormal, Eigen::VectorXd(p), 1e-7);
  Eigen::MatrixXd exact(4, 3);
  exact.row(0) = q.gapGradient.transpose();
  exact.bottomRows(3) = q.normalJacobian;
  EXPECT_LT(fd::relativeError(exact, fd), tolerance) << where << "\nexact\n" << exact << "\nfd\n" << fd;
  EXPECT_NEAR(q.normal.norm(), 1.0, 1e-14) << where;
  if (q.constantNormal) {
    EXPECT_EQ(q.normalJacobian.cwiseAbs().maxCoeff(), 0.0) << where;
  }
}

GroundGeometry slope(double degrees) {
  const double a = degrees * M_PI / 180.0;
  GroundGeometry g;
  g.planes.push_back({Vec3(0.5, 0.0, 0.0), Vec3(-std::sin(a), 0.0, std::cos(a))});
  return g;
}

GroundHeightfield bumps(int rows, int cols) {
  GroundHeightfield f;
  f.origin << -0.5, -0.4;
  f.sizeX = 1.0;
  f.sizeY = 0.8;
  f.rows = rows;
  f.cols = cols;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) f.heights.push_back(0.04 * std::sin(1.3 * r + 0.7 * c) * std::cos(0.9 * c - 0.4 * r));
  f.base = -0.2;
  return f;
}

TEST(Terrain, SlopeIsThePlaneDistanceWithAConstantFrame) {
  const Terrain t(slope(20.0));
  const Vec3 n(-std::sin(20.0 * M_PI / 180.0), 0.0, std::cos(20.0 * M_PI / 180.0));
  for (const Vec3& p : {Vec3(0.7, 0.1, 0.2), Vec3(1.4, -0.3, 0.1), Vec3(0.0, 0.0, -0.05)}) {
    const GroundQuery q = queryAt(t, p);
    EXPECT_NEAR(q.gap, n.dot(p - Vec3(0.5, 0.0, 0.0)) - kRadius, 1e-15);
    EXPECT_LT((q.normal - n).norm(), 1e-15);
    EXPECT_TRUE(q.constantNormal);
    expectDerivatives(t, p, "slope");
  }
  EXPECT_NEAR(t.height(1.5, 2.0), std::tan(20.0 * M_PI / 180.0), 1e-14);
}

TEST(Terrain, BoxDistanceOnFacesEdgesCornersAndInside) {
  GroundGeometry g;
  g.boxes.push_back({Vec3(0.4, 0.0, 0.075), Vec3(0.2, 0.5, 0.075), 0.0});
  const Terrain t(g);
  struct Case {
    Vec3 p;
    double distance;
    Vec3 normal;
    bool constant;
    const char* name;
  };
  const double s = std::sqrt(0.5);
  for (const Case& c : {Case{Vec3(0.45, 0.1, 0.25), 0.1, Vec3::UnitZ(), true, "top face"},
                        Case{Vec3(0.1, 0.2, 0.1), 0.1, -Vec3::UnitX(), true, "riser"},
                        Case{Vec3(0.15, 0.1, 0.2), 0.05 / s, Vec3(-s, 0.0, s), false, "front top edge"},
                        Case{Vec3(0.1, -0.6, 0.25), std::sqrt(0.01 + 0.01 + 0.01), Vec3(-1, -1, 1).normalized(), false,
                             "corner"},
                        Case{Vec3(0.4, 0.1, 0.14), -0.01, Vec3::UnitZ(), true, "inside below the top"},
                        Case{Vec3(0.21, 0.1, 0.07), -0.01, -Vec3::UnitX(), true, "inside behind the riser"}}) {
    const GroundQuery q = queryAt(t, c.p);
    EXPECT_NEAR(q.gap, c.distance - kRadius, 1e-14) << c.name;
    EXPECT_LT((q.normal - c.normal).norm(), 1e-14) << c.name;
    EXPECT_EQ(q.constantNormal, c.constant) << c.name;
    expectDerivatives(t, c.p, c.name);
  }
  EXPECT_NEAR(t.height(0.4, 0.2), 0.15, 1e-15);
}

TEST(Terrain, YawedBoxRotatesItsDistance) {
  GroundGeometry g;
  const double yaw = 0.6;
  g.boxes.push_back({Vec3(1.0, 2.0, 0.1), Vec3(0.3, 0.1, 0.1), yaw});
  const Terrain t(g);
  const Vec3 along(std::cos(yaw), std::sin(yaw), 0.0), across(-std::sin(yaw), std::cos(yaw), 0.0);
  // Beside the long face, then off an end's vertical edge, then on top near the yawed edge.
  const Vec3 side = Vec3(1.0, 2.0, 0.1) + 0.25 * across;
  EXPECT_NEAR(queryAt(t, side).gap, 0.15 - kRadius, 1e-14);
  EXPECT_LT((queryAt(t, side).normal - across).norm(), 1e-14);
  expectDerivatives(t, side, "yawed face");
  const Vec3 end = Vec3(1.0, 2.0, 0.1) + 0.35 * along + 0.13 * across;
  EXPECT_NEAR(queryAt(t, end).gap, std::hypot(0.05, 0.03) - kRadius, 1e-14);
  EXPECT_FALSE(queryAt(t, end).constantNormal);
  expectDerivatives(t, end, "yawed vertical edge");
  const Vec3 top = Vec3(1.0, 2.0, 0.23) + 0.12 * across;
  expectDerivatives(t, top, "yawed top edge");
  EXPECT_EQ(t.height(1.0 + 0.29 * along.x(), 2.0 + 0.29 * along.y()), 0.2);
  EXPECT_EQ(t.height(1.0 + 0.31 * along.x(), 2.0 + 0.31 * along.y()), 0.0);  // beside it: its lowest point
}

// Stairs on a floor: the nearest primitive decides the gap, normal and friction.
TEST(Terrain, NearestPrimitiveOfAUnion) {
  GroundGeometry g;
  g.planes.push_back({Vec3::Zero(), Vec3::UnitZ()});
  for (int k = 0; k < 3; ++k) g.boxes.push_back({Vec3(0.5 + 0.25 * k + 0.5, 0.0, 0.05 * (k + 1)), Vec3(0.5, 1.0, 0.05 * (k + 1)), 0.0});
  const Terrain t(g);
  EXPECT_NEAR(queryAt(t, Vec3(0.2, 0.0, 0.1)).gap, 0.1 - kRadius, 1e-15);          // floor
  EXPECT_NEAR(queryAt(t, Vec3(0.6, 0.0, 0.14)).gap, 0.04 - kRadius, 1e-15);        // first tread
  EXPECT_NEAR(queryAt(t, Vec3(0.8, 0.0, 0.25)).gap, 0.05 - kRadius, 1e-15);        // second tread
  EXPECT_NEAR(queryAt(t, Vec3(0.97, 0.0, 0.25)).gap, 0.03 - kRadius, 1e-15);       // beside the third riser
  EXPECT_LT((queryAt(t, Vec3(0.97, 0.0, 0.25)).normal + Vec3::UnitX()).norm(), 1e-15);
  EXPECT_EQ(t.height(0.3, 0.0), 0.0);
  EXPECT_NEAR(t.height(0.6, 0.0), 0.1, 1e-15);
  EXPECT_NEAR(t.height(0.8, 0.0), 0.2, 1e-15);
  EXPECT_NEAR(t.height(1.2, 0.0), 0.3, 1e-15);
  expectDerivatives(t, Vec3(0.45, 0.1, 0.13), "floor to tread edge");
}

TEST(Terrain, HeightfieldPassesThroughItsSamplesWithAContinuousGradient) {
  const GroundHeightfield f = bumps(9, 11);
  const double dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1);
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c)
      EXPECT_NEAR(sampleHeightfield(f, f.origin.x() + c * dx, f.origin.y() + r * dy).height, f.heights[r * f.cols + c], 1e-15);
  // Across every interior cell boundary, the height and gradient match from both sides.
  const double e = 1e-9;
  for (int c = 1; c + 1 < f.cols; ++c) {
    const double x = f.origin.x() + c * dx, y = f.origin.y() + 0.37 * f.sizeY;
    const HeightfieldSample left = sampleHeightfield(f, x - e, y), right = sampleHeightfield(f, x + e, y);
    EXPECT_NEAR(left.height, right.height, 1e-9);
    EXPECT_LT((left.gradient - right.gradient).norm(), 1e-7) << "column boundary " << c;
  }
  for (int r = 1; r + 1 < f.rows; ++r) {
    const double x = f.origin.x() + 0.61 * f.sizeX, y = f.origin.y() + r * dy;
    const HeightfieldSample below = sampleHeightfield(f, x, y - e), above = sampleHeightfield(f, x, y + e);
    EXPECT_NEAR(below.height, above.height, 1e-9);
    EXPECT_LT((below.gradient - above.gradient).norm(), 1e-7) << "row boundary " << r;
  }
  // Gradient and Hessian of the interpolant against differences, inside cells.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(f.origin.x(), f.origin.x() + f.sizeX), uy(f.origin.y(), f.origin.y() + f.sizeY);
  for (int trial = 0; trial < 40; ++trial) {
    const double x = ux(rng), y = uy(rng);
    auto heightAndGradient = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) {
      const HeightfieldSample h = sampleHeightfield(f, p[0], p[1]);
      out.resize(3);
      out << h.height, h.gradient;
    };
    const Eigen::MatrixXd fd = fd::centralDifference(heightAndGradient, Eigen::Vector2d(x, y), 1e-7);
    const HeightfieldSample h = sampleHeightfield(f, x, y);
    Eigen::MatrixXd exact(3, 2);
    exact.row(0) = h.gradient.transpose();
    exact.bottomRows(2) = h.hessian;
    EXPECT_LT(fd::relativeError(exact, fd), 1e-6) << x << " " << y;
  }
}

TEST(Terrain, HeightfieldOfAPlaneIsThatPlane) {
  GroundHeightfield f = bumps(5, 6);
  const double dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1);
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) f.heights[r * f.cols + c] = 0.1 + 0.2 * (c * dx) - 0.1 * (r * dy);
  GroundGeometry g;
  g.heightfields.push_back(f);
  const Terrain t(g);
  const Vec3 n = Vec3(-0.2, 0.1, 1.0).normalized();
  const Vec3 onPlane(f.origin.x(), f.origin.y(), 0.1);
  for (const Vec3& p : {Vec3(0.013, 0.2, 0.3), Vec3(-0.49, -0.39, 0.0), Vec3(0.3, 0.1, 0.17)}) {
    const GroundQuery q = queryAt(t, p);
    EXPECT_NEAR(q.gap, n.dot(p - onPlane) - kRadius, 1e-14);
    EXPECT_LT((q.normal - n).norm(), 1e-14);
    EXPECT_LT(q.normalJacobian.cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_LT(heightfieldMismatch(f), 1e-12);
}

TEST(Terrain, HeightfieldDerivativesInCellsNearBoundariesAndAtTheBorder) {
  GroundGeometry g;
  g.heightfields.push_back(bumps(9, 11));
  const Terrain t(g);
  const GroundHeightfield& f = g.heightfields[0];
  const double dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {  // anywhere, 5 cm above and below the surface
    const double x = f.origin.x() + 0.02 + 0.96 * f.sizeX * u(rng), y = f.origin.y() + 0.02 + 0.96 * f.sizeY * u(rng);
    const double z = sampleHeightfield(f, x, y).height + 0.1 * (u(rng) - 0.5);
    expectDerivatives(t, Vec3(x, y, z), "heightfield cell", 1e-6);
  }
  // 1e-5 m from a column boundary on either side (the difference step stays inside the cell),
  // and in a border cell next to the rectangle's edge.
  const double xb = f.origin.x() + 4 * dx, yb = f.origin.y() + 3.3 * dy;
  const double zb = sampleHeightfield(f, xb, yb).height + 0.01;
  expectDerivatives(t, Vec3(xb - 1e-5, yb, zb), "left of a cell boundary", 1e-6);
  expectDerivatives(t, Vec3(xb + 1e-5, yb, zb), "right of a cell boundary", 1e-6);
  const double xe = f.origin.x() + 1e-4, ye = f.origin.y() + 0.5 * dy;
  expectDerivatives(t, Vec3(xe, ye, sampleHeightfield(f, xe, ye).height - 0.005), "border cell", 1e-6);
  // The gap to the surface is its distance to first order: on the surface it is zero and its
  // gradient is the normal.
  const double x0 = 0.11, y0 = -0.07;
  const GroundQuery on = queryAt(t, Vec3(x0, y0, sampleHeightfield(f, x0, y0).height));
  EXPECT_NEAR(on.gap, -kRadius, 1e-15);
  EXPECT_LT((on.gapGradient - on.normal).norm(), 1e-15);
  // Beside the rectangle a heightfield alone is no ground.
  const GroundQuery away = queryAt(t, Vec3(f.origin.x() - 0.1, 0.0, 0.0));
  EXPECT_EQ(away.gap, kNoGroundGap - kRadius);
  EXPECT_EQ(t.height(f.origin.x() - 0.1, 0.0), f.base);
}

TEST(Terrain, MismatchBoundsTheTriangulatedSurface) {
  const GroundHeightfield f = bumps(9, 11);
  const double bound = heightfieldMismatch(f), dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1);
  EXPECT_GT(bound, 0.0);
  // Linear interpolation on either triangle of a cell is within the bound of the interpolant.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int c = static_cast<int>(u(rng) * (f.cols - 1)), r = static_cast<int>(u(rng) * (f.rows - 1));
    const double a = u(rng), b = u(rng);
    auto z = [&](int rr, int cc) { return f.heights[rr * f.cols + cc]; };
    // Split along the diagonal from (c, r) to (c + 1, r + 1).
    const double linear = a >= b ? z(r, c) + a * (z(r, c + 1) - z(r, c)) + b * (z(r + 1, c + 1) - z(r, c + 1))
                                 : z(r, c) + b * (z(r + 1, c) - z(r, c)) + a * (z(r + 1, c + 1) - z(r + 1, c));
    worst = std::max(worst, std::abs(sampleHeightfield(f, f.origin.x() + (c + a) * dx, f.origin.y() + (r + b) * dy).height - linear));
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.1 * bound) << "bound " << bound;  // and the bound is not vacuous
}

TEST(Terrain, FrictionPatchesLaterOnTopBoundaryIncluded) {
  GroundGeometry g;
  g.planes.push_back({Vec3::Zero(), Vec3::UnitZ()});
  g.patches.push_back({Eigen::Vector2d(0.5, -1.0), Eigen::Vector2d(0.9, 1.0), 0.1});
  g.patches.push_back({Eigen::Vector2d(0.8, 0.0), Eigen::Vector2d(1.2, 0.5), 0.3});
  const Terrain t(g);
  EXPECT_EQ(queryAt(t, Vec3(0.2, 0.0, 0.0)).friction, 0.0);
  EXPECT_EQ(queryAt(t, Vec3(0.6, 0.0, 0.0)).friction, 0.1);
  EXPECT_EQ(queryAt(t, Vec3(0.5, -1.0, 0.0)).friction, 0.1);
  EXPECT_EQ(queryAt(t, Vec3(0.85, 0.2, 0.0)).friction, 0.3);
  EXPECT_EQ(queryAt(t, Vec3(0.85, -0.2, 0.0)).friction, 0.1);
  EXPECT_EQ(queryAt(t, Vec3(1.21, 0.2, 0.0)).friction, 0.0);
  ContactFrame frame;
  contactFrame(queryAt(t, Vec3(0.6, 0.0, 0.0)), frame);
  EXPECT_EQ(frictionCoefficient(frame.friction, 0.7), 0.1);
  contactFrame(queryAt(t, Vec3(0.2, 0.0, 0.0)), frame);
  EXPECT_EQ(frictionCoefficient(frame.friction, 0.7), 0.7);
}

TEST(Terrain, GeometryRoundTripsAndBadGeometryIsNamed) {
  GroundGeometry g = slope(10.0);
  g.boxes.push_back({Vec3(1, 0, 0.1), Vec3(0.2, 0.2, 0.1), 0.3});
  g.heightfields.push_back(bumps(3, 4));
  g.patches.push_back({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), 0.2});
  const GroundGeometry back = Terrain(g).geometry();
  ASSERT_EQ(back.boxes.size(), 1u);
  EXPECT_EQ(back.boxes[0].yaw, 0.3);
  EXPECT_EQ(back.heightfields[0].heights, g.heightfields[0].heights);
  EXPECT_EQ(back.patches[0].mu, 0.2);
  auto message = [](const GroundGeometry& bad) {
    try {
      Terrain t(bad);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(GroundGeometry{}).find("at least one plane, box or heightfield"), std::string::npos);
  GroundGeometry bad = g;
  bad.planes[0].normal = Vec3(0, 0, 2);
  EXPECT_NE(message(bad).find("planes[0].normal"), std::string::npos);
  bad = g;
  bad.boxes[0].halfExtents.y() = 0.0;
  EXPECT_NE(message(bad).find("boxes[0].half_extents"), std::string::npos);
  bad = g;
  bad.heightfields[0].heights.pop_back();
  EXPECT_NE(message(bad).find("heightfields[0].heights"), std::string::npos);
  bad = g;
  bad.heightfields[0].heights[5] = std::nan("");
  EXPECT_NE(message(bad).find("heightfields[0].heights[5]"), std::string::npos);
  bad = g;
  bad.heightfields[0].base = 0.0;
  EXPECT_NE(message(bad).find("heightfields[0].base"), std::string::npos);
  bad = g;
  bad.patches[0].mu = 0.0;
  EXPECT_NE(message(bad).find("patches[0].mu"), std::string::npos);
  bad = g;
  bad.patches[0].max.x() = -1.0;
  EXPECT_NE(message(bad).find("patches[0]"), std::string::npos);
}

}  // namespace
}  // namespace glissade
