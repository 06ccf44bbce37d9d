// The exact step derivatives A = df/dx, B = df/du, and those of its contact outcome (impulses and
// tangential contact velocities, Stepper::contactDerivatives), against central finite differences
// of the whole step on the state manifold, in every contact regime; each case asserts the regime of every foot
// (and its distance from the regime boundaries) before comparing. On flat ground, on a curved
// ground (the dome of tests/support), where the contact frames depend on the contact positions,
// and on a flat ground with a friction patch, where the contacts have different coefficients.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"
#include "dome_ground.hpp"
#include "patch_ground.hpp"
#include "glissade/contact/flat_ground.hpp"
#include "glissade/contact/terrain.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/numerics/finite_differences.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/stepper/stepper.hpp"
#include "stepper_fixture.hpp"

namespace glissade {
namespace {

constexpr double kTolerance = 1e-6;  // relative error of A and B

struct RegimeCase {
  std::string name;
  std::string robot;
  Eigen::VectorXd x;   // filled by makeState
  Eigen::VectorXd u;
  std::vector<ContactRegime> expected;
  bool airborne = false;  // every gap > 0
  double tolerance = kTolerance;
  bool impulsesDetermined = true;  // false for redundant sticking contacts (their internal forces are not)
};

constexpr double kMargin = 1e-3;     // minimum distance to a regime boundary (classifier units)

StepperOptions preciseOptions(FrictionModel friction) {
  StepperOptions options = testing::preciseOptions();
  options.contact.friction = friction;
  return options;
}

void checkDerivatives(const Model& model, const RegimeCase& rc, FrictionModel friction = FrictionModel::Relaxed,
                      std::shared_ptr<const Ground> ground = nullptr) {
  StepperOptions options = preciseOptions(friction);
  if (ground) options.contact.ground = std::move(ground);
  const Stepper stepper(model, options);
  StepperData data = stepper.createData();
  const int nx = stepper.nx(), ndx = stepper.ndx(), nu = stepper.nu();
  Eigen::VectorXd xNext(nx);
  Eigen::MatrixXd A(ndx, ndx), B(ndx, nu);
  ASSERT_EQ(stepper.stepDerivatives(data, rc.x, rc.u, xNext, A, B), StepStatus::Ok) << rc.name;
  ASSERT_EQ(static_cast<int>(rc.expected.size()), model.ncontacts());
  for (int i = 0; i < model.ncontacts(); ++i) {
    EXPECT_EQ(data.contacts[i].regime.regime, rc.expected[i])
        << rc.name << " (" << toString(friction) << "): foot " << model.contacts()[i].name << " is "
        << toString(data.contacts[i].regime.regime);
    EXPECT_GT(data.contacts[i].regime.margin, kMargin) << rc.name << ": foot " << i << " too close to a boundary";
    if (rc.airborne) {
      EXPECT_GT(data.contacts[i].gap, 0.0) << rc.name;
    }
    if (rc.expected[i] == ContactRegime::Slide) {  // the sliding law of the model: y_n = mu_i ||y_t|| or 0
      const Vec3 y = data.y.segment<3>(3 * i);  // in the contact frame
      const double normal = friction == FrictionModel::Coulomb ? 0.0 : data.mu[i] * y.head<2>().norm();
      EXPECT_NEAR(y[2], normal, 1e-9) << rc.name << " (" << toString(friction) << "): foot " << i;
    }
  }
  auto ofState = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(nx);
    stepper.step(data, x, rc.u, y);
  };
  auto ofInput = [&](const Eigen::VectorXd& u, Eigen::VectorXd& y) {
    y.resize(nx);
    stepper.step(data, rc.x, u, y);
  };
  const Eigen::MatrixXd Afd =
      fd::centralDifference(ofState, rc.x, ndx, fd::stateRetraction(model), ndx, fd::stateDifference(model));
  const Eigen::MatrixXd Bfd =
      fd::centralDifference(ofInput, rc.u, nu, fd::euclideanRetraction(), ndx, fd::stateDifference(model));
  const double errorA = fd::relativeError(A, Afd), errorB = fd::relativeError(B, Bfd);
  char errors[64];
  std::snprintf(errors, sizeof errors, "A %.1e, B %.1e", errorA, errorB);
  ::testing::Test::RecordProperty(rc.name + " (" + toString(friction) + "): relative error", errors);
  EXPECT_LT(errorA, rc.tolerance) << rc.name << " (" << toString(friction) << ")";
  EXPECT_LT(errorB, rc.tolerance) << rc.name << " (" << toString(friction) << ")";
  if (!rc.impulsesDetermined) return;

