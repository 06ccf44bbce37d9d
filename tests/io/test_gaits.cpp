// Acceptance (issue 4): walking discovered from standing. Runs the shipped scenarios through the
// whole pipeline and checks what must come out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenario_checks.hpp"

namespace glissade {
namespace {

using testing::liftOffsOf;
using testing::relativeError;

int foot(const Model& m, const std::string& name) {
  for (int i = 0; i < m.ncontacts(); ++i)
    if (m.contacts()[i].name == name) return i;
  return -1;
}

TEST(Gaits, HintedTrotLiftsEveryFootTwiceInDiagonalPairsAndReachesItsTarget) {
  const Scenario s = testing::shippedScenario("hinted_trot");
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  // Issue 19: the four scenarios that stalled in the build the issue was filed on end converged
  // at that build's final cost or below (1e-6 relative; docs/solver.md).
  EXPECT_LE(o.finalCost, 695.9012604 * (1.0 + 1e-6));
  const Model& m = *s.model;
  const PlanMetrics& metrics = o.metrics;
  const double target = testing::stateReference(s.costs.terminal, "goal")[0] - s.x0[0];
  EXPECT_LT(relativeError(metrics.baseDisplacement.x(), target), 0.03) << metrics.baseDisplacement.transpose();
  const std::pair<const char*, const char*> diagonals[] = {{"LF", "RH"}, {"RH", "LF"}, {"RF", "LH"}, {"LH", "RF"}};
  for (const auto& [name, partner] : diagonals) {
    const auto lifts = liftOffsOf(metrics, foot(m, name), 0.02);
    EXPECT_GE(lifts.size(), 2u) << name << " lifts off (>= 2 cm) fewer than twice";
    const auto partnerLifts = liftOffsOf(metrics, foot(m, partner), 0.02);
    for (const LiftOff& l : lifts) {
      bool paired = false;
      for (const LiftOff& p : partnerLifts) paired |= p.start < l.end && l.start < p.end;
      EXPECT_TRUE(paired) << name << " lifts off at " << l.start << "-" << l.end << " s without " << partner;
    }
  }
  testing::expectPhysicallyConsistent(s, o);
}

TEST(Gaits, EmergingGaitReachesHalfAMetreAndBreaksContactWithoutHints) {
  const Scenario s = testing::shippedScenario("emerging_gait");
  ASSERT_FALSE(testing::hasTimeWindows(s.costs.running));  // no time-dependent terms
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  // Issue 19: the four scenarios that stalled in the build the issue was filed on end converged
  // at that build's final cost or below (1e-6 relative; docs/solver.md).
  EXPECT_LE(o.finalCost, 141.5015098 * (1.0 + 1e-6));
  EXPECT_LT(relativeError(o.metrics.baseDisplacement.x(), 0.5), 0.03) << o.metrics.baseDisplacement.transpose();
  int feetBreakingContact = 0;  // open (< 1% of the weight) with a gap above 5 mm
  for (int f = 0; f < s.model->ncontacts(); ++f) feetBreakingContact += o.metrics.liftOffCount[f] > 0;
  EXPECT_GE(feetBreakingContact, 2);
  testing::expectPhysicallyConsistent(s, o);
}

// The commanded base velocity and the swing-foot clearance terms (docs/extending.md): no goal and
// no gait, a command schedule (stand until 0.4 s, then 0.25 m/s forward). With the clearance term
// the robot steps, its feet clearing the ground by at least the clearance (4 cm), and its loaded
// feet do not slide; without it, it skates forward on sliding feet with lifts below the clearance.
TEST(Gaits, CommandedVelocityWithClearanceStepsWithoutItSkates) {
  const Scenario s = testing::shippedScenario("commanded_walk");
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  const int from = static_cast<int>(std::lround(0.4 / s.stepper.dt));
  const double speed = (o.plan.q.back()[0] - o.plan.q[from][0]) / (s.horizon - 0.4);
  int stepping = 0;  // feet with a lift-off clearing 4 cm
  for (int f = 0; f < s.model->ncontacts(); ++f) stepping += !liftOffsOf(o.metrics, f, 0.04).empty();
  std::printf("commanded walk: %.3f m forward, %.3f m/s under the command (0.25), %d feet step over 4 cm, "
              "loaded slip %.4f m\n", o.metrics.baseDisplacement.x(), speed, stepping, o.metrics.loadedSlipDistance);
  EXPECT_GT(o.metrics.baseDisplacement.x(), 0.35);
  EXPECT_GT(speed, 0.15);
  EXPECT_LT(std::abs(o.metrics.baseDisplacement.y()), 0.02);
  EXPECT_GE(stepping, 2);
  EXPECT_LT(o.metrics.loadedSlipDistance, 0.01);
  testing::expectPhysicallyConsistent(s, o);

  const Scenario without = testing::shippedScenario("commanded_walk", {{"costs.foot_clearance.weight", "0"}});
  const OptimizationOutcome w = optimizeScenario(without);
  ASSERT_FALSE(failed(w.status)) << toString(w.status);
  int high = 0;
  for (int f = 0; f < s.model->ncontacts(); ++f) high += !liftOffsOf(w.metrics, f, 0.04).empty();
  std::printf("without clearance: %.3f m forward, %d feet step over 4 cm, loaded slip %.3f m\n",
              w.metrics.baseDisplacement.x(), high, w.metrics.loadedSlipDistance);
  EXPECT_GT(w.metrics.loadedSlipDistance, 0.5);
  EXPECT_EQ(high, 0);
}

// The friction power term (docs/extending.md) on the emerging gait: with it the loaded feet do not
// slide (they move only while unloaded), and the goal is still reached; the shipped gait itself
// slides its loaded feet for decimetres.
TEST(Gaits, FrictionPowerKeepsTheLoadedFeetOfTheEmergingGaitFromSliding) {
  const Scenario s = testing::shippedScenario("emerging_gait", {{"costs.friction_power", "{weight: 1e-3}"}});
  const OptimizationOutcome o = optimizeScenario(s);
  ASSERT_TRUE(converged(o.status)) << toString(o.status);
  const OptimizationOutcome shipped = optimizeScenario(testing::shippedScenario("emerging_gait"));
  std::printf("emerging gait with friction power: %.3f m forward, loaded slip %.4f m (without the term: %.3f m)\n",
              o.metrics.baseDisplacement.x(), o.metrics.loadedSlipDistance, shipped.metrics.loadedSlipDistance);
  EXPECT_GT(o.metrics.baseDisplacement.x(), 0.475);  // within 5% of the 0.5 m goal
  EXPECT_LT(o.metrics.loadedSlipDistance, 0.005);
  EXPECT_GT(shipped.metrics.loadedSlipDistance, 0.2);
  const auto part = std::find(o.costPartNames.begin(), o.costPartNames.end(), "friction_power");
  ASSERT_NE(part, o.costPartNames.end());
  EXPECT_GT(o.costParts[part - o.costPartNames.begin()], 0.0);
  testing::expectPhysicallyConsistent(s, o);
}

}  // namespace
}  // namespace glissade
