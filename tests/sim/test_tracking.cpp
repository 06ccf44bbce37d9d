// The tracking capability below the CLI: statistics, base motions and the task metric, the gains
// file, the controller, the MuJoCo plant (state round trip, a robot standing with PD on its
// nominal pose) and the replay of a plan through our own stepper.
#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>

#include <Eigen/Geometry>

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/model/state.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/sim/mujoco_plant.hpp"
#include "glissade/sim/stepper_plant.hpp"
#include "glissade/sim/tracking.hpp"
#include "command_runner.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

const Model& anymal() {
  static const Model model = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/anymal.yaml");
  return model;
}

Eigen::VectorXd restState(const Model& model) {
  Eigen::VectorXd x(model.nq() + model.nv());
  x << model.qNominal(), Eigen::VectorXd::Zero(model.nv());
  return x;
}

Eigen::VectorXd configuration(const Model& model, const Vec3& position, double yaw) {
  Eigen::VectorXd q = model.qNominal();
  q.head<3>() = position;
  q.segment<4>(3) = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())).coeffs();  // x y z w
  return q;
}

// A plan of our own stepper: standing on gravity-compensating torques with a knee swinging.
Plan stepperPlan(const Model& model, int knots, double dt = 0.01) {
  StepperOptions options;
  options.dt = dt;
  const Stepper stepper(model, options);
  const Eigen::VectorXd x0 = restState(model);
  std::vector<Eigen::VectorXd> controls =
      standingGuess(model, options, x0, InitialGuess::GravityCompensation, knots).us;
  for (int n = 0; n < knots; ++n) controls[n][2] += 3.0 * std::sin(2.0 * kPi * n * dt / 0.3);
  return rolloutPlan(stepper, x0, controls);
}

// --- statistics -------------------------------------------------------------------------------

TEST(TrackingMetrics, SummarizeKnownSample) {
  std::vector<double> values;
  for (int i = 101; i >= 1; --i) values.push_back(i);
  const ErrorStatistics s = summarize(values);
  EXPECT_EQ(s.samples, 101);
  EXPECT_DOUBLE_EQ(s.mean, 51.0);
  EXPECT_DOUBLE_EQ(s.median, 51.0);
  EXPECT_DOUBLE_EQ(s.p25, 26.0);
  EXPECT_DOUBLE_EQ(s.p75, 76.0);
  EXPECT_DOUBLE_EQ(s.p95, 96.0);
  EXPECT_DOUBLE_EQ(s.max, 101.0);
  EXPECT_NEAR(s.rms, std::sqrt(101.0 * 102.0 * 203.0 / 6.0 / 101.0), 1e-12);
  EXPECT_EQ(summarize({}).samples, 0);
  EXPECT_DOUBLE_EQ(summarize({0.0, 1.0}).p95, 0.95);  // linear between order statistics
}

TEST(TrackingMetrics, Correlation) {
  const std::vector<double> a = {1, 2, 3, 4}, b = {2, 4, 6, 8}, c = {4, 3, 2, 1}, flat = {5, 5, 5, 5};
  EXPECT_NEAR(*correlation(a, b), 1.0, 1e-15);
  EXPECT_NEAR(*correlation(a, c), -1.0, 1e-15);
  EXPECT_FALSE(correlation(a, flat));
  EXPECT_FALSE(correlation({1.0}, {2.0}));
  EXPECT_FALSE(correlation(a, {1.0, 2.0}));
}

TEST(TrackingMetrics, FitCircleRecoversAnArc) {
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i <= 20; ++i) {
    const double angle = 0.3 + 0.04 * i;  // 46 degrees of a circle
    arc.emplace_back(1.5 + 2.5 * std::cos(angle), -0.5 + 2.5 * std::sin(angle));
  }
  const std::optional<Circle> c = fitCircle(arc);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 2.5, 1e-9);
  EXPECT_NEAR((c->centre - Eigen::Vector2d(1.5, -0.5)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 0}}));
}