  // The contact outcome (Stepper::contactDerivatives): impulses and tangential velocities after the step.
  const int nc = model.ncontacts();
  auto outcome = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& out) {
    Eigen::VectorXd next(nx);
    stepper.step(data, x, u, next);
    out.resize(5 * nc);
    out.head(3 * nc) = data.f;
    for (int i = 0; i < nc; ++i) out.segment<2>(3 * nc + 2 * i) = data.y.segment<2>(3 * i);
  };
  auto outcomeOfState = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) { outcome(x, rc.u, y); };
  auto outcomeOfInput = [&](const Eigen::VectorXd& u, Eigen::VectorXd& y) { outcome(rc.x, u, y); };
  const Eigen::MatrixXd Cx = fd::centralDifference(outcomeOfState, rc.x, ndx, fd::stateRetraction(model), 5 * nc,
                                                   fd::euclideanDifference());
  const Eigen::MatrixXd Cu = fd::centralDifference(outcomeOfInput, rc.u, nu, fd::euclideanRetraction(), 5 * nc,
                                                   fd::euclideanDifference());
  ASSERT_EQ(stepper.stepDerivatives(data, rc.x, rc.u, xNext, A, B), StepStatus::Ok);
  stepper.contactDerivatives(data);
  Eigen::MatrixXd analyticX(5 * nc, ndx), analyticU(5 * nc, nu);
  analyticX << data.dImpulse_dx, data.dSlipVelocity_dx;
  analyticU << data.dImpulse_du, data.dSlipVelocity_du;
  // Impulses are N s and velocities m/s; each block is compared on its own scale.
  const double fx = fd::relativeError(analyticX.topRows(3 * nc), Cx.topRows(3 * nc), 1e-3);
  const double fu = fd::relativeError(analyticU.topRows(3 * nc), Cu.topRows(3 * nc), 1e-3);
  const double yx = fd::relativeError(analyticX.bottomRows(2 * nc), Cx.bottomRows(2 * nc));
  const double yu = fd::relativeError(analyticU.bottomRows(2 * nc), Cu.bottomRows(2 * nc));
  std::snprintf(errors, sizeof errors, "f %.1e %.1e, y_t %.1e %.1e", fx, fu, yx, yu);
  ::testing::Test::RecordProperty(rc.name + " (" + toString(friction) + "): contact outcome error", errors);
  const double tolerance = 10.0 * rc.tolerance;
  EXPECT_LT(fx, tolerance) << rc.name << " (" << toString(friction) << "): d f / d x, " << errors;
  EXPECT_LT(fu, tolerance) << rc.name << " (" << toString(friction) << "): d f / d u, " << errors;
  EXPECT_LT(yx, tolerance) << rc.name << " (" << toString(friction) << "): d y_t / d x, " << errors;
  EXPECT_LT(yu, tolerance) << rc.name << " (" << toString(friction) << "): d y_t / d u, " << errors;
}

Eigen::VectorXd joints(const Model& model, double amplitude, double phase) {
  Eigen::VectorXd u(model.nu());
  for (int j = 0; j < model.nu(); ++j) u[j] = amplitude * std::sin(phase + j);
  return u;
}

// Contact cases start 1 mm in the ground, away from the kink of the drift compensation at d = 0.
constexpr double kPressed = -0.001;

