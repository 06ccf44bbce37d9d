// MJCF generation: the document loads in MuJoCo and describes the same robot (structure, order,
// inertias, joints, feet, actuators), and the physics options land where they should.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "dynamics_fixture.hpp"
#include "glissade/contact/flat_ground.hpp"
#include "glissade/sim/mjcf.hpp"
#include "glissade/sim/mujoco_model.hpp"

namespace glissade {
namespace {

constexpr int kRandomTrees = 24;

std::vector<testing::TestRobot>& robots() {
  static std::vector<testing::TestRobot> r = testing::testRobots(kRandomTrees, 7);
  return r;
}

Vec3 vec3(const mjtNum* p) { return Vec3(p[0], p[1], p[2]); }
Mat3 rotation(const mjtNum* wxyz) { return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).toRotationMatrix(); }

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// A base with two revolute children at x = +-0.1 m; feet as given.
Model handMadeModel(const std::vector<ContactPoint>& feet, const std::string& baseName = "base") {
  ModelSpec spec;
  spec.name = "hand made";
  BodySpec base;
  base.name = baseName;
  base.inertia = {2.0, Vec3(0.01, 0.0, 0.0), Vec3(0.02, 0.03, 0.04).asDiagonal()};
  spec.bodies = {base};
  for (double side : {1.0, -1.0}) {
    BodySpec link;
    link.name = side > 0 ? "left" : "right";
    link.parent = 0;
    link.jointName = link.name + "_hinge";
    link.placement.p = Vec3(0.1 * side, 0.0, 0.0);
    link.inertia = {0.5, Vec3(0.0, 0.0, -0.1), Vec3(0.002, 0.002, 0.001).asDiagonal()};
    spec.bodies.push_back(link);
  }
  spec.contacts = feet;
  spec.effortLimit = spec.velocityLimit = spec.positionUpper = Eigen::VectorXd::Ones(2);
  spec.positionLower = -Eigen::VectorXd::Ones(2);
  spec.qNominal = Eigen::VectorXd::Zero(9);
  spec.qNominal[6] = 1.0;
  return Model::build(std::move(spec));
}

class MjcfRobot : public ::testing::TestWithParam<int> {};

TEST_P(MjcfRobot, LoadsWithTheSameTreeOrderAndInertias) {
  const auto& [label, model] = robots()[GetParam()];
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model));
  const mjModel* m = mujoco.model();
  ASSERT_EQ(m->nq, model.nq()) << label;
  ASSERT_EQ(m->nv, model.nv()) << label;
  ASSERT_EQ(m->nu, model.nu()) << label;
  ASSERT_EQ(m->nbody, model.nbodies() + 1) << label;
  ASSERT_EQ(m->njnt, model.nbodies()) << label;
  for (int i = 0; i < model.nbodies(); ++i) {
    const BodySpec& b = model.body(i);
    const int id = i + 1;  // MuJoCo body 0 is the world
    EXPECT_EQ(mj_id2name(m, mjOBJ_BODY, id), b.name) << label;
    EXPECT_EQ(m->body_parentid[id], b.parent + 1) << label << " body " << i;
    // Inertia: MuJoCo stores principal moments and the principal frame; rebuild the matrix.
    EXPECT_EQ(m->body_mass[id], b.inertia.mass) << label << " body " << i;
    EXPECT_LT((vec3(m->body_ipos + 3 * id) - b.inertia.com).cwiseAbs().maxCoeff(), 1e-15) << label << " body " << i;
    const Mat3 R = rotation(m->body_iquat + 4 * id);
    const Mat3 I = R * vec3(m->body_inertia + 3 * id).asDiagonal() * R.transpose();
    EXPECT_LT(relative(I, b.inertia.inertiaCom), 1e-13) << label << " body " << i << "\n" << I << "\n\n"
                                                        << b.inertia.inertiaCom;
    // The joint of body i is MuJoCo joint i (free joint for the base), at the body origin.
    EXPECT_EQ(m->jnt_bodyid[i], id) << label;
    if (i == 0) {
      EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
      EXPECT_EQ(vec3(m->body_pos + 3), Vec3::Zero()) << label;
      continue;
    }
    EXPECT_EQ(mj_id2name(m, mjOBJ_JOINT, i), b.jointName) << label;
    EXPECT_EQ(m->jnt_type[i], b.jointType == JointType::Revolute ? mjJNT_HINGE : mjJNT_SLIDE) << label;
    EXPECT_EQ(m->jnt_qposadr[i], 6 + i) << label;
    EXPECT_EQ(m->jnt_dofadr[i], Model::velocityIndex(i)) << label;
    EXPECT_EQ(m->jnt_limited[i], 0) << label;
    EXPECT_EQ(vec3(m->jnt_pos + 3 * i), Vec3::Zero()) << label;
    EXPECT_LT((vec3(m->jnt_axis + 3 * i) - b.axis).cwiseAbs().maxCoeff(), 1e-15) << label;
    EXPECT_EQ(m->dof_armature[Model::velocityIndex(i)], 0.0) << label;
    EXPECT_EQ(m->dof_damping[Model::velocityIndex(i)], 0.0) << label;
    EXPECT_LT((vec3(m->body_pos + 3 * id) - b.placement.p).cwiseAbs().maxCoeff(), 1e-15) << label;
    EXPECT_LT((rotation(m->body_quat + 4 * id) - b.placement.R).cwiseAbs().maxCoeff(), 1e-15) << label;
  }
  // Actuator k drives joint k with gear 1 and no limits: MuJoCo's ctrl is our u.
  for (int k = 0; k < model.nu(); ++k) {
    EXPECT_EQ(m->actuator_trntype[k], mjTRN_JOINT) << label;
    EXPECT_EQ(m->actuator_trnid[2 * k], k + 1) << label;
    EXPECT_EQ(m->actuator_gear[6 * k], 1.0) << label;
    EXPECT_EQ(m->actuator_ctrllimited[k], 0) << label;
    EXPECT_EQ(m->actuator_forcelimited[k], 0) << label;
  }
  // Feet: a site and a colliding sphere each; nothing else has geometry.
  ASSERT_EQ(m->nsite, model.ncontacts()) << label;
  ASSERT_EQ(m->ngeom, model.ncontacts()) << label;
  for (const ContactPoint& foot : model.contacts()) {
    const int site = mj_name2id(m, mjOBJ_SITE, foot.name.c_str());
    const int geom = mj_name2id(m, mjOBJ_GEOM, foot.name.c_str());
    ASSERT_GE(site, 0) << label;
    ASSERT_GE(geom, 0) << label;
    EXPECT_EQ(m->site_bodyid[site], foot.body + 1) << label;
    EXPECT_EQ(m->geom_bodyid[geom], foot.body + 1) << label;
    EXPECT_LT((vec3(m->site_pos + 3 * site) - foot.offset).cwiseAbs().maxCoeff(), 1e-15) << label;
    EXPECT_LT((vec3(m->geom_pos + 3 * geom) - foot.offset).cwiseAbs().maxCoeff(), 1e-15) << label;
    EXPECT_EQ(m->geom_type[geom], mjGEOM_SPHERE) << label;
    EXPECT_EQ(m->geom_size[3 * geom], foot.radius) << label;
    EXPECT_EQ(m->geom_contype[geom], 1) << label;
    EXPECT_EQ(m->geom_conaffinity[geom], 0) << label;
  }
  EXPECT_EQ(vec3(m->opt.gravity), model.gravity()) << label;
}