TEST(TrackingMetrics, RepetitionCircleOfAnArc) {
  // 30 degrees of a circle of radius 0.6 m about (0, 0.6), starting at the origin heading +x.
  const double yaw = kPi / 6;
  const Eigen::Vector2d end(0.6 * std::sin(yaw), 0.6 * (1.0 - std::cos(yaw)));
  const std::optional<Circle> c = repetitionCircle(Eigen::Vector2d::Zero(), end, yaw);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 0.6, 1e-12);
  EXPECT_NEAR((c->centre - Eigen::Vector2d(0.0, 0.6)).norm(), 0.0, 1e-12);
  const std::optional<Circle> right = repetitionCircle(Eigen::Vector2d::Zero(), Eigen::Vector2d(end.x(), -end.y()), -yaw);
  ASSERT_TRUE(right);
  EXPECT_NEAR((right->centre - Eigen::Vector2d(0.0, -0.6)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(repetitionCircle(Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0), 0.0));
}

// --- base motion and the task metric --------------------------------------------------------------

TEST(BaseMotion, IsExpressedInTheFrameOfItsStart) {
  const Model& model = anymal();
  // Heading 90 degrees (facing world +y), moving 0.3 m along world +y and turning 100 degrees
  // in steps, through the +-180 degree wrap.
  std::vector<Eigen::VectorXd> q;
  for (int n = 0; n <= 10; ++n)
    q.push_back(configuration(model, Vec3(0.0, 0.03 * n, 0.5), kPi / 2 + n * 10.0 * kPi / 180.0));
  const BaseMotion m = baseMotion(q, 0, 10);
  EXPECT_NEAR(m.displacement.x(), 0.3, 1e-12);
  EXPECT_NEAR(m.displacement.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.yaw, 100.0, 1e-9);
  EXPECT_NEAR(baseMotion(q, 3, 3).yaw, 0.0, 0.0);
}

TEST(BaseMotion, RepeatedArcClosesACircle) {
  const BaseMotion arc{Vec3(0.2, 0.05, 0.0), 30.0};
  const BaseMotion circle = repeatMotion(arc, 12);
  EXPECT_NEAR(circle.displacement.norm(), 0.0, 1e-12);
  EXPECT_NEAR(circle.yaw, 360.0, 1e-9);
  const BaseMotion twice = repeatMotion(arc, 2);
  const Vec3 expected = arc.displacement + Eigen::AngleAxisd(kPi / 6, Vec3::UnitZ()) * arc.displacement;
  EXPECT_NEAR((twice.displacement - expected).norm(), 0.0, 1e-12);
}

TEST(TaskMetric, ChosenFromThePlansOwnMotion) {
  const Model& model = anymal();
  const auto plan = [&](const Vec3& end, double yawDeg) {
    Plan p;
    p.dt = 0.01;
    for (int n = 0; n <= 20; ++n)
      p.q.push_back(configuration(model, model.qNominal().head<3>() + end * n / 20.0, yawDeg * kPi / 180.0 * n / 20.0));
    p.u.resize(20);
    return p;
  };
  TrackingOptions options;
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0.5, 0, 0), 1.0), options), TaskMetric::Displacement);
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0.0, 0, 0), 90.0), options), TaskMetric::Yaw);
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0.3, 0.1, 0), 30.0), options), TaskMetric::Yaw);
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0, 0, 0), 0.0), options), TaskMetric::Displacement);
  options.metric = TaskMetric::Displacement;
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0.0, 0, 0), 90.0), options), TaskMetric::Displacement);
  options.metric = TaskMetric::Yaw;
  EXPECT_EQ(chooseTaskMetric(model, plan(Vec3(0.5, 0, 0), 0.0), options), TaskMetric::Yaw);
}

// --- gains file ----------------------------------------------------------------------------------

class GainsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = glissade::testing::scratchDirectory("glissade_gains_file");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / ("gains" + std::to_string(count_++) + ".yaml")).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string errorOf(const std::string& text) {
    try {
      loadTrackingGains(write(text), anymal(), 400.0);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  int count_ = 0;
};

TEST_F(GainsFile, NumbersAndPatterns) {
  const Model& model = anymal();
  const TrackingGains g = loadTrackingGains(write("kp: {'*': 300, '*_KFE': 150, LF_KFE: 120}\nkd: 4\n"), model, 400.0);
  for (int j = 0; j < model.nu(); ++j) {
    const std::string& name = model.jointNames()[j];
    const double kp = name == "LF_KFE" ? 120.0 : name.ends_with("_KFE") ? 150.0 : 300.0;
    EXPECT_EQ(g.kp[j], kp) << name;
    EXPECT_EQ(g.kd[j], 4.0) << name;
  }
  const TrackingGains defaults = loadTrackingGains(write("kd: {RH_*: 1}\n"), model, 400.0);
  const TrackingGains derived = TrackingGains::derived(model, 400.0);
  EXPECT_EQ(defaults.kp, derived.kp);
  EXPECT_EQ(defaults.kd[model.jointIndex("RH_HFE")], 1.0);
  EXPECT_EQ(defaults.kd[model.jointIndex("LF_HFE")], derived.kd[0]);
}

// The default gains follow their design on the lightest joint (ANYmal's knee), scale with the
// robot's mass and the control rate as designed, and are the figures the header quotes.
TEST(TrackingGains, DerivedFromTheLightestJointAndTheControlRate) {
  const Model& model = anymal();
  Data data = model.createData();
  forwardKinematics(model, data, model.qNominal());
  crba(model, data);
  const double knee = data.M(6 + model.jointIndex("LF_KFE"), 6 + model.jointIndex("LF_KFE"));
  for (int j = 0; j < model.nu(); ++j) EXPECT_GE(data.M(6 + j, 6 + j), knee - 1e-12);
  const TrackingGains g = TrackingGains::derived(model, 400.0);
  ASSERT_EQ(g.kp.size(), model.nu());
  EXPECT_TRUE(g.kp.isConstant(g.kp[0]) && g.kd.isConstant(g.kd[0]));
  // The design before rounding to two digits, and ANYmal's figures (those Table I was measured with).
  EXPECT_NEAR(g.kd[0] / (knee * 400.0), kTrackingDampingStep, 0.05 * kTrackingDampingStep);  // kd T / I
  EXPECT_NEAR(g.kd[0] / (2.0 * std::sqrt(g.kp[0] * knee)), kTrackingDampingRatio, 0.05);       // zeta
  EXPECT_EQ(g.kp[0], 400.0);
  EXPECT_EQ(g.kd[0], 4.0);
  for (const auto& [robot, kp, kd] : {std::tuple{"solo12", 18.0, 0.18}, std::tuple{"quadruped13", 130.0, 1.3},
                                       std::tuple{"humanoid", 31.0, 0.31}, std::tuple{"bolt", 17.0, 0.17}}) {
    const Model other = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/" + robot + "/" + robot + ".yaml");
    const TrackingGains o = TrackingGains::derived(other, 400.0);
    EXPECT_EQ(o.kp[0], kp) << robot;  // docs/models.md
    EXPECT_EQ(o.kd[0], kd) << robot;
  }
  const TrackingGains fast = TrackingGains::derived(model, 800.0);
  EXPECT_NEAR(fast.kd[0], 2.0 * g.kd[0], 0.05 * g.kd[0]);
  EXPECT_NEAR(fast.kp[0], 4.0 * g.kp[0], 0.1 * g.kp[0]);
}

TEST_F(GainsFile, ErrorsNameFileKeyAndExpectation) {
  EXPECT_NE(errorOf("kp: 100\nki: 3\n").find("ki"), std::string::npos);
  EXPECT_NE(errorOf("kp: -1\n").find("kp"), std::string::npos);
  EXPECT_NE(errorOf("kd: {XX_*: 1}\n").find("kd.XX_*"), std::string::npos);
  EXPECT_NE(errorOf("kp: stiff\n").find("kp"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]\n"), "");
  EXPECT_NE(errorOf("kp: [unclosed\n"), "");
  const std::string missing = (dir_ / "missing.yaml").string();
  try {
    loadTrackingGains(missing, anymal(), 400.0);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

// --- controller ----------------------------------------------------------------------------------

TEST(PlanReference, InterpolatesJointsAndHoldsTheStepTorque) {
  const Model& model = anymal();
  const Plan plan = stepperPlan(model, 5);
  const PlanReference reference(model, plan);
  const int nu = model.nu();
  JointReference r;
  reference.sample(2, 0.25, r);
  EXPECT_LT((r.q - (0.75 * plan.q[2].tail(nu) + 0.25 * plan.q[3].tail(nu))).norm(), 1e-15);
  EXPECT_LT((r.v - (0.75 * plan.v[2].tail(nu) + 0.25 * plan.v[3].tail(nu))).norm(), 1e-15);
  EXPECT_EQ(r.u, plan.u[2]);
  reference.sample(5, 0.0, r);
  EXPECT_EQ(r.q, plan.q[5].tail(nu));
  EXPECT_EQ(r.u, plan.u[4]);
}

TEST(TrackingController, FeedForwardPlusPdClippedAtTheEffortLimits) {
  const Model& model = anymal();
  const int nu = model.nu();
  TrackingGains gains = TrackingGains::uniform(nu, 100.0, 2.0);
  const TrackingController controller(model, gains);
  JointReference r{model.qNominal().tail(nu), Eigen::VectorXd::Zero(nu), Eigen::VectorXd::Constant(nu, 5.0)};
  Eigen::VectorXd x = restState(model), command(nu), applied(nu);
  x[model.nq() + 6] = 0.5;   // first joint velocity 0.5 rad/s
  x[model.nq() - nu] += 0.01;  // first joint 0.01 rad ahead
  EXPECT_FALSE(controller.torque(r, x, command, applied));
  EXPECT_NEAR(command[0], 5.0 - 100.0 * 0.01 - 2.0 * 0.5, 1e-12);
  EXPECT_NEAR(command[1], 5.0, 1e-12);
  EXPECT_EQ(applied, command);
  x[model.nq() - nu + 1] -= 1.0;  // second joint 1 rad behind: 105 N m, clipped at 80
  EXPECT_TRUE(controller.torque(r, x, command, applied));
  EXPECT_NEAR(command[1], 105.0, 1e-12);
  EXPECT_EQ(applied[1], model.effortLimit()[1]);
  gains.kd[3] = -1.0;
  EXPECT_THROW(TrackingController(model, gains), std::invalid_argument);
  EXPECT_THROW(TrackingController(model, TrackingGains::uniform(nu - 1, 100.0, 2.0)), std::invalid_argument);
}

// --- plants --------------------------------------------------------------------------------------

TEST(MujocoPlant, ResetRoundTripsTheState) {
  const Model& model = anymal();
  MujocoPlant plant(model, ContactOptions{}, 0.0025);
  EXPECT_DOUBLE_EQ(plant.timestep(), 0.00025);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x(model.nq() + model.nv());
    x.head(model.nq()) = randomConfiguration(model, rng);
    for (int k = 0; k < model.nv(); ++k) x[model.nq() + k] = normal(rng);
    plant.reset(x);
    EXPECT_LT((plant.state() - x).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ(plant.time(), 0.0);
  }
}

// The plant of the quadruped with PD on the nominal pose (no feed-forward) for 5 s: it stays up,
// carries its weight on the feet, and the contact is close to hard (docs/tracking.md).
TEST(MujocoPlant, QuadrupedStandsWithPdOnTheNominalPose) {
  const Model& model = anymal();
  const int nu = model.nu();
  const double rate = 400.0;
  MujocoPlant plant(model, ContactOptions{}, 1.0 / rate);
  const TrackingController controller(model, TrackingGains::derived(model, rate));
  const JointReference r{model.qNominal().tail(nu), Eigen::VectorXd::Zero(nu), Eigen::VectorXd::Zero(nu)};
  Eigen::VectorXd command(nu), applied(nu);
  const double weight = model.totalMass() * -model.gravity().z();
  double lowest = 1e9, maxTilt = 0.0, maxPenetration = 0.0;
  for (int k = 0; k < static_cast<int>(5.0 * rate); ++k) {
    controller.torque(r, plant.state(), command, applied);
    ASSERT_TRUE(plant.advance(applied)) << "tick " << k;
    const Eigen::VectorXd& x = plant.state();
    lowest = std::min(lowest, x[2]);
    maxTilt = std::max(maxTilt, std::acos(baseRotation(x.head(model.nq()))(2, 2)) * 180.0 / kPi);
    maxPenetration = std::max(maxPenetration, plant.maxPenetration());
  }
  EXPECT_NEAR(plant.time(), 5.0, 1e-9);
  const double nominal = model.qNominal()[2];
  RecordProperty("lowest_base_height", std::to_string(lowest));
  RecordProperty("max_penetration", std::to_string(maxPenetration));
  EXPECT_GT(lowest, nominal - 0.02) << "the PD sags the base by less than 2 cm";
  EXPECT_LT(maxTilt, 1.0);
  EXPECT_LT(maxPenetration, 1e-4) << "close to hard contact";
  EXPECT_NEAR(plant.contactForces().row(2).sum(), weight, 1e-3 * weight) << "the feet carry the weight";
  for (int f = 0; f < model.ncontacts(); ++f)
    EXPECT_LE(plant.contactForces().col(f).head<2>().norm(), 0.7 * plant.contactForces()(2, f)) << "in the friction cone";
  EXPECT_LT(plant.state().tail(model.nv()).norm(), 1e-3) << "at rest";
}

TEST(StepperPlant, StepsAtItsDtWithoutSaturation) {
  const Model& model = anymal();
  StepperPlant plant(model, 0.01, ContactOptions{});
  EXPECT_EQ(plant.controlPeriod(), 0.01);
  plant.reset(restState(model));
  ASSERT_TRUE(plant.advance(Eigen::VectorXd::Zero(model.nu())));
  EXPECT_GT(plant.contactForces().row(2).sum(), 0.0);
  EXPECT_THROW(StepperPlant(model, 0.0, ContactOptions{}), std::invalid_argument);
}

// --- tracking ------------------------------------------------------------------------------------

TEST(Tracking, InternalReplayReproducesAStepperPlan) {
  const Model& model = anymal();
  const Plan plan = stepperPlan(model, 30);
  checkPlanFits(model, plan, "plan");
  for (const TrackingGains& gains : {TrackingGains::uniform(model.nu(), 0.0, 0.0), TrackingGains::derived(model, 100.0)}) {
    TrackingOptions options;
    options.engine = TrackingEngine::Internal;
    options.gains = gains;
    const TrackingReport r = trackPlan(model, plan, options);
    ASSERT_TRUE(r.completed);
    EXPECT_FALSE(r.failed());
    ASSERT_EQ(r.executed.knots(), plan.knots());
    for (int n = 0; n <= plan.knots(); ++n) {
      EXPECT_EQ(r.executed.q[n], plan.q[n]) << "knot " << n;
      EXPECT_EQ(r.executed.v[n], plan.v[n]) << "knot " << n;
    }
    for (int n = 0; n < plan.knots(); ++n) {
      EXPECT_EQ(r.executed.u[n], plan.u[n]) << "step " << n;
      EXPECT_LT((r.executed.contactForces[n] - plan.contactForces[n]).cwiseAbs().maxCoeff(), 1e-9) << "step " << n;
      EXPECT_EQ(r.executed.gaps[n], plan.gaps[n]) << "step " << n;
    }
    EXPECT_EQ(r.joints.max, 0.0);
    EXPECT_NEAR(*r.task.relativeError, 0.0, 1e-12);
    for (const ContactForceReport& f : r.contacts) EXPECT_LT(f.rmsError, 1e-9) << f.contact;
  }
}

TEST(Tracking, MujocoLoopsReplayBackToBack) {
  const Model& model = anymal();
  // 30 knots: one whole period of the plan's torque wave, so that the torques join up at the loop
  // boundaries (the joint references still jump there).
  const Plan plan = stepperPlan(model, 30);
  TrackingOptions options;
  options.loops = 3;
  const TrackingReport r = trackPlan(model, plan, options);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.controlRate, 400.0);
  EXPECT_DOUBLE_EQ(r.timestep, 0.00025);
  ASSERT_EQ(r.executed.knots(), 90);
  ASSERT_EQ(r.task.loops.size(), 3u);
  EXPECT_EQ(r.joints.samples, model.nu() * (90 * 4 + 1));
  EXPECT_EQ(r.executed.contactPositions.size(), 91u);
  EXPECT_EQ(r.executed.modes.size(), 90u);
  EXPECT_LT(r.task.executedTotal.displacement.head<2>().norm(), 0.05);
  EXPECT_LT(r.joints.median, 0.02) << "the references jump at the loop boundaries, the rest is tracked";
}

TEST(Tracking, FallsWithoutTorques) {
  const Model& model = anymal();
  Plan plan = stepperPlan(model, 100);
  for (Eigen::VectorXd& u : plan.u) u.setZero();
  TrackingOptions options;
  options.gains = TrackingGains::uniform(model.nu(), 0.0, 0.0);
  const TrackingReport r = trackPlan(model, plan, options);
  EXPECT_TRUE(r.fell);
  EXPECT_TRUE(r.failed());
  EXPECT_FALSE(r.completed);
  ASSERT_TRUE(r.fallTime);
  EXPECT_EQ(r.executed.knots(), static_cast<int>(std::ceil(*r.fallTime / plan.dt + 1e-9)))
      << "stops at the end of the step it fell in";
  EXPECT_LT(r.minBaseHeight, r.fallHeight);
}

// ANYmal standing for `horizon` seconds (scenarios/stand.yaml), optimized: a plan with the
// optimizer's feedback gains.
Plan optimizedStand(double horizon) {
  const Scenario scenario = loadScenario(std::string(GLISSADE_SOURCE_DIR) + "/scenarios/stand.yaml",
                                         {{"horizon", std::to_string(horizon)}, {"solver.max_iterations", "20"}});
  OptimizationOutcome outcome = optimizeScenario(scenario);
  EXPECT_FALSE(failed(outcome.status)) << toString(outcome.status);
  return outcome.plan;
}

double baseOffset(const Plan& executed, const Plan& plan) {
  return (executed.q.back().head<3>() - plan.q[executed.knots()].head<3>()).norm();
}

TEST(Tracking, PolicyFeedbackReproducesThePlanAndPullsTheBaseBack) {
  const Model& model = anymal();
  const Plan plan = optimizedStand(1.0);
  ASSERT_EQ(static_cast<int>(plan.feedback.size()), plan.knots());
  EXPECT_EQ(plan.feedback[0].rows(), model.nu());
  EXPECT_EQ(plan.feedback[0].cols(), 2 * model.nv());
  EXPECT_GT(plan.feedback[0].block(0, 0, model.nu(), 6).norm(), 1.0) << "the policy feeds back the base";
  TrackingOptions options;
  options.engine = TrackingEngine::Internal;
  options.feedback = TrackingFeedback::Policy;
  // On the plan's own dynamics the deviation is zero at every knot: the plan itself.
  const TrackingReport same = trackPlan(model, plan, options);
  ASSERT_TRUE(same.completed);
  EXPECT_EQ(same.feedback, TrackingFeedback::Policy);
  EXPECT_EQ(same.gains.kp.size(), 0);
  for (int n = 0; n <= plan.knots(); ++n) EXPECT_EQ(same.executed.q[n], plan.q[n]) << "knot " << n;
  // Started with the base moving sideways at 0.1 m/s: the policy brings the base back to the plan,
  // the joint PD (no base feedback) lets it go.
  Plan pushed = plan;
  pushed.v[0][1] += 0.1;
  const TrackingReport policy = trackPlan(model, pushed, options);
  options.feedback = TrackingFeedback::JointPd;
  const TrackingReport pd = trackPlan(model, pushed, options);
  ASSERT_TRUE(policy.completed && pd.completed);
  EXPECT_LT(baseOffset(policy.executed, plan), 1e-3) << "m";
  EXPECT_GT(baseOffset(pd.executed, plan), 0.03) << "m";
  // Without gains there is no policy to execute.
  Plan without = plan;
  without.feedback.clear();
  options.feedback = TrackingFeedback::Policy;
  EXPECT_THROW(trackPlan(model, without, options), std::invalid_argument);
}

TEST(Tracking, PolicyLoopsStartFromWhereTheLastLoopEnded) {
  const Model& model = anymal();
  const Plan plan = optimizedStand(0.5);
  TrackingOptions options;
  options.feedback = TrackingFeedback::Policy;
  options.loops = 3;
  const TrackingReport r = trackPlan(model, plan, options);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  ASSERT_EQ(r.task.loops.size(), 3u);
  EXPECT_LT(r.task.executedTotal.displacement.norm(), 0.01) << "m: standing, loop after loop";
}

TEST(Tracking, RejectsOptionsAndPlansThatDoNotFit) {
  const Model& model = anymal();
  const Plan plan = stepperPlan(model, 5);
  EXPECT_EQ(controlTicksPerStep(400.0, 0.01), 4);
  EXPECT_EQ(controlTicksPerStep(100.0, 0.01), 1);
  EXPECT_FALSE(controlTicksPerStep(150.0, 0.01));
  EXPECT_FALSE(controlTicksPerStep(40.0, 0.01));
  TrackingOptions options;
  options.rate = 150.0;
  EXPECT_THROW(trackPlan(model, plan, options), std::invalid_argument);
  options = {};
  options.loops = 0;
  EXPECT_THROW(trackPlan(model, plan, options), std::invalid_argument);
  Plan bad = plan;
  bad.u[3].resize(model.nu() - 1);
  try {
    checkPlanFits(model, bad, "p.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "u[3]");
  }
  bad = plan;
  bad.q[1].segment<4>(3) *= 2.0;
  EXPECT_THROW(checkPlanFits(model, bad, "p.json"), InputError);
}

}  // namespace
}  // namespace glissade