std::vector<RegimeCase> quadrupedCases(const Model& model) {
  using R = ContactRegime;
  const int nq = model.nq();
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.nu());
  std::vector<RegimeCase> cases;
  {  // lifted and moving up: every foot above the ground and separating
    RegimeCase c{"anymal in the air", "anymal", testing::standingState(model, 0.3), none,
                 {R::Separated, R::Separated, R::Separated, R::Separated}, true};
    c.x[nq + 2] = 1.0;
    cases.push_back(c);
  }
  {  // standing still: every foot sticks
    RegimeCase c{"anymal sticking", "anymal", testing::standingState(model, kPressed), joints(model, 5.0, 0.0),
                 {R::Stick, R::Stick, R::Stick, R::Stick}};
    cases.push_back(c);
  }
  {  // fast sideways drift: every loaded foot slides
    RegimeCase c{"anymal sliding", "anymal", testing::standingState(model, kPressed), none,
                 {R::Slide, R::Slide, R::Slide, R::Slide}};
    c.x[nq + 1] = 2.0;
    cases.push_back(c);
  }
  {  // forward and down: the heavily loaded front feet stick, the hind feet slide (LF, LH, RF, RH)
    RegimeCase c{"anymal mixed stick/slide", "anymal", testing::standingState(model, kPressed), joints(model, 5.0, 0.0),
                 {R::Stick, R::Slide, R::Stick, R::Slide}};
    c.x[nq + 0] = 1.0;
    c.x[nq + 2] = -0.1;
    cases.push_back(c);
  }
  {  // rolling onto the right feet about a ground-level axis: the left feet lift straight up
    RegimeCase c{"anymal mixed separated/stick", "anymal", testing::standingState(model, kPressed), none,
                 {R::Separated, R::Separated, R::Stick, R::Stick}};
    c.x[nq + 3] = 2.0;    // base roll rate [rad/s]
    c.x[nq + 1] = -0.92;  // lateral base velocity cancelling the feet's sideways motion [m/s]
    cases.push_back(c);
  }
  return cases;
}

TEST(StepDerivatives, QuadrupedInEveryRegime) {
  const Model model = testing::shippedRobot("anymal");
  for (const RegimeCase& c : quadrupedCases(model)) checkDerivatives(model, c);
}

// Flat soles: four corner contacts on each foot of the humanoid, a redundant contact set (the
// derivative system is singular, stepper.hpp) when they stick; sliding corners are not redundant.
// Sticking, the comparison is limited by the finite differences: the cone solver does not reach
// its tolerance on the singular problem (the perturbed steps end ContactInexact), and the
// difference (1.5e-4) does not change with the regularization (1e-14 to 1e-8 of the largest
// pivot). Without the regularization it was 1e15.
std::vector<RegimeCase> humanoidCases(const Model& model) {
  using R = ContactRegime;
  const int nq = model.nq();
  const std::vector<R> stick(8, R::Stick), slide(8, R::Slide);
  // The torques that hold the standing pose.
  const Eigen::VectorXd x = testing::standingState(model, kPressed);
  const Eigen::VectorXd hold = gravityCompensation(model, x.head(nq), FlatGround(0.0));
  std::vector<RegimeCase> cases;
  // Coming down onto the soles at 0.2 m/s: an impact that loads every corner.
  RegimeCase sticking{"humanoid sticking on both soles", "humanoid", x, hold, stick};
  sticking.x[nq + 2] = -0.2;
  sticking.tolerance = 1e-3;
  sticking.impulsesDetermined = false;
  cases.push_back(sticking);
  RegimeCase sliding{"humanoid sliding on both soles", "humanoid", x, hold, slide};
  sliding.x[nq + 0] = 2.0;  // forward at 2 m/s
  sliding.x[nq + 2] = -0.2;
  cases.push_back(sliding);
  return cases;
}

TEST(StepDerivatives, HumanoidOnFlatSolesInEveryRegime) {
  const Model model = testing::shippedRobot("humanoid");
  for (const RegimeCase& c : humanoidCases(model)) checkDerivatives(model, c);
}

std::vector<RegimeCase> hopperCases(const Model& model) {
  using R = ContactRegime;
  const int nq = model.nq();
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.nu());
  RegimeCase air{"hopper in the air", "hopper", testing::standingState(model, 0.2), none, {R::Separated}, true};
  air.x[nq + 2] = 1.0;
  RegimeCase stick{"hopper sticking", "hopper", testing::standingState(model, kPressed), joints(model, 1.0, 0.0), {R::Stick}};
  RegimeCase slide{"hopper sliding", "hopper", testing::standingState(model, kPressed), none, {R::Slide}};
  slide.x[nq + 0] = 1.5;
  return {air, stick, slide};
}