INSTANTIATE_TEST_SUITE_P(Robots, MjcfRobot, ::testing::Range(0, kRandomTrees + 2));

TEST(Mjcf, AppliesThePhysicsOptions) {
  const Model model = handMadeModel({{"foot", 1, Vec3(0.0, 0.0, -0.2), 0.03}});
  MjcfOptions options;
  options.timestep = 0.0025;
  options.friction = 0.8;
  options.ground = FlatGround(-0.25).geometry();
  options.ellipticCones = true;
  options.contact = {0.004, 0.9, 0.95, 0.98, 0.002, 0.4, 3.0};
  options.solverIterations = 37;
  options.solverTolerance = 1e-11;
  options.noslipIterations = 5;
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model, options));
  const mjModel* m = mujoco.model();
  EXPECT_EQ(m->opt.timestep, 0.0025);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(m->opt.iterations, 37);
  EXPECT_EQ(m->opt.tolerance, 1e-11);
  EXPECT_EQ(m->opt.noslip_iterations, 5);
  ASSERT_EQ(m->ngeom, 2);
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  EXPECT_EQ(m->geom_type[ground], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_bodyid[ground], 0);
  EXPECT_EQ(m->geom_pos[3 * ground + 2], -0.25);
  EXPECT_EQ(m->geom_contype[ground], 0);
  EXPECT_EQ(m->geom_conaffinity[ground], 1);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_condim[g], 3);
    EXPECT_EQ(m->geom_friction[3 * g], 0.8);
    EXPECT_EQ(m->geom_solref[mjNREF * g], 0.004);
    EXPECT_EQ(m->geom_solref[mjNREF * g + 1], 0.9);
    const double solimp[] = {0.95, 0.98, 0.002, 0.4, 3.0};
    for (int k = 0; k < mjNIMP; ++k) EXPECT_EQ(m->geom_solimp[mjNIMP * g + k], solimp[k]);
  }
  options.ellipticCones = false;
  EXPECT_EQ(MujocoModel::fromXml(toMjcf(model, options)).model()->opt.cone, mjCONE_PYRAMIDAL);
}

