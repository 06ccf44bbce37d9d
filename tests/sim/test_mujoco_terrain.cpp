// MuJoCo's ground (sim/mjcf.hpp) against glissade's Terrain (contact/terrain.hpp): a small sphere,
// the only geom of a free body, is placed at random points near the surface and MuJoCo's collision
// detection (mj_forward) gives the contact's distance, normal and friction, which must be Terrain's
// gap, normal and friction coefficient (frictionCoefficient over the scenario's mu) there.
//
// Planes and boxes (one yawed), and the boxes that tile a plane cut along friction patches, are
// exact in both: they agree to 1e-9 (gap, normal) and the friction is equal. Every geom gets a
// margin so that MuJoCo also reports contacts at positive gaps; the contact compared is the
// nearest one (Terrain's gap is the minimum over its primitives).
//
// Heightfields differ by construction: Terrain interpolates the samples with a C1 bicubic surface,
// MuJoCo collides with their triangulation (each triangle a prism). The height agrees within
// heightfieldMismatch(field) plus MuJoCo's float storage of the samples (2^-23 of the elevation
// range); the normals agree within the gradient error of the triangulation, which for linear
// interpolation on a cell of sides dx, dy is about max|h''| l: we allow 4 * mismatch / min(dx, dy)
// (mismatch = (1/2) max|h''| l^2 over the cell diagonal l, so this is twice the estimate). Points
// are chosen where MuJoCo's prism collision is well defined: the sphere lies over one triangle,
// more than 1.5 radii from the cell's edges and both diagonals (near them the sphere also touches
// the neighbouring prisms' walls and MuJoCo reports side contacts), and it penetrates (MuJoCo
// 2.2.2's heightfield collision is convex collision per prism; with a margin its distances are
// offset, so heightfields are compared without margin). MuJoCo's convex collision (MPR) is run to
// 1e-12 with up to 1000 iterations so that the comparison measures geometry, not its iteration.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "glissade/contact/terrain.hpp"
#include "glissade/sim/mjcf.hpp"
#include "glissade/sim/mujoco_model.hpp"

namespace glissade {
namespace {

constexpr double kRadius = 0.01;  // [m]
constexpr double kMargin = 0.05;  // [m], MuJoCo's detection distance for planes and boxes
constexpr double kMu = 0.8;       // the scenario's

// One free body carrying one contact sphere of kRadius at its origin.
Model ball() {
  ModelSpec spec;
  spec.name = "ball";
  BodySpec base;
  base.name = "ball";
  base.inertia = {0.1, Vec3::Zero(), Vec3::Constant(1e-5).asDiagonal()};
  spec.bodies = {base};
  spec.contacts = {{"ball", 0, Vec3::Zero(), kRadius}};
  spec.effortLimit = spec.velocityLimit = spec.positionLower = spec.positionUpper = Eigen::VectorXd(0);
  spec.qNominal = Eigen::VectorXd::Zero(7);
  spec.qNominal[6] = 1.0;
  return Model::build(std::move(spec));
}

struct MujocoContact {
  double gap = 0.0;
  Vec3 normal = Vec3::Zero();  // out of the ground
  double friction = 0.0;
};

// MuJoCo's ground of `terrain` with the sphere of ball(); `margin` on every geom.
class MujocoGround {
 public:
  MujocoGround(const Terrain& terrain, double margin) : model_(ball()), mujoco_(compile(terrain)) {
    mjModel* m = mujoco_.model();
    for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = margin;
    m->opt.mpr_tolerance = 1e-12;
    m->opt.mpr_iterations = 1000;
    ball_ = mj_name2id(m, mjOBJ_GEOM, "ball");
  }

  // The nearest contact of the sphere centred at `p`; false when MuJoCo finds none.
  bool contact(const Vec3& p, MujocoContact& out) {
    const mjModel* m = mujoco_.model();
    mjData* d = mujoco_.data();
    mj_resetData(m, d);
    for (int k = 0; k < 3; ++k) d->qpos[k] = p[k];
    d->qpos[3] = 1.0;  // MuJoCo's quaternion: w x y z
    mj_forward(m, d);
    const mjContact* nearest = nullptr;
    for (int i = 0; i < d->ncon; ++i)
      if (!nearest || d->contact[i].dist < nearest->dist) nearest = &d->contact[i];
    if (!nearest) return false;
    out.gap = nearest->dist;
    out.normal = Vec3(nearest->frame[0], nearest->frame[1], nearest->frame[2]);  // from geom1 to geom2
    if (nearest->geom1 == ball_) out.normal = -out.normal;
    out.friction = nearest->friction[0];
    return true;
  }

