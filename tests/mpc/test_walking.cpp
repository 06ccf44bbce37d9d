// Walking under MPC in MuJoCo (scenarios/mpc_walk.yaml, mpc_turn.yaml): a commanded base
// velocity, trot hints as time-windowed costs in absolute time, one solver iteration per 10 ms
// update on a 0.5 s horizon. Forward at 0.3 m/s for 6 s: the mean forward velocity over the last
// 4 s within 10% of the command, lateral drift under 10 cm, no fall, and a periodic gait in the
// executed contacts (each foot lifting off once per 0.6 s cycle, the diagonal pairs together);
// in place at 30 deg/s for 3 s: the turned angle within 10% of 90 deg; a 60 N lateral push for
// 0.5 s while walking: no fall, and the forward velocity back within 10% of the command within 2 s;
// every plan acting 15 ms after its measurement (every other update dropped): still walking.
// Bolt, the point-footed biped, forward at 0.1 m/s under MPC on a 1 s horizon
// (scenarios/bolt_mpc_walk.yaml): no fall, the mean forward velocity over the last 3.5 s within
// 15% of the command, lateral drift under 10 cm, and steps: each foot lifting off at least 2 cm
// once per 0.6 s cycle, the feet in turn, each set down ahead of where it was, and at least 80% of
// each foot's travel made in the air (the walk is made of steps, not of sliding feet).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "glissade/io/scenario.hpp"
#include "glissade/model/state.hpp"
#include "glissade/mpc/mpc_simulation.hpp"
#include "glissade/problem/plan.hpp"