// Every plane of the ground's geometry becomes a plane geom through its point with its normal as
// z axis (the ground interface's geometry, contact/ground.hpp).
TEST(Mjcf, WritesEveryGroundPlane) {
  const Model model = handMadeModel({{"foot", 1, Vec3(0.0, 0.0, -0.2), 0.03}});
  MjcfOptions options;
  const Vec3 tilted = Vec3(std::sin(0.3), 0.0, std::cos(0.3));
  options.ground.planes = {{Vec3(0.0, 0.0, -0.1), Vec3::UnitZ()}, {Vec3(1.0, 2.0, 0.5), tilted}};
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model, options));
  mj_forward(mujoco.model(), mujoco.data());
  const char* names[] = {"ground", "ground_1"};
  for (int i = 0; i < 2; ++i) {
    const int g = mj_name2id(mujoco.model(), mjOBJ_GEOM, names[i]);
    ASSERT_GE(g, 0) << names[i];
    EXPECT_EQ(mujoco.model()->geom_type[g], mjGEOM_PLANE);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(mujoco.data()->geom_xmat + 9 * g);
    const Eigen::Map<const Vec3> p(mujoco.data()->geom_xpos + 3 * g);
    EXPECT_LT((R.col(2) - options.ground.planes[i].normal).norm(), 1e-12) << names[i];
    EXPECT_LT((p - options.ground.planes[i].point).norm(), 1e-15) << names[i];
  }
}