 private:
  MujocoModel compile(const Terrain& terrain) const {
    MjcfOptions options;
    options.friction = kMu;
    options.ground = terrain.geometry();
    return compileMjcf(model_, options, "terrain.xml");
  }

  Model model_;
  MujocoModel mujoco_;
  int ball_ = -1;
};

double coefficient(const GroundQuery& query) {
  ContactFrame frame;
  contactFrame(query, frame);
  return frictionCoefficient(frame.friction, kMu);
}

// A slope, a step of two boxes on it, a yawed box and a heightfield.
GroundGeometry slopeWithSteps() {
  GroundGeometry g;
  g.planes = {{Vec3::Zero(), Vec3(std::sin(0.15), 0.0, std::cos(0.15))}};
  g.boxes = {{Vec3(-1.0, 0.0, 0.1), Vec3(0.3, 0.4, 0.2), 0.0},
             {Vec3(-1.0, 0.0, 0.4), Vec3(0.15, 0.4, 0.1), 0.0},
             {Vec3(0.0, 1.0, 0.0), Vec3(0.25, 0.15, 0.2), 0.6}};
  GroundHeightfield f;
  f.origin = Eigen::Vector2d(1.5, -0.5);
  f.sizeX = 1.0;
  f.sizeY = 0.8;
  f.rows = 9;
  f.cols = 11;
  for (int r = 0; r < f.rows; ++r)
    for (int c = 0; c < f.cols; ++c) {
      const double x = f.origin.x() + c * f.sizeX / (f.cols - 1), y = f.origin.y() + r * f.sizeY / (f.rows - 1);
      f.heights.push_back(0.2 + 0.05 * std::sin(3.0 * x) * std::cos(2.0 * y));
    }
  f.base = -0.5;
  g.heightfields = {f};
  return g;
}

TEST(MujocoTerrain, PlanesAndBoxesAgreeExactly) {
  const Terrain terrain(slopeWithSteps());
  MujocoGround mujoco(terrain, kMargin);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> x(-2.0, 1.3), y(-1.0, 2.0), offset(-0.5 * kRadius, 0.8 * kMargin);
  int compared = 0;
  for (int trial = 0; trial < 4000 && compared < 1000; ++trial) {
    const double px = x(random), py = y(random);
    const Vec3 p(px, py, terrain.height(px, py) + kRadius + offset(random));
    GroundQuery query;
    terrain.query(p, kRadius, query);
    if (query.gap < -0.5 * kRadius || query.gap > 0.8 * kMargin) continue;
    MujocoContact contact;
    ASSERT_TRUE(mujoco.contact(p, contact)) << "no MuJoCo contact at " << p.transpose() << ", gap " << query.gap;
    ++compared;
    EXPECT_NEAR(contact.gap, query.gap, 1e-9) << "at " << p.transpose();
    EXPECT_LT((contact.normal - query.normal).norm(), 1e-9)
        << "at " << p.transpose() << ": MuJoCo " << contact.normal.transpose() << ", Terrain " << query.normal.transpose();
    EXPECT_EQ(contact.friction, coefficient(query)) << "at " << p.transpose();
  }
  EXPECT_GE(compared, 1000);
}

TEST(MujocoTerrain, HeightfieldAgreesWithinTheTriangulationMismatch) {
  const Terrain terrain(slopeWithSteps());
  const GroundHeightfield f = terrain.geometry().heightfields[0];  // geometry() returns a copy
  MujocoGround mujoco(terrain, 0.0);
  const double dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1), diagonal = std::hypot(dx, dy);
  const auto [low, high] = std::minmax_element(f.heights.begin(), f.heights.end());
  const double mismatch = heightfieldMismatch(f);
  const double normalTolerance = 4.0 * mismatch / std::min(dx, dy);
  const double gapTolerance = mismatch + std::ldexp(*high - *low, -23) + kRadius * normalTolerance + 1e-9;
  std::mt19937 random(12);
  std::uniform_real_distribution<double> x(f.origin.x(), f.origin.x() + f.sizeX), y(f.origin.y(), f.origin.y() + f.sizeY),
      depth(0.1 * kRadius, 0.6 * kRadius);
  int compared = 0;
  for (int trial = 0; trial < 20000 && compared < 500; ++trial) {
    const double px = x(random), py = y(random);
    // Cell coordinates: clear of the cell's edges and both diagonals by 1.5 radii.
    const double u = (px - f.origin.x()) / dx, v = (py - f.origin.y()) / dy;
    const double fu = u - std::floor(u), fv = v - std::floor(v);
    const double clearance = std::min({std::min(fu, 1.0 - fu) * dx, std::min(fv, 1.0 - fv) * dy,
                                       dx * dy * std::abs(fu - fv) / diagonal, dx * dy * std::abs(fu + fv - 1.0) / diagonal});
    if (clearance < 1.5 * kRadius) continue;
    const HeightfieldSample s = sampleHeightfield(f, px, py);
    const Vec3 p(px, py, s.height + kRadius * std::sqrt(1.0 + s.gradient.squaredNorm()) - depth(random));
    GroundQuery query;
    terrain.query(p, kRadius, query);
    MujocoContact contact;
    ASSERT_TRUE(mujoco.contact(p, contact)) << "no MuJoCo contact at " << p.transpose() << ", gap " << query.gap;
    ++compared;
    EXPECT_NEAR(contact.gap, query.gap, gapTolerance) << "at " << p.transpose();
    EXPECT_LT((contact.normal - query.normal).norm(), normalTolerance)
        << "at " << p.transpose() << ": MuJoCo " << contact.normal.transpose() << ", Terrain " << query.normal.transpose();
    EXPECT_EQ(contact.friction, coefficient(query)) << "at " << p.transpose();
  }
  EXPECT_GE(compared, 500);
}

TEST(MujocoTerrain, FrictionPatchesActOnlyInsideTheirRectangles) {
  GroundGeometry g;
  g.planes = {{Vec3(0.0, 0.0, 0.1), Vec3::UnitZ()}};
  g.patches = {{Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.5, 0.3), 0.3},
               {Eigen::Vector2d(0.2, 0.0), Eigen::Vector2d(1.0, 1.0), 1.1}};  // overlaps the first: it applies
  const Terrain terrain(g);
  MujocoGround mujoco(terrain, kMargin);
  std::mt19937 random(13);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), offset(-0.5 * kRadius, 0.8 * kMargin);
  // Within a sphere radius of a patch boundary the sphere touches two tiles (sim/mjcf.hpp): skipped.
  const auto nearBoundary = [&](double px, double py) {
    for (const FrictionPatch& patch : g.patches)
      for (int k = 0; k < 2; ++k)
        if (std::abs((k == 0 ? px : py) - patch.min[k]) < 1.5 * kRadius || std::abs((k == 0 ? px : py) - patch.max[k]) < 1.5 * kRadius)
          return true;
    return false;
  };
  int compared = 0;
  std::set<double> frictions;
  for (int trial = 0; trial < 2000 && compared < 1000; ++trial) {
    const double px = xy(random), py = xy(random);
    if (nearBoundary(px, py)) continue;
    const Vec3 p(px, py, 0.1 + kRadius + offset(random));
    GroundQuery query;
    terrain.query(p, kRadius, query);
    MujocoContact contact;
    ASSERT_TRUE(mujoco.contact(p, contact)) << "no MuJoCo contact at " << p.transpose();
    ++compared;
    EXPECT_NEAR(contact.gap, query.gap, 1e-9) << "at " << p.transpose();
    EXPECT_LT((contact.normal - query.normal).norm(), 1e-9) << "at " << p.transpose();
    EXPECT_EQ(contact.friction, coefficient(query)) << "at " << p.transpose();
    frictions.insert(contact.friction);
  }
  EXPECT_GE(compared, 1000);
  EXPECT_EQ(frictions, (std::set<double>{0.3, kMu, 1.1}));  // both patches and the scenario's mu were met
}

}  // namespace
}  // namespace glissade
