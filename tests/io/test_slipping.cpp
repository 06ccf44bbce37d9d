// Acceptance (issue 5): motions that need or exploit slipping, each emerging from the optimization
// of a shipped scenario and measured on its plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario_checks.hpp"

namespace glissade {
namespace {

using testing::relativeError;

TEST(Slipping, TurnWithCheapTorquesIsAJump) {
  const Scenario s = testing::shippedScenario("turn_jump");
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  EXPECT_LT(relativeError(o.metrics.baseYaw, 90.0), 0.05) << o.metrics.baseYaw;
  EXPECT_GE(o.metrics.longestFlight, 3);  // all four feet below 1% of the weight for >= 3 steps
  testing::expectPhysicallyConsistent(s, o);
}

TEST(Slipping, TurnWithExpensiveTorquesStepsWithoutFlight) {
  const Scenario s = testing::shippedScenario("turn_step");
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_FALSE(failed(o.status)) << toString(o.status);
  EXPECT_LT(relativeError(o.metrics.baseYaw, 90.0), 0.05) << o.metrics.baseYaw;
  EXPECT_EQ(o.metrics.longestFlight, 0);
  EXPECT_GT(o.metrics.totalSlipDistance, 0.05);  // the feet drag
  testing::expectPhysicallyConsistent(s, o);
}

TEST(Slipping, LockedHaaArcNeedsLoadedFeetToSlide) {
  const Scenario s = testing::shippedScenario("locked_haa_arc");
  const Model& m = *s.model;
  ASSERT_EQ(m.nu(), 8);  // the four HAA joints are locked
  for (const std::string& j : m.jointNames()) EXPECT_EQ(j.find("HAA"), std::string::npos) << j;
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  // Issue 19: the four scenarios that stalled in the build the issue was filed on end converged
  // at that build's final cost or below (1e-6 relative; docs/solver.md).
  EXPECT_LE(o.finalCost, 97.90856718 * (1.0 + 1e-6));
  const Vec3 target = testing::stateReference(s.costs.terminal, "goal").head<3>() - s.x0.head<3>();
  const Vec3& d = o.metrics.baseDisplacement;
  EXPECT_LT(relativeError(d.x(), target.x()), 0.10) << d.transpose();
  EXPECT_LT(relativeError(d.y(), target.y()), 0.10) << d.transpose();
  EXPECT_LT(relativeError(o.metrics.baseYaw, 30.0), 0.10) << o.metrics.baseYaw;
  // Loaded feet sliding: normal force > 10% of the weight while the tangential speed > 1 cm/s.
  EXPECT_GT(o.metrics.loadedSlipDistance, 0.0);
  EXPECT_GE(o.metrics.totalSlipDistance, 0.05);
  testing::expectPhysicallyConsistent(s, o);
  // The arc's circle: chord and heading change give the radius R = |chord| / (2 sin(yaw / 2)).
  const double yaw = o.metrics.baseYaw * M_PI / 180.0;
  const double radius = d.head<2>().norm() / (2.0 * std::sin(0.5 * yaw));
  RecordProperty("arc_radius_m", std::to_string(radius));
  EXPECT_LT(relativeError(radius, 0.6), 0.10) << radius;
}

TEST(Slipping, SkatingOnLowFrictionSlidesTheLoadedFeet) {
  const Scenario s = testing::shippedScenario("skate");
  ASSERT_DOUBLE_EQ(s.stepper.contact.mu, 0.3);
  ASSERT_FALSE(testing::hasTimeWindows(s.costs.running));  // no gait hints
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  // Issue 19: the four scenarios that stalled in the build the issue was filed on end converged
  // at that build's final cost or below (1e-6 relative; docs/solver.md).
  EXPECT_LE(o.finalCost, 269.7795627 * (1.0 + 1e-6));
  const double target = testing::stateReference(s.costs.terminal, "goal")[0] - s.x0[0];
  EXPECT_LT(relativeError(o.metrics.baseDisplacement.x(), target), 0.05) << o.metrics.baseDisplacement.transpose();
  ASSERT_GT(o.metrics.loadedFootSteps, 0);
  const double sliding = double(o.metrics.slidingFootSteps) / o.metrics.loadedFootSteps;
  EXPECT_GE(sliding, 0.30) << sliding;
  testing::expectPhysicallyConsistent(s, o);
}

// Fig. 7: the emerging-gait task at four friction coefficients. The paper reports a smaller
// COM-COP deviation at lower friction; the test computes the trend (Spearman rank correlation
// between mu and the deviation) and reports it, whatever it is.
TEST(Slipping, FrictionSweepReportsTheComCopTrend) {
  const double mus[] = {0.3, 0.5, 0.7, 1.0};
  std::vector<double> deviation;
  for (double mu : mus) {
    const Scenario s = testing::shippedScenario("emerging_gait", {{"mu", std::to_string(mu)}});
    const OptimizationOutcome o = optimizeScenario(s);
    ASSERT_FALSE(failed(o.status)) << "mu " << mu << ": " << toString(o.status);
    ASSERT_TRUE(std::isfinite(o.metrics.comCopDeviation));
    ASSERT_GT(o.metrics.comCopDeviation, 0.0);
    deviation.push_back(o.metrics.comCopDeviation);
    RecordProperty("com_cop_deviation_mu_" + std::to_string(mu), std::to_string(o.metrics.comCopDeviation));
  }
  // Spearman: ranks of the deviations against ranks 0..3 of mu.
  std::vector<int> order(4);
  for (int i = 0; i < 4; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return deviation[a] < deviation[b]; });
  double d2 = 0.0;
  for (int rank = 0; rank < 4; ++rank) d2 += (order[rank] - rank) * (order[rank] - rank);
  const double spearman = 1.0 - 6.0 * d2 / (4.0 * 15.0);
  RecordProperty("spearman_mu_vs_deviation", std::to_string(spearman));
  std::printf("COM-COP deviation [m s] at mu 0.3, 0.5, 0.7, 1.0: %.4f %.4f %.4f %.4f; Spearman %.2f (%s)\n",
              deviation[0], deviation[1], deviation[2], deviation[3], spearman,
              spearman > 0 ? "smaller at lower friction, as in the paper" : "not the paper's trend");
}

}  // namespace
}  // namespace glissade