// Boxes become box geoms (half extents, yaw about z) and heightfields hfield geoms whose samples,
// written by compileMjcf, reproduce the heights: row r at y = origin.y + r sizeY / (rows - 1).
TEST(Mjcf, WritesBoxesAndHeightfields) {
  const Model model = handMadeModel({{"foot", 1, Vec3(0.0, 0.0, -0.2), 0.03}});
  MjcfOptions options;
  options.ground.boxes = {{Vec3(1.0, 2.0, 0.1), Vec3(0.3, 0.2, 0.1), 0.4}};
  GroundHeightfield field;
  field.origin = Eigen::Vector2d(-1.0, 0.5);
  field.sizeX = 2.0;
  field.sizeY = 1.0;
  field.rows = 2;
  field.cols = 3;
  field.heights = {0.0, 0.1, 0.2, 0.3, 0.4, 0.6};
  field.base = -0.5;
  options.ground.heightfields = {field};
  MujocoModel mujoco = compileMjcf(model, options);
  const mjModel* m = mujoco.model();
  mj_forward(m, mujoco.data());
  const int box = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(box, 0);
  EXPECT_EQ(m->geom_type[box], mjGEOM_BOX);
  EXPECT_EQ(vec3(m->geom_size + 3 * box), Vec3(0.3, 0.2, 0.1));
  EXPECT_EQ(vec3(m->geom_pos + 3 * box), Vec3(1.0, 2.0, 0.1));
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(mujoco.data()->geom_xmat + 9 * box);
  EXPECT_LT((R - Eigen::AngleAxisd(0.4, Vec3::UnitZ()).toRotationMatrix()).norm(), 1e-15);
  EXPECT_EQ(m->geom_friction[3 * box], options.friction);
  EXPECT_EQ(m->geom_priority[box], 0);

  const int hf = mj_name2id(m, mjOBJ_GEOM, "ground_1");
  ASSERT_GE(hf, 0);
  ASSERT_EQ(m->nhfield, 1);
  EXPECT_EQ(m->geom_type[hf], mjGEOM_HFIELD);
  EXPECT_EQ(m->geom_dataid[hf], 0);
  EXPECT_EQ(m->hfield_nrow[0], 2);
  EXPECT_EQ(m->hfield_ncol[0], 3);
  EXPECT_EQ(vec3(m->geom_pos + 3 * hf), Vec3(0.0, 1.0, 0.0));
  const double* size = m->hfield_size;  // radius x, radius y, elevation, base depth
  EXPECT_EQ(size[0], 1.0);
  EXPECT_EQ(size[1], 0.5);
  EXPECT_EQ(size[2], 0.6);
  EXPECT_EQ(size[3], 0.5);
  for (int i = 0; i < 6; ++i)  // height = pos z + sample * elevation, to float precision
    EXPECT_NEAR(m->geom_pos[3 * hf + 2] + m->hfield_data[i] * size[2], field.heights[i], 1e-7) << i;
  // The document alone has flat hfields (MuJoCo 2.2.2's MJCF cannot carry the data).
  EXPECT_EQ(MujocoModel::fromXml(toMjcf(model, options)).model()->hfield_data[5], 0.0f);
}

// With friction patches, a horizontal plane becomes box tiles cut along the patch boundaries (its
// top face in the plane, reaching kGroundTileReach beyond the patches), a box overlapping a patch
// is cut the same way, each piece carrying the mu at its centre and priority 1 where that differs
// from the feet's.
TEST(Mjcf, CutsPlanesAndBoxesAlongFrictionPatches) {
  const Model model = handMadeModel({{"foot", 1, Vec3(0.0, 0.0, -0.2), 0.03}});
  MjcfOptions options;
  options.friction = 0.8;
  options.ground.planes = {{Vec3(0.0, 0.0, 0.1), Vec3::UnitZ()}};
  options.ground.boxes = {{Vec3(5.0, 0.0, 0.3), Vec3(1.0, 1.0, 0.2), 0.0},   // crossed by the patch's x = 5 boundary
                          {Vec3(-5.0, 0.0, 0.3), Vec3(0.5, 0.5, 0.2), 0.7}};  // away from the patch: whole, yawed
  options.ground.patches = {{Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(5.0, 2.0), 0.2}};
  MujocoModel mujoco = compileMjcf(model, options);
  const mjModel* m = mujoco.model();
  // Plane: 3 x 3 tiles; box 1: 2 pieces; box 2: 1; the foot.
  ASSERT_EQ(m->ngeom, 9 + 2 + 1 + 1);
  double area = 0.0;
  for (int i = 0; i < 9; ++i) {
    const int g = mj_name2id(m, mjOBJ_GEOM, i == 0 ? "ground" : ("ground_" + std::to_string(i)).c_str());
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    const Vec3 centre = vec3(m->geom_pos + 3 * g), half = vec3(m->geom_size + 3 * g);
    EXPECT_NEAR(centre.z() + half.z(), 0.1, 1e-14);
    EXPECT_EQ(2 * half.z(), kGroundTileReach);
    area += 4 * half.x() * half.y();
    const bool inside = centre.x() > 0.0 && centre.x() < 5.0 && std::abs(centre.y()) < 2.0;
    EXPECT_EQ(m->geom_friction[3 * g], inside ? 0.2 : 0.8) << i;
    EXPECT_EQ(m->geom_priority[g], inside ? 1 : 0) << i;
  }
  EXPECT_NEAR(area, (5.0 + 2 * kGroundTileReach) * (4.0 + 2 * kGroundTileReach), 1e-9);
  const int left = mj_name2id(m, mjOBJ_GEOM, "ground_9"), right = mj_name2id(m, mjOBJ_GEOM, "ground_10");
  EXPECT_LT((vec3(m->geom_pos + 3 * left) - Vec3(4.5, 0.0, 0.3)).norm(), 1e-15);
  EXPECT_LT((vec3(m->geom_size + 3 * left) - Vec3(0.5, 1.0, 0.2)).norm(), 1e-15);
  EXPECT_EQ(m->geom_friction[3 * left], 0.2);
  EXPECT_LT((vec3(m->geom_pos + 3 * right) - Vec3(5.5, 0.0, 0.3)).norm(), 1e-15);
  EXPECT_EQ(m->geom_friction[3 * right], 0.8);
  const int whole = mj_name2id(m, mjOBJ_GEOM, "ground_11");
  EXPECT_EQ(vec3(m->geom_size + 3 * whole), Vec3(0.5, 0.5, 0.2));
  EXPECT_EQ(m->geom_friction[3 * whole], 0.8);
  EXPECT_EQ(m->geom_priority[whole], 0);
}

