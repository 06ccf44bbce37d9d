// Issue 7 acceptance, in MuJoCo: scenarios/push_recovery.yaml (ANYmal standing under receding-
// horizon MPC, one solver iteration per 10 ms update, 0.5 s horizon) and push_recovery_strong.yaml.
//  - without the push the base drifts < 5 mm over 5 s;
//  - with the lateral push (+y, the robot's left) the base deviates; the planned normal forces
//    shift to the legs on the side the push points to (LF, LH: the push at the base's height
//    tilts the robot towards +y, so the left feet carry more and the right feet less of the
//    weight); after release the base is back within 1 cm of the nominal position within 2 s,
//    with an overshoot below 10% of the peak deviation;
//  - the strong push unloads at least one foot (normal force < 1% of the body weight for >= 3
//    consecutive updates) and the robot does not fall.
// The measured numbers are printed (and recorded as test properties); docs/mpc.md has them.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc_simulation.hpp"

namespace glissade {
namespace {

Scenario scenario(const std::string& name) {
  return loadScenario(std::string(GLISSADE_SOURCE_DIR) + "/scenarios/" + name);
}

void report(const char* name, const MpcReport& r) {
  const RecoveryReport& rec = r.recovery;
  std::printf("%s: %zu updates, max deviation %.4f m at %.2f s, drift %.4f m, recovery %.3f s, overshoot %.4f m (%.1f%%); "
              "compute median %.2f ms, p95 %.2f ms, max %.2f ms, within period %.1f%%\n",
              name, r.updates.size(), rec.peakDeviation, rec.peakTime, rec.drift, rec.recoveryTime.value_or(-1.0),
              rec.overshoot, 100.0 * rec.overshootFraction, r.compute.ms.median, r.compute.ms.p95, r.compute.ms.max,
              100.0 * r.compute.realtimeShare);
  for (const ContactLoadReport& f : r.contacts)
    std::printf("  %s: min normal force %.1f N, longest unloaded %d updates (planned %d)\n", f.contact.c_str(),
                f.minNormalForce, f.longestUnloaded, f.plannedLongestUnloaded);
  ::testing::Test::RecordProperty(std::string(name) + "_max_deviation_mm", std::to_string(1e3 * rec.peakDeviation));
  ::testing::Test::RecordProperty(std::string(name) + "_compute_p95_ms", std::to_string(r.compute.ms.p95));
}

// Mean planned normal force of contact f over the updates with time in [t0, t1).
double meanPlannedNormal(const MpcReport& r, int f, double t0, double t1) {
  double sum = 0.0;
  int count = 0;
  for (const MpcUpdateRecord& u : r.updates)
    if (u.time >= t0 - 1e-9 && u.time < t1 - 1e-9) {
      sum += u.plannedContactForces.col(f).dot(u.plannedContactNormals.col(f));
      ++count;
    }
  return count > 0 ? sum / count : 0.0;
}

TEST(PushRecovery, StandsStillWithoutPush) {
  Scenario s = scenario("push_recovery.yaml");
  s.mpc.disturbances.clear();
  MpcRunOptions options;
  options.duration = 5.0;
  const MpcReport r = runMpc(s, options);
  report("no_push", r);
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  EXPECT_LT(r.recovery.drift, 0.005);
  EXPECT_LT(r.recovery.peakDeviation, 0.005);
}

TEST(PushRecovery, LateralPushIsRejected) {
  const Scenario s = scenario("push_recovery.yaml");
  ASSERT_EQ(s.mpc.disturbances.size(), 1u);
  const BaseDisturbance& push = s.mpc.disturbances[0];
  ASSERT_GT(push.force.y(), 0.0);
  ASSERT_NEAR(push.duration, 1.0, 1e-12);
  ASSERT_GE(s.mpc.duration, push.start + push.duration + 2.0);
  const MpcReport r = runMpc(s, {});
  report("push", r);
  ASSERT_TRUE(r.completed);
  ASSERT_FALSE(r.failed());
  const RecoveryReport& rec = r.recovery;
  // The base deviates, towards the push.
  EXPECT_GT(rec.peakDeviation, 0.01);
  EXPECT_GT(rec.peakTime, push.start);
  EXPECT_LE(rec.peakTime, push.start + push.duration + 0.3);
  // Planned forces shift to the left legs (LF, LH) during the push.
  const Model& model = *s.model;
  const double before = push.start, during = push.start + 0.2, release = push.start + push.duration;
  for (int f = 0; f < model.ncontacts(); ++f) {
    const bool left = model.contacts()[f].name[0] == 'L';
    const double change = meanPlannedNormal(r, f, during, release) - meanPlannedNormal(r, f, 0.0, before);
    std::printf("  %s planned normal force change during the push: %+.1f N\n", model.contacts()[f].name.c_str(), change);
    if (left)
      EXPECT_GT(change, 5.0) << model.contacts()[f].name;
    else
      EXPECT_LT(change, -5.0) << model.contacts()[f].name;
  }
  // Back within 1 cm within 2 s of the release, overshoot below 10% of the peak.
  ASSERT_TRUE(rec.recoveryTime.has_value());
  EXPECT_LE(*rec.recoveryTime, 2.0);
  EXPECT_LT(rec.overshootFraction, 0.10);
}

TEST(PushRecovery, StrongPushUnloadsAFootWithoutFalling) {
  const Scenario s = scenario("push_recovery_strong.yaml");
  const MpcReport r = runMpc(s, {});
  report("strong_push", r);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.diverged);
  int longest = 0;
  for (const ContactLoadReport& f : r.contacts) longest = std::max(longest, f.longestUnloaded);
  EXPECT_GE(longest, 3);
}

}  // namespace
}  // namespace glissade