TEST(StepDerivatives, HopperInEveryRegime) {
  const Model model = testing::shippedRobot("hopper");
  for (const RegimeCase& c : hopperCases(model)) checkDerivatives(model, c);
}

TEST(StepDerivatives, WithoutSaturationAndDriftCompensation) {
  const Model model = testing::shippedRobot("anymal");
  StepperOptions options = testing::preciseOptions();
  options.saturateInputs = false;
  options.contact.driftCompensation = false;
  const Stepper stepper(model, options);
  StepperData data = stepper.createData();
  Eigen::VectorXd x = testing::standingState(model, -0.002);  // penetrating
  x[model.nq()] = 0.5;
  const Eigen::VectorXd u = joints(model, 20.0, 0.5);
  Eigen::VectorXd xNext(stepper.nx());
  Eigen::MatrixXd A(stepper.ndx(), stepper.ndx()), B(stepper.ndx(), stepper.nu());
  ASSERT_EQ(stepper.stepDerivatives(data, x, u, xNext, A, B), StepStatus::Ok);
  for (const ContactState& s : data.contacts) {
    EXPECT_LT(s.gap, 0.0);
    EXPECT_NE(s.regime.regime, ContactRegime::Boundary);
  }
  auto ofState = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& y) { y.resize(stepper.nx()); stepper.step(data, xx, u, y); };
  auto ofInput = [&](const Eigen::VectorXd& uu, Eigen::VectorXd& y) { y.resize(stepper.nx()); stepper.step(data, x, uu, y); };
  EXPECT_LT(fd::relativeError(A, fd::centralDifference(ofState, x, stepper.ndx(), fd::stateRetraction(model),
                                                       stepper.ndx(), fd::stateDifference(model))), kTolerance);
  EXPECT_LT(fd::relativeError(B, fd::centralDifference(ofInput, u, stepper.nu(), fd::euclideanRetraction(),
                                                       stepper.ndx(), fd::stateDifference(model))), kTolerance);
}

void expectNoAllocation(FrictionModel friction) {
  const Model model = testing::shippedRobot("anymal");
  StepperOptions options;
  options.contact.friction = friction;
  const Stepper stepper(model, options);
  StepperData data = stepper.createData();
  Eigen::VectorXd x = testing::standingState(model, kPressed);
  x[model.nq()] = 1.0;
  const Eigen::VectorXd u = joints(model, 5.0, 0.0);
  Eigen::VectorXd xNext(stepper.nx());
  Eigen::MatrixXd A(stepper.ndx(), stepper.ndx()), B(stepper.ndx(), stepper.nu());
  stepper.stepDerivatives(data, x, u, xNext, A, B);  // warm-up
  stepper.contactDerivatives(data);
  int sliding = 0;  // the sliding rows are the ones where the Coulomb derivative differs
  for (const ContactState& s : data.contacts) sliding += s.regime.regime == ContactRegime::Slide;
  EXPECT_GT(sliding, 0) << toString(friction);
  testing::AllocationCounter counter;
  stepper.step(data, x, u, xNext);
  stepper.stepDerivatives(data, x, u, xNext, A, B);
  stepper.contactDerivatives(data);
  EXPECT_EQ(counter.count(), 0u) << toString(friction);
}

TEST(StepDerivatives, StepAndDerivativesDoNotAllocate) {
  expectNoAllocation(FrictionModel::Relaxed);
  expectNoAllocation(FrictionModel::Coulomb);
}

// Exact Coulomb friction (De Saxce): the same cases. A sliding foot now keeps y_n = 0 and its
// rows of the implicit system carry R = dy^/dy; the regimes are those of the Coulomb problem.
TEST(StepDerivatives, QuadrupedInEveryRegimeCoulomb) {
  const Model model = testing::shippedRobot("anymal");
  for (const RegimeCase& c : quadrupedCases(model)) checkDerivatives(model, c, FrictionModel::Coulomb);
}