// What MuJoCo's per-geom friction cannot represent is rejected, naming the primitive (toMjcf throws
// what mujocoGroundProblem says).
TEST(Mjcf, RejectsPatchesOnWhatCannotBeCut) {
  const Model model = handMadeModel({});
  const auto rejects = [&](const GroundGeometry& ground, const std::string& what) {
    EXPECT_NE(mujocoGroundProblem(ground).find(what), std::string::npos) << mujocoGroundProblem(ground);
    MjcfOptions options;
    options.ground = ground;
    try {
      toMjcf(model, options);
      ADD_FAILURE() << "expected std::invalid_argument naming " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const FrictionPatch patch{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0), 0.3};
  GroundGeometry slope;
  slope.planes = {{Vec3::Zero(), Vec3(std::sin(0.1), 0.0, std::cos(0.1))}};
  slope.patches = {patch};
  rejects(slope, "ground.planes[0] is not horizontal");
  GroundGeometry yawed;
  yawed.boxes = {{Vec3(1.0, 1.0, 0.0), Vec3::Constant(0.2), 0.3}};
  yawed.patches = {patch};
  rejects(yawed, "ground.boxes[0] is yawed and overlaps a friction patch");
  GroundGeometry field;
  field.heightfields = {GroundHeightfield{Eigen::Vector2d(0.5, 0.5), 1.0, 1.0, 2, 2, {0.0, 0.0, 0.0, 0.1}, -1.0}};
  field.patches = {patch};
  rejects(field, "ground.heightfields[0] overlaps a friction patch");
  field.heightfields[0].origin = Eigen::Vector2d(1.0, 0.0);  // beside the patch (they share an edge): accepted
  EXPECT_EQ(mujocoGroundProblem(field), "");
  MjcfOptions options;
  options.ground = field;
  EXPECT_NO_THROW(toMjcf(model, options));
}

TEST(Mjcf, FeetTouchTheGroundButNotEachOther) {
  // Two coincident feet on sibling links, both 1 cm into the ground: two contacts, each with the
  // ground (MuJoCo never collides geoms of one body, nor of a parent and child, so siblings).
  const Model model = handMadeModel({{"a", 1, Vec3(-0.1, 0.0, 0.0), 0.05}, {"b", 2, Vec3(0.1, 0.0, 0.0), 0.05}});
  MjcfOptions options;
  options.ground = FlatGround(0.0).geometry();
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model, options));
  mjData* d = mujoco.data();
  d->qpos[2] = 0.04;
  mj_forward(mujoco.model(), d);
  const int ground = mj_name2id(mujoco.model(), mjOBJ_GEOM, "ground");
  ASSERT_EQ(d->ncon, 2);
  for (int c = 0; c < d->ncon; ++c) {
    EXPECT_TRUE(d->contact[c].geom1 == ground || d->contact[c].geom2 == ground);
    EXPECT_NEAR(d->contact[c].dist, -0.01, 1e-12);
  }
}

