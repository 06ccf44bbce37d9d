// The receding-horizon controller (mpc/mpc.hpp) and its simulation loop (mpc/mpc_simulation.hpp)
// below the CLI: shifting of the warm start, the recovery metrics, no allocation in an update,
// the external base force of both plants, and the loop on our own stepper holding the robot still.
#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/model/data.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc.hpp"
#include "glissade/mpc/mpc_simulation.hpp"
#include "glissade/sim/mujoco_plant.hpp"
#include "glissade/sim/stepper_plant.hpp"
#include "glissade/solver/linear_quadratic_problem.hpp"

namespace glissade {
namespace {

std::string scenarioFile(const std::string& name) { return std::string(GLISSADE_SOURCE_DIR) + "/scenarios/" + name; }

const Scenario& pushRecovery() {
  static const Scenario s = loadScenario(scenarioFile("push_recovery.yaml"), {{"solver.threads", "1"}});
  return s;
}

FeedbackPolicy numberedPolicy(int N) {
  FeedbackPolicy p;
  for (int n = 0; n <= N; ++n) p.xs.push_back(Eigen::VectorXd::Constant(2, n));
  for (int n = 0; n < N; ++n) {
    p.us.push_back(Eigen::VectorXd::Constant(1, 10 + n));
    p.Ks.push_back(Eigen::MatrixXd::Constant(1, 2, 100 + n));
  }
  return p;
}

TEST(FeedbackPolicy, ShiftMovesEveryKnotForwardAndRepeatsTheTail) {
  const int N = 5;
  FeedbackPolicy p = numberedPolicy(N);
  shiftPolicy(p, 2);
  for (int n = 0; n <= N; ++n) EXPECT_EQ(p.xs[n][0], std::min(n + 2, N)) << n;
  for (int n = 0; n < N; ++n) {
    EXPECT_EQ(p.us[n][0], 10 + std::min(n + 2, N - 1)) << n;
    EXPECT_EQ(p.Ks[n](0, 1), 100 + std::min(n + 2, N - 1)) << n;
  }
  FeedbackPolicy same = numberedPolicy(N);
  shiftPolicy(same, 0);
  EXPECT_EQ(same.xs[3][0], 3);
  FeedbackPolicy far = numberedPolicy(N);
  shiftPolicy(far, 50);  // beyond the horizon: everything is the last knot
  EXPECT_EQ(far.xs[0][0], N);
  EXPECT_EQ(far.us[0][0], 10 + N - 1);
  EXPECT_THROW(shiftPolicy(far, -1), std::invalid_argument);
}

TEST(MpcMetrics, RecoveryTimeOvershootAndRuns) {
  // Out to 4 cm along +y, back past the nominal by 2 mm, then settled: samples every 0.1 s.
  std::vector<Vec3> p;
  for (const double y : {0.0, 0.02, 0.04, 0.04, 0.02, 0.005, -0.002, -0.001, 0.0, 0.0}) p.emplace_back(1.0, y, 0.5);
  const RecoveryReport r = recoveryMetrics(p, 0.1, Vec3(1.0, 0.0, 0.5), 0.3, 0.01);
  EXPECT_NEAR(r.peakDeviation, 0.04, 1e-12);
  EXPECT_NEAR(r.peakTime, 0.2, 1e-12);
  ASSERT_TRUE(r.recoveryTime.has_value());
  EXPECT_NEAR(*r.recoveryTime, 0.2, 1e-12);  // within 1 cm from t = 0.5
  EXPECT_NEAR(r.overshoot, 0.002, 1e-12);
  EXPECT_NEAR(r.overshootFraction, 0.05, 1e-12);
  EXPECT_NEAR(r.drift, 0.0, 1e-12);
  const RecoveryReport never = recoveryMetrics({Vec3(0, 0, 0), Vec3(0, 0.05, 0)}, 0.1, Vec3::Zero(), 0.0, 0.01);
  EXPECT_FALSE(never.recoveryTime.has_value());
  EXPECT_EQ(longestRun({false, true, true, false, true, true, true, false}), 3);
  EXPECT_EQ(longestRun({}), 0);
}

// The controller works on any ShootingProblem: on a linear-quadratic one, initialize() solves it
// (one iteration is exact) and every update advances the problem's start time by the knots it
// shifts, in the problem's time step (1 per knot here).
TEST(MpcController, WorksOnAnyProblemAndAdvancesItsStartTime) {
  LinearQuadraticProblem problem = LinearQuadraticProblem::random(4, 2, 20, 7);
  SolverOptions options;
  options.threads = 1;
  MpcController controller(problem, options);
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(4, -1.0, 1.0);
  ASSERT_FALSE(failed(controller.initialize(x0, WarmStart{}, 2.5)));
  EXPECT_EQ(problem.startTime(), 2.5);
  controller.update(controller.policy().xs[3], 3);
  EXPECT_EQ(problem.startTime(), 5.5);
  EXPECT_EQ(controller.time(), 5.5);
  controller.update(controller.policy().xs[2], 2);
  EXPECT_EQ(problem.startTime(), 7.5);
  Eigen::VectorXd u(2);
  controller.control(0.0, controller.policy().xs[0], u);
  EXPECT_TRUE(u.isApprox(controller.policy().us[0], 1e-12));
}

TEST(MpcController, SeveralIterationsPerUpdateStopWhenTheSolveConverges) {
  // A linear-quadratic problem: the first iteration of an update from a moved state is the exact
  // Newton step (the optimum), the second finds nothing left to gain and converges.
  LinearQuadraticProblem problem = LinearQuadraticProblem::random(4, 2, 20, 7);
  SolverOptions options;
  options.threads = 1;
  options.regularizationInitial = 0.0;
  MpcController one(problem, options), three(problem, options, 3);
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(4, -1.0, 1.0);
  ASSERT_FALSE(failed(one.initialize(x0, WarmStart{})));
  ASSERT_FALSE(failed(three.initialize(x0, WarmStart{})));
  const Eigen::VectorXd moved = one.policy().xs[1] + Eigen::VectorXd::Constant(4, 0.3);
  EXPECT_EQ(one.update(moved, 1).iterations, 1);
  const MpcUpdate& u = three.update(moved, 1);
  EXPECT_EQ(u.iterations, 2);
  EXPECT_EQ(u.status, SolverStatus::ConvergedExpectedDecrease);
  EXPECT_TRUE(u.adopted);
  EXPECT_NEAR(u.cost, one.lastUpdate().cost, 1e-9 * std::abs(u.cost)) << "one Newton step is the optimum";
  EXPECT_THROW(MpcController(problem, options, 0), std::invalid_argument);
}

TEST(MpcController, UpdateAndControlDoNotAllocate) {
  Scenario s = pushRecovery();
  s.stepper.contact.driftCompensation = false;
  StageProblem problem = scenarioProblem(s);
  SolverOptions options = s.solver;
  options.threads = 1;  // the counter sees this thread only
  options.maxIterations = 5;
  MpcController controller(problem, options);
  const StandingGuess guess = scenarioGuess(s);
  ASSERT_FALSE(failed(controller.initialize(s.x0, WarmStart{guess.us, guess.xs, guess.Ks})));
  Eigen::VectorXd x = s.x0;
  x[1] += 0.003;  // measured 3 mm to the side
  Eigen::VectorXd control(problem.nu());
  controller.update(x, 0);  // warm up: everything is sized
  testing::AllocationCounter counter;
  const MpcUpdate& u = controller.update(x, 1);
  controller.control(0.0025, x, control);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(u.adopted) << toString(u.status);
  EXPECT_GT(u.computeMs, 0.0);
  EXPECT_EQ(problem.startTime(), s.stepper.dt);
  // At sigma = 0 the feedback vanishes on the plan's own first state.
  controller.control(0.0, controller.policy().xs[0], control);
  Eigen::VectorXd expected = controller.policy().us[0];
  EXPECT_TRUE(control.isApprox(expected, 1e-12));
}

// Base force: the stepper plant's generalized force and MuJoCo's xfrc_applied push a robot in the
// air (no contact) alike: its centre of mass moves by F / m t^2 / 2 sideways, and so does the base
// of both plants (a little more than the COM: the limp legs lag).
Vec3 centreOfMass(const Model& model, const Eigen::VectorXd& q) {
  Data data = model.createData();
  forwardKinematics(model, data, q);
  Vec3 com = Vec3::Zero();
  for (int b = 0; b < model.nbodies(); ++b) com += model.body(b).inertia.mass * data.oMi[b].apply(model.body(b).inertia.com);
  return com / model.totalMass();
}

TEST(Plants, BaseForceMovesTheRobotAlike) {
  const Scenario& s = pushRecovery();
  const Model& model = *s.model;
  Eigen::VectorXd x = s.x0;
  x[2] += 1.0;  // 1 m up: no contact during the test
  const Vec3 force(0.0, 200.0, 0.0);
  MujocoPlant mujoco(model, s.stepper.contact, 0.0025);
  StepperPlant stepper(model, 0.0025, s.stepper.contact);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nu());
  const double sideways = 0.5 * force.y() / model.totalMass() * 0.1 * 0.1;  // after 0.1 s
  double base[2];
  int i = 0;
  for (Plant* plant : {static_cast<Plant*>(&mujoco), static_cast<Plant*>(&stepper)}) {
    plant->reset(x);
    plant->setBaseForce(force);
    for (int k = 0; k < 40; ++k) ASSERT_TRUE(plant->advance(tau));
    const Eigen::VectorXd q = plant->state().head(model.nq());
    const Vec3 com = centreOfMass(model, q) - centreOfMass(model, x.head(model.nq()));
    EXPECT_NEAR(com.y(), sideways, 0.02 * sideways) << i;
    EXPECT_NEAR(com.x(), 0.0, 0.02 * sideways) << i;
    base[i++] = q[1] - x[1];
  }
  EXPECT_GT(base[0], sideways);
  EXPECT_NEAR(base[0], base[1], 0.03 * sideways);
  // reset() clears the force.
  stepper.reset(x);
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(stepper.advance(tau));
  EXPECT_NEAR(stepper.state()[1], x[1], 1e-9);
}

// 0.5 s of push_recovery.yaml without its push on our own stepper, with `delay` (mpc.delay).
MpcReport standingStill(double delay = 0.0) {
  MpcRunOptions options;
  options.engine = TrackingEngine::Internal;
  options.duration = 0.5;
  Scenario s = pushRecovery();
  s.mpc.disturbances.clear();
  s.mpc.delay = delay;
  return runMpc(s, options);
}

TEST(MpcSimulation, InternalEngineHoldsStill) {
  const MpcReport r = standingStill();
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.updates.size(), 50u);
  EXPECT_EQ(r.executed.knots(), 50);
  EXPECT_EQ(r.failedUpdates, 0);
  EXPECT_LT(r.recovery.peakDeviation, 0.001);
  for (const ContactLoadReport& f : r.contacts) EXPECT_EQ(f.longestUnloaded, 0) << f.contact;
  for (const MpcUpdateRecord& u : r.updates) EXPECT_TRUE(std::isfinite(u.update.cost));
}

TEST(MpcSimulation, APlanStillPendingDropsTheNextUpdateAndThePlantRunsOn) {
  const MpcReport immediate = standingStill();
  // 5 ms (under the 10 ms period): every update runs, its plan acting half a period late.
  const MpcReport late = standingStill(0.005);
  EXPECT_EQ(late.droppedUpdates, 0);
  EXPECT_NE(late.executed.q.back(), immediate.executed.q.back()) << "the delay changes the motion";
  // 15 ms: each plan is still pending at the next slot, so every other update is dropped.
  const MpcReport r = standingStill(0.015);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  ASSERT_EQ(r.updates.size(), 50u);
  EXPECT_EQ(r.droppedUpdates, 25);
  for (std::size_t k = 0; k < r.updates.size(); ++k) EXPECT_EQ(r.updates[k].dropped, k % 2 == 1) << "slot " << k;
  EXPECT_EQ(r.executed.knots(), 50) << "the plant ran through every slot";
  EXPECT_EQ(r.failedUpdates, 0);
  EXPECT_LT(r.recovery.peakDeviation, 0.001);
}

}  // namespace
}  // namespace glissade