// The quadruped on a dome of radius 2 m under its base: the feet's normals tilt outwards by about
// 10 degrees and move with the feet, so every frame-derivative term of the step is exercised.
std::vector<RegimeCase> domeCases(const Model& model, const Ground& dome) {
  using R = ContactRegime;
  const int nq = model.nq();
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.nu());
  // Lower the standing robot until its feet are 1 mm into the dome (all four alike by symmetry).
  const Stepper probe(model, StepperOptions{});
  StepperData data = probe.createData();
  Eigen::VectorXd x = testing::standingState(model, 0.0), next(probe.nx());
  StepperOptions options;
  options.contact.ground = std::shared_ptr<const Ground>(&dome, [](const Ground*) {});
  const Stepper onDome(model, options);
  onDome.step(data, x, none, next);
  double lowest = 1e9;
  for (const ContactState& c : data.contacts) lowest = std::min(lowest, c.gap);
  const Eigen::VectorXd pressed = testing::standingState(model, -lowest + kPressed);
  std::vector<RegimeCase> cases;
  RegimeCase air{"anymal above a dome", "anymal", testing::standingState(model, -lowest + 0.2), none,
                 {R::Separated, R::Separated, R::Separated, R::Separated}, true};
  air.x[nq + 2] = 1.0;
  cases.push_back(air);
  cases.push_back({"anymal sticking on a dome", "anymal", pressed, joints(model, 5.0, 0.0),
                   {R::Stick, R::Stick, R::Stick, R::Stick}});
  // Spinning about the dome's axis: every foot slides along the dome at its height.
  RegimeCase slide{"anymal sliding on a dome", "anymal", pressed, none, {R::Slide, R::Slide, R::Slide, R::Slide}};
  slide.x[nq + 5] = 3.0;
  cases.push_back(slide);
  return cases;
}

TEST(StepDerivatives, QuadrupedOnACurvedGroundInEveryRegime) {
  const Model model = testing::shippedRobot("anymal");
  const Vec3 base = model.qNominal().head<3>();
  const auto dome = std::make_shared<const testing::DomeGround>(Vec3(base.x(), base.y(), -2.0), 2.0);
  for (const FrictionModel friction : {FrictionModel::Relaxed, FrictionModel::Coulomb})
    for (const RegimeCase& c : domeCases(model, *dome)) checkDerivatives(model, c, friction, dome);
  // The frame-derivative terms allocate nothing either.
  StepperOptions options;
  options.contact.ground = dome;
  const Stepper stepper(model, options);
  StepperData data = stepper.createData();
  const RegimeCase sliding = domeCases(model, *dome)[2];
  Eigen::VectorXd xNext(stepper.nx());
  Eigen::MatrixXd A(stepper.ndx(), stepper.ndx()), B(stepper.ndx(), stepper.nu());
  stepper.stepDerivatives(data, sliding.x, sliding.u, xNext, A, B);
  testing::AllocationCounter counter;
  stepper.stepDerivatives(data, sliding.x, sliding.u, xNext, A, B);
  EXPECT_EQ(counter.count(), 0u);
}

// Terrain (contact/terrain.hpp): the quadruped on a 15 degree slope (a tilted constant frame), on a
// heightfield of smooth bumps (the frame turns with the feet across Catmull-Rom cells), and with
// every foot on the rounded top edge of a box (the normal turns around the edge), each in every
// regime. `pressed`: the base lowered or raised along z until the deepest foot is kPressed deep.
double lowestGap(const Model& model, const Eigen::VectorXd& q, const Ground& ground) {
  Data data = model.createData();
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, ground, frames);
  double lowest = 1e9;
  for (const ContactFrame& f : frames) lowest = std::min(lowest, f.gap);
  return lowest;
}

Eigen::VectorXd pressedOnto(const Model& model, Eigen::VectorXd x, const Ground& ground) {
  double lo = -0.5, hi = 0.5;  // base height offsets [m] with the deepest gap below / above kPressed
  const Eigen::VectorXd start = x;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    x[2] = start[2] + mid;
    (lowestGap(model, x.head(model.nq()), ground) < kPressed ? lo : hi) = mid;
  }
  x[2] = start[2] + 0.5 * (lo + hi);
  return x;
}