TEST(Mjcf, PointFootGetsTheMinimumRadius) {
  const Model model = handMadeModel({{"point", 1, Vec3(0.0, 0.0, -0.2), 0.0}});
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model));
  EXPECT_EQ(mujoco.model()->geom_size[0], kMinimumFootRadius);
  EXPECT_EQ(mujoco.model()->site_size[0], kMinimumFootRadius);
}

TEST(Mjcf, EscapesNames) {
  const Model model = handMadeModel({{"f\"<&>'", 1, Vec3::Zero(), 0.02}}, "base <&>");
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model));
  EXPECT_EQ(mj_name2id(mujoco.model(), mjOBJ_BODY, "base <&>"), 1);
  EXPECT_EQ(mj_name2id(mujoco.model(), mjOBJ_SITE, "f\"<&>'"), 0);
}

TEST(Mjcf, RejectsOutOfRangeOptions) {
  const Model model = handMadeModel({});
  auto rejects = [&](auto change) {
    MjcfOptions options;
    change(options);
    EXPECT_THROW(toMjcf(model, options), std::invalid_argument);
  };
  rejects([](MjcfOptions& o) { o.timestep = 0.0; });
  rejects([](MjcfOptions& o) { o.friction = -0.1; });
  rejects([](MjcfOptions& o) { o.ground.planes = {{Vec3(0.0, 0.0, std::nan("")), Vec3::UnitZ()}}; });
  rejects([](MjcfOptions& o) { o.ground.planes = {{Vec3::Zero(), Vec3(0.0, 0.0, 2.0)}}; });
  rejects([](MjcfOptions& o) { o.ground.boxes = {{Vec3::Zero(), Vec3(0.1, 0.0, 0.1), 0.0}}; });
  rejects([](MjcfOptions& o) { o.ground.heightfields = {GroundHeightfield{Eigen::Vector2d::Zero(), 1.0, 1.0, 2, 2, {0.0, 0.0, 0.0}, -1.0}}; });
  rejects([](MjcfOptions& o) { o.ground.heightfields = {GroundHeightfield{Eigen::Vector2d::Zero(), 1.0, 1.0, 2, 2, {0.0, 0.0, 0.0, 0.0}, 0.0}}; });
  rejects([](MjcfOptions& o) {
    o.ground.planes = {{Vec3::Zero(), Vec3::UnitZ()}};
    o.ground.patches = {{Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0), 0.5}};
  });
  rejects([](MjcfOptions& o) { o.contact.timeConstant = 0.0; });
  rejects([](MjcfOptions& o) { o.contact.impedanceMax = 1.0; });
  rejects([](MjcfOptions& o) { o.contact.impedancePower = 0.5; });
  rejects([](MjcfOptions& o) { o.solverIterations = 0; });
  rejects([](MjcfOptions& o) { o.noslipIterations = -1; });
}

TEST(MujocoModel, ReportsMujocosMessage) {
  try {
    MujocoModel::fromXml("<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></worldbody></mujoco>", "broken.xml");
    FAIL() << "expected MujocoLoadError";
  } catch (const MujocoLoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("size"), std::string::npos) << what;
  }
  EXPECT_THROW(MujocoModel::fromXml("not xml"), MujocoLoadError);
}

TEST(MujocoModel, MovesOwnership) {
  MujocoModel a = MujocoModel::fromXml(toMjcf(handMadeModel({})));
  const mjModel* m = a.model();
  MujocoModel b = std::move(a);
  EXPECT_EQ(b.model(), m);
  EXPECT_NE(b.data(), nullptr);
  a = std::move(b);
  EXPECT_EQ(a.model(), m);
}

}  // namespace
}  // namespace glissade