namespace glissade {
namespace {

const std::string kScenarios = std::string(GLISSADE_SOURCE_DIR) + "/scenarios/";
constexpr double kCommand = 0.3;    // [m/s] of mpc_walk.yaml, from 0.4 s
constexpr double kCycle = 0.6;      // [s] of its trot hints

MpcReport run(const std::string& file, const std::vector<ScenarioOverride>& overrides = {}) {
  const Scenario s = loadScenario(kScenarios + file, overrides);
  MpcReport r = runMpc(s, {});
  EXPECT_TRUE(r.completed) << file;
  EXPECT_FALSE(r.failed()) << file << (r.fell ? ": fell at " + std::to_string(r.fallTime.value_or(-1)) + " s" : "");
  return r;
}

// Executed states are sampled at the updates: knot k at k * updatePeriod.
int knotAt(const MpcReport& r, double t) { return static_cast<int>(std::lround(t / r.updatePeriod)); }

double forwardVelocity(const MpcReport& r, double from, double to) {
  const std::vector<Eigen::VectorXd>& q = r.executed.q;
  return (q[knotAt(r, to)][0] - q[knotAt(r, from)][0]) / (to - from);
}

double heading(const Eigen::VectorXd& q) {
  const Mat3 R = baseRotation(q);
  return std::atan2(R(1, 0), R(0, 0));
}

// Start times [s] of the executed open intervals of contact point `f` after `from`.
std::vector<double> liftOffStarts(const MpcReport& r, int f, double from) {
  std::vector<double> starts;
  for (std::size_t k = 1; k < r.executed.modes.size(); ++k)
    if (r.executed.modes[k][f] == ContactMode::Open && r.executed.modes[k - 1][f] != ContactMode::Open &&
        k * r.updatePeriod >= from)
      starts.push_back(k * r.updatePeriod);
  return starts;
}

TEST(MpcWalking, WalksForwardAtTheCommandedVelocityWithAPeriodicTrot) {
  const MpcReport r = run("mpc_walk.yaml");
  ASSERT_GE(r.executed.q.size(), 601u);
  const double v = forwardVelocity(r, 2.0, 6.0);
  double drift = 0.0;
  for (const Eigen::VectorXd& q : r.executed.q) drift = std::max(drift, std::abs(q[1] - r.executed.q[0][1]));
  std::printf("walk: %.4f m/s forward over 2-6 s (command %.2f), lateral drift %.1f mm, %d failed updates\n", v,
              kCommand, 1e3 * drift, r.failedUpdates);
  EXPECT_NEAR(v, kCommand, 0.1 * kCommand);
  EXPECT_LT(drift, 0.1);
  // The gait that emerged: every foot lifts off once per hint cycle, the diagonal pairs (LF, RH)
  // and (RF, LH) together and half a cycle apart.
  const Scenario scenario = loadScenario(kScenarios + "mpc_walk.yaml");
  const Model& model = *scenario.model;
  std::vector<std::vector<double>> starts;
  for (int f = 0; f < model.ncontacts(); ++f) {
    starts.push_back(liftOffStarts(r, f, 2.0));
    ASSERT_GE(starts[f].size(), 6u) << model.contact(f).name << ": lift-offs in the last 4 s";
    for (std::size_t i = 1; i < starts[f].size(); ++i)
      EXPECT_NEAR(starts[f][i] - starts[f][i - 1], kCycle, 0.1) << model.contact(f).name << " at " << starts[f][i] << " s";
  }
  const int LF = model.contactIndex("LF"), RH = model.contactIndex("RH"), RF = model.contactIndex("RF");
  EXPECT_NEAR(starts[LF][0], starts[RH][0], 0.05) << "s: a diagonal pair lifts together";
  EXPECT_NEAR(std::abs(starts[RF][0] - starts[LF][0]), kCycle / 2, 0.1) << "s: the pairs alternate";
}

TEST(MpcWalking, WalksWithEveryPlanActing15MillisecondsLate) {
  // mpc.delay 0.015: each plan acts 15 ms after its measurement and every other update is dropped
  // (a plan still pending at the next slot): the plant is never held up, and the walk goes on.
  const MpcReport r = run("mpc_walk.yaml", {{"mpc.delay", "0.015"}});
  const double v = forwardVelocity(r, 2.0, 6.0);
  std::printf("walk with a 15 ms delay: %.4f m/s over 2-6 s, %d of %zu updates dropped\n", v, r.droppedUpdates,
              r.updates.size());
  EXPECT_EQ(r.droppedUpdates, static_cast<int>(r.updates.size()) / 2);
  EXPECT_NEAR(v, kCommand, 0.1 * kCommand);
}

TEST(MpcWalking, TurnsInPlaceAtTheCommandedYawRate) {
  const MpcReport r = run("mpc_turn.yaml");
  const std::vector<Eigen::VectorXd>& q = r.executed.q;
  const int from = knotAt(r, 0.4), to = static_cast<int>(q.size()) - 1;
  double turned = 0.0;
  for (int k = from; k < to; ++k) turned += std::remainder(heading(q[k + 1]) - heading(q[k]), 2 * std::numbers::pi);
  const double commanded = 30.0 * (to - from) * r.updatePeriod;  // [deg]
  const double degrees = turned * 180.0 / std::numbers::pi;
  std::printf("turn: %.1f deg in %.2f s (commanded %.1f), base moved %.1f mm\n", degrees, (to - from) * r.updatePeriod,
              commanded, 1e3 * (q.back().head<2>() - q.front().head<2>()).norm());
  EXPECT_NEAR(degrees, commanded, 0.1 * commanded);
  EXPECT_LT((q.back().head<2>() - q.front().head<2>()).norm(), 0.1) << "m: in place";
}

TEST(MpcWalking, KeepsWalkingThroughASixtyNewtonLateralPush) {
  const MpcReport r = run("mpc_walk.yaml", {{"mpc.disturbances", "[{force: [0, 60, 0], start: 3.0, duration: 0.5}]"}});
  // Half-second windows of forward velocity from the end of the push: back within 10% within 2 s.
  double recovered = -1.0;
  for (double t = 3.5; t + 0.5 <= 6.0 + 1e-9 && recovered < 0.0; t += 0.05)
    if (std::abs(forwardVelocity(r, t, t + 0.5) - kCommand) <= 0.1 * kCommand) recovered = t + 0.5 - 3.5;
  double lateral = 0.0;
  for (const Eigen::VectorXd& q : r.executed.q) lateral = std::max(lateral, std::abs(q[1] - r.executed.q[0][1]));
  std::printf("push while walking: forward velocity within 10%% of the command %.2f s after the push, largest "
              "lateral offset %.1f mm, %.4f m/s over 4-6 s\n",
              recovered, 1e3 * lateral, forwardVelocity(r, 4.0, 6.0));
  EXPECT_GE(recovered, 0.0) << "never back within 10%";
  EXPECT_LE(recovered, 2.0);
}

TEST(MpcWalking, BoltWalksForwardInStepsOnItsPointFeet) {
  constexpr double kBoltCommand = 0.1, kBoltCycle = 0.6, kStart = 0.8;  // of bolt_mpc_walk.yaml
  const MpcReport r = run("bolt_mpc_walk.yaml");
  ASSERT_GE(r.executed.q.size(), 501u);
  const double v = forwardVelocity(r, 1.5, 5.0);
  double drift = 0.0;
  for (const Eigen::VectorXd& q : r.executed.q) drift = std::max(drift, std::abs(q[1] - r.executed.q[0][1]));
  const Scenario scenario = loadScenario(kScenarios + "bolt_mpc_walk.yaml");
  const Model& model = *scenario.model;
  const PlanMetrics metrics = computeMetrics(model, r.executed);
  std::printf("bolt walk: %.4f m/s forward over 1.5-5 s (command %.2f), lateral drift %.1f mm, loaded slip %.1f mm, "
              "%d failed updates\n",
              v, kBoltCommand, 1e3 * drift, 1e3 * metrics.loadedSlipDistance, r.failedUpdates);
  EXPECT_NEAR(v, kBoltCommand, 0.15 * kBoltCommand);
  EXPECT_LT(drift, 0.1);
  // The steps: lift-offs of at least 2 cm (shorter open intervals are bounces at touch-down).
  std::vector<LiftOff> steps;
  for (const LiftOff& l : metrics.liftOffs)
    if (l.clearance >= 0.02) steps.push_back(l);
  std::sort(steps.begin(), steps.end(), [](const LiftOff& a, const LiftOff& b) { return a.start < b.start; });
  ASSERT_GE(steps.size(), 14u) << "two feet, seven cycles from 0.8 s";
  EXPECT_NEAR(steps.front().start, kStart, 0.05) << "s: the first step";
  for (std::size_t i = 1; i < steps.size(); ++i) {
    EXPECT_NE(steps[i].contact, steps[i - 1].contact) << "at " << steps[i].start << " s: the feet step in turn";
    EXPECT_NEAR(steps[i].start - steps[i - 1].start, kBoltCycle / 2, 0.1) << "s, at " << steps[i].start << " s";
  }
  // Each foot is set down ahead of where it lifted off, and its steps carry at least 80% of its
  // forward travel: the rest is the slip of touch-downs.
  const double dt = r.executed.dt;
  const std::vector<Matrix3X>& p = r.executed.contactPositions;
  std::vector<double> stepped(model.ncontacts(), 0.0);
  for (const LiftOff& l : steps) {
    const int before = static_cast<int>(std::lround(l.start / dt)), after = static_cast<int>(std::lround(l.end / dt));
    const double advance = p[after](0, l.contact) - p[before](0, l.contact);
    if (l.end < r.duration - dt) {  // not still in the air at the end
      EXPECT_GT(advance, 0.01) << model.contact(l.contact).name << " step at " << l.start << " s [m]";
    }
    stepped[l.contact] += advance;
  }
  for (int f = 0; f < model.ncontacts(); ++f) {
    const double travel = p.back()(0, f) - p.front()(0, f);
    std::printf("bolt walk: %s travelled %.1f mm, %.1f mm of it in steps\n", model.contact(f).name.c_str(), 1e3 * travel,
                1e3 * stepped[f]);
    EXPECT_GT(stepped[f], 0.8 * travel) << model.contact(f).name;
    EXPECT_GT(travel, 0.3) << model.contact(f).name << " [m]";
  }
}

}  // namespace
}  // namespace glissade
