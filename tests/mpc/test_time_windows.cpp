// A time-windowed cost term under MPC (scenarios/side_shift.yaml, in MuJoCo): the window
// [1.5, 2.5) s is in absolute time, so the robot stands still until the window enters the 0.5 s
// receding horizon at 1.0 s, then shifts its base to the left and holds it there while the window
// lasts, and comes back after it.
#include <gtest/gtest.h>

#include <cstdio>

#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc_simulation.hpp"

namespace glissade {
namespace {

TEST(MpcTimeWindows, BaseShiftFollowsTheWindowInAbsoluteTime) {
  const Scenario s = loadScenario(std::string(GLISSADE_SOURCE_DIR) + "/scenarios/side_shift.yaml");
  const MpcReport r = runMpc(s, {});
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.failedUpdates, 0);
  const double y0 = s.x0[1], horizon = s.horizon, start = 1.5, end = 2.5;
  double before = 0.0, entered = 0.0, held = 1.0, heldMax = 0.0, after = 0.0;
  for (std::size_t k = 0; k < r.executed.q.size(); ++k) {
    const double t = k * r.updatePeriod, y = r.executed.q[k][1] - y0;
    if (t <= start - horizon + 1e-9) before = std::max(before, std::abs(y));  // the window beyond the horizon
    if (t <= start - horizon + 0.25 + 1e-9) entered = y;                     // 0.25 s after it entered
    if (t >= 2.0 && t < end) {                                               // the second half of the window
      held = std::min(held, y);
      heldMax = std::max(heldMax, y);
    }
    if (t >= 4.5) after = std::max(after, std::abs(y));
  }
  std::printf("side shift: |y| until the window enters the horizon <= %.2f mm, %.1f mm 0.25 s later, "
              "held at %.1f-%.1f mm, after 4.5 s <= %.1f mm\n",
              1e3 * before, 1e3 * entered, 1e3 * held, 1e3 * heldMax, 1e3 * after);
  EXPECT_LT(before, 0.001);
  EXPECT_GT(entered, 0.01);
  EXPECT_GT(held, 0.05);
  EXPECT_LT(heldMax, 0.1);
  EXPECT_LT(after, 0.01);
}

}  // namespace
}  // namespace glissade
