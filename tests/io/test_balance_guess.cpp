// The balance initial guess (io/optimization.hpp scenarioGuess, solver/feedback_policy.hpp
// regulatorGains): the gravity-compensating controls rolled out with the scenario problem's own
// regulator at the robot resting on its supports (problem/initial_guess.hpp supportState). It
// holds the humanoid on its flat soles, which the joint PD of the gravity-compensating guess
// cannot, and Bolt on its point feet with its own contact coefficients, which a regulator
// linearized at the start itself (every foot at gap 0) cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/model/state.hpp"
#include "glissade/problem/contact_coefficients.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/solver/feedback_policy.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {
namespace {

const std::string kSource = GLISSADE_SOURCE_DIR;

Scenario humanoidStand(const char* guess) {
  return loadScenario(kSource + "/scenarios/stand.yaml",
                      {{"robot", kSource + "/models/humanoid/humanoid.yaml"}, {"initial_guess", guess}});
}

// The largest base position deviation from x0 [m] of the guess' closed-loop rollout, as the
// solver's first rollout does it (u_n = us_n + Ks_n (x_n (-) xs_n)); infinity when a step fails.
double baseDrift(const Scenario& s, const StandingGuess& guess) {
  const Model& m = *s.model;
  const Stepper stepper(m, s.stepper);
  StepperData data = stepper.createData();
  Eigen::VectorXd x = s.x0, next(x.size()), dx(2 * m.nv());
  double drift = 0.0;
  for (int n = 0; n < s.knots; ++n) {
    stateDifference(m, guess.xs[n], x, dx);
    const Eigen::VectorXd u = guess.us[n] + guess.Ks[n] * dx;
    if (!usable(stepper.step(data, x, u, next))) return std::numeric_limits<double>::infinity();
    x = next;
    drift = std::max(drift, (x.head<3>() - s.x0.head<3>()).norm());
  }
  return drift;
}

TEST(BalanceGuess, HoldsTheHumanoidWhereTheJointPdLetsItSink) {
  const Scenario balance = humanoidStand("balance"), pd = humanoidStand("gravity_compensation");
  const StandingGuess b = scenarioGuess(balance), p = scenarioGuess(pd);
  ASSERT_EQ(static_cast<int>(b.Ks.size()), balance.knots);
  // The same controls; the balance guess holds the resting state, the sole corners settled
  // into the ground (0.78 mm here), the PD guess x0; the regulator feeds back the base (the first
  // six tangent columns), the joint PD does not.
  EXPECT_EQ(b.us, p.us);
  const Eigen::VectorXd rest = supportState(*balance.model, balance.stepper, balance.x0);
  EXPECT_EQ(b.xs, std::vector<Eigen::VectorXd>(balance.knots + 1, rest));
  EXPECT_EQ(p.xs, std::vector<Eigen::VectorXd>(balance.knots + 1, balance.x0));
  EXPECT_GT(balance.x0[2] - rest[2], 1e-4);
  EXPECT_LT(balance.x0[2] - rest[2], 2e-3);
  EXPECT_EQ(rest.head<2>(), balance.x0.head<2>());
  EXPECT_EQ(rest.tail(rest.size() - 3), balance.x0.tail(rest.size() - 3));
  EXPECT_GT(b.Ks[0].leftCols(6).norm(), 1.0);
  EXPECT_EQ(p.Ks[0].leftCols(6).norm(), 0.0);
  const double held = baseDrift(balance, b), sunk = baseDrift(pd, p);
  EXPECT_LT(held, 0.005) << "m over 2 s";
  EXPECT_GT(sunk, 0.05) << "m over 2 s";
}

TEST(BalanceGuess, HoldsBoltOnItsOwnContactWhereARegulatorAtGapZeroLetsItRise) {
  const Scenario bolt = loadScenario(kSource + "/scenarios/bolt_side_shift.yaml");
  const ContactCoefficients own = robotContactCoefficients(*bolt.model);
  ASSERT_EQ(bolt.stepper.contact.c3, own.c3);
  ASSERT_LT(bolt.stepper.contact.c3, 1.0) << "kg: a soft contact for the paper's 10 kg";
  const StandingGuess held = scenarioGuess(bolt);
  EXPECT_LT(baseDrift(bolt, held), 0.005) << "m over 2 s";
  // The same regulator linearized and referenced at x0, where both feet are at gap 0: the legs
  // extend with the feet held in the ground, and the rollout runs away.
  StandingGuess atStart = held;
  ASSERT_TRUE(regulatorGains(scenarioProblem(bolt), bolt.x0, held.us.front(), bolt.solver.regularizationMin, atStart.Ks));
  atStart.xs.assign(bolt.knots + 1, bolt.x0);
  EXPECT_GT(baseDrift(bolt, atStart), 0.05) << "m over 2 s";
}

TEST(BalanceGuess, IsTheScenarioKeyBalance) {
  EXPECT_EQ(humanoidStand("balance").initialGuess, InitialGuess::Balance);
  try {
    humanoidStand("lqr");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "initial_guess");
    EXPECT_NE(std::string(e.what()).find("zero, gravity_compensation or balance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glissade