std::vector<RegimeCase> terrainCases(const Model& model, const Ground& ground, const std::string& where,
                                     const Eigen::VectorXd& standing, int slideAxis) {
  using R = ContactRegime;
  const int nq = model.nq();
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.nu());
  const Eigen::VectorXd pressed = pressedOnto(model, standing, ground);
  RegimeCase air{"anymal above " + where, "anymal", pressed, none, {R::Separated, R::Separated, R::Separated, R::Separated}, true};
  air.x[2] += 0.2;
  air.x[nq + 2] = 1.0;
  RegimeCase stick{"anymal sticking on " + where, "anymal", pressed, joints(model, 5.0, 0.0), {R::Stick, R::Stick, R::Stick, R::Stick}};
  RegimeCase slide{"anymal sliding on " + where, "anymal", pressed, none, {R::Slide, R::Slide, R::Slide, R::Slide}};
  slide.x[nq + slideAxis] = 2.0;  // base frame, along the ground
  return {air, stick, slide};
}

TEST(StepDerivatives, QuadrupedOnTerrainInEveryRegime) {
  const Model model = testing::shippedRobot("anymal");
  const Eigen::VectorXd standing = testing::standingState(model, 0.0);
  struct TerrainCase {
    std::string name;
    GroundGeometry geometry;
    Eigen::VectorXd standing;
    bool constantFrames;
    int slideAxis;  // base velocity component of the sliding case: 0 along x, 1 along y
  };
  std::vector<TerrainCase> grounds;
  {  // a 15 degree slope rising along x, the robot pitched with it about the origin
    const double theta = 15.0 * M_PI / 180.0;
    GroundGeometry g;
    g.planes.push_back({Vec3::Zero(), Vec3(-std::sin(theta), 0.0, std::cos(theta))});
    Eigen::VectorXd x = standing;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-theta, Vec3::UnitY()).toRotationMatrix();
    x.head<3>() = R * x.head<3>();
    const Eigen::Quaterniond q(R);
    x.segment<4>(3) << q.x(), q.y(), q.z(), q.w();
    grounds.push_back({"a slope", g, x, true, 1});
  }
  {  // bumps h = 2 cm cos(4 x) cos(5 y), even in x and y: every foot at the same height
    GroundHeightfield f;
    f.origin << -1.0, -1.0;
    f.sizeX = f.sizeY = 2.0;
    f.rows = f.cols = 41;
    for (int r = 0; r < f.rows; ++r)
      for (int c = 0; c < f.cols; ++c) f.heights.push_back(0.02 * std::cos(4.0 * (-1.0 + 0.05 * c)) * std::cos(5.0 * (-1.0 + 0.05 * r)));
    f.base = -0.5;
    GroundGeometry g;
    g.heightfields.push_back(f);
    grounds.push_back({"a heightfield", g, standing, false, 1});
  }
  {  // two boxes whose long top edges run 5 mm outside the feet: every foot rests on an edge
    Data data = model.createData();
    forwardKinematics(model, data, standing.head(model.nq()));
    contactKinematics(model, data);
    const double y = data.contactPosition.row(1).cwiseAbs().minCoeff() + 0.005;
    GroundGeometry g;
    g.boxes.push_back({Vec3(0.0, y + 0.5, -0.5), Vec3(1.0, 0.5, 0.5), 0.0});
    g.boxes.push_back({Vec3(0.0, -y - 0.5, -0.5), Vec3(1.0, 0.5, 0.5), 0.0});
    grounds.push_back({"box edges", g, standing, false, 0});  // sliding along the edges
  }
  for (const TerrainCase& gr : grounds) {
    const auto terrain = std::make_shared<const Terrain>(gr.geometry);
    const std::vector<RegimeCase> cases = terrainCases(model, *terrain, gr.name, gr.standing, gr.slideAxis);
    // The frames are as intended: constant on the slope, turning with the feet on bumps and edges.
    Data data = model.createData();
    forwardKinematics(model, data, cases[1].x.head(model.nq()));
    contactKinematics(model, data);
    std::vector<ContactFrame> frames(model.ncontacts());
    contactFrames(model, data, *terrain, frames);
    for (const ContactFrame& f : frames) {
      EXPECT_EQ(f.constant, gr.constantFrames) << gr.name;
      EXPECT_GT(1.0 - f.normal().z(), 1e-4) << gr.name << ": the normal is not tilted";
    }
    for (const FrictionModel friction : {FrictionModel::Relaxed, FrictionModel::Coulomb})
      for (const RegimeCase& c : cases) checkDerivatives(model, c, friction, terrain);
  }
}

// Contact points on any link: the quadruped with spheres on its shanks, eight contacts in the
// step. In the air moving up, all eight separate; drifting sideways on its feet, the feet slide
// and so do the knees in the air (every contact is always active: a contact a few centimetres
// up that moves along the ground takes a tiny impulse through the correction (2)). The standing
// guess puts no load on a contact in the air.
TEST(StepDerivatives, QuadrupedWithKneeContacts) {
  using R = ContactRegime;
  const Model model = testing::anymalWithKnees();
  ASSERT_EQ(model.ncontacts(), 8);
  EXPECT_EQ(model.contact(4).name, "LF_KNEE");
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(model.nu());
  RegimeCase air{"anymal with knees in the air", "anymal", testing::standingState(model, 0.3), none,
                 std::vector<R>(8, R::Separated), true};
  air.x[model.nq() + 2] = 1.0;
  RegimeCase sliding{"anymal with knees sliding", "anymal", testing::standingState(model, kPressed), none,
                     std::vector<R>(8, R::Slide)};
  sliding.x[model.nq() + 1] = 2.0;
  for (const RegimeCase& c : {air, sliding}) checkDerivatives(model, c);
  const Model feet = testing::shippedRobot("anymal");
  const Eigen::VectorXd q = model.qNominal();
  EXPECT_LT((gravityCompensation(model, q, FlatGround(0.0)) - gravityCompensation(feet, q, FlatGround(0.0))).norm(), 1e-12);
}

// The quadruped with its front feet (LF, RF; x > 0) on a patch of mu 0.2 and its hind feet on the
// scenario's 0.7 (tests/support/patch_ground.hpp). Moving forward and down, the front feet slide
// on their low coefficient while the hind feet stick; on uniform ground the same step sticks
// everywhere, so the regimes come from the per-contact coefficients. Each coefficient is constant
// near its foot: the step has no derivative term from it.
TEST(StepDerivatives, QuadrupedOnAFrictionPatch) {
  using R = ContactRegime;
  const Model model = testing::shippedRobot("anymal");
  ASSERT_EQ(model.contact(0).name, "LF");
  ASSERT_EQ(model.contact(2).name, "RF");
  const auto patch = std::make_shared<const testing::PatchGround>(0.0, 0.0, 0.2);
  RegimeCase c{"anymal with its front feet on ice", "anymal", testing::standingState(model, kPressed),
               joints(model, 5.0, 0.0), {R::Slide, R::Stick, R::Slide, R::Stick}};
  c.x[model.nq() + 0] = 0.3;
  c.x[model.nq() + 2] = -0.2;
  for (const FrictionModel friction : {FrictionModel::Relaxed, FrictionModel::Coulomb}) {
    StepperOptions options = preciseOptions(friction);
    const Stepper flat(model, options);
    options.contact.ground = patch;
    const Stepper onPatch(model, options);
    StepperData data = onPatch.createData();
    Eigen::VectorXd xNext(onPatch.nx());
    flat.step(data, c.x, c.u, xNext);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(data.mu[i], options.contact.mu);
      EXPECT_EQ(data.contacts[i].regime.regime, R::Stick) << toString(friction) << " on uniform ground: foot " << i;
    }
    onPatch.step(data, c.x, c.u, xNext);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(data.mu[i], i % 2 == 0 ? 0.2 : options.contact.mu) << "foot " << i;
    checkDerivatives(model, c, friction, patch);
    // The coefficients allocate nothing.
    Eigen::MatrixXd A(onPatch.ndx(), onPatch.ndx()), B(onPatch.ndx(), onPatch.nu());
    testing::AllocationCounter counter;
    onPatch.stepDerivatives(data, c.x, c.u, xNext, A, B);
    EXPECT_EQ(counter.count(), 0u) << toString(friction);
  }
}

TEST(StepDerivatives, HopperInEveryRegimeCoulomb) {
  const Model model = testing::shippedRobot("hopper");
  for (const RegimeCase& c : hopperCases(model)) checkDerivatives(model, c, FrictionModel::Coulomb);
}

}  // namespace
}  // namespace glissade
