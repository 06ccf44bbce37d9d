#include "scenario_checks.hpp"

#include "glissade/problem/terms/state_term.hpp"

#include <cmath>

#include "glissade/contact/cone_projection.hpp"

namespace glissade::testing {

Scenario shippedScenario(const std::string& name, const std::vector<ScenarioOverride>& overrides) {
  return loadScenario(std::string(GLISSADE_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides);
}

void expectPhysicallyConsistent(const Scenario& scenario, const OptimizationOutcome& outcome, double penetration) {
  const Model& model = *scenario.model;
  const Stepper stepper(model, scenario.stepper);
  StepperData data = stepper.createData();
  Eigen::VectorXd x = scenario.x0, next(x.size());
  const Plan& plan = outcome.plan;
  ASSERT_EQ(plan.knots(), scenario.knots);
  for (int n = 0; n < plan.knots(); ++n) {
    ASSERT_TRUE(usable(stepper.step(data, x, outcome.controls[n], next))) << "step " << n;
    x = next;
    ASSERT_EQ(x.head(model.nq()), plan.q[n + 1]) << "step " << n;  // bitwise: the plan is this rollout
    ASSERT_EQ(x.tail(model.nv()), plan.v[n + 1]) << "step " << n;
    for (int i = 0; i < model.ncontacts(); ++i) {
      EXPECT_TRUE(insideCone(data.contacts[i].impulse, scenario.stepper.contact.mu)) << "step " << n << " foot " << i;
      EXPECT_GT(data.contacts[i].gap, -penetration) << "step " << n << " foot " << i;
    }
  }
  // The impulses pass insideCone exactly (above); the reported forces are impulses / dt, so their
  // cone violation is at the rounding level of that division.
  EXPECT_LE(outcome.metrics.maxConeViolation, 1e-12 * model.totalMass() * model.gravity().norm());
  EXPECT_LT(outcome.metrics.maxPenetration, penetration);
}

std::vector<LiftOff> liftOffsOf(const PlanMetrics& metrics, int foot, double clearance) {
  std::vector<LiftOff> out;
  for (const LiftOff& l : metrics.liftOffs)
    if (l.contact == foot && l.clearance >= clearance) out.push_back(l);
  return out;
}

Eigen::VectorXd stateReference(const CostStack& stack, const std::string& name) {
  const int i = stack.find(name);
  if (i < 0) {
    ADD_FAILURE() << "no cost term '" << name << "'";
    return {};
  }
  const auto* term = dynamic_cast<const StateTerm*>(stack.entries()[i].term.get());
  if (!term) {
    ADD_FAILURE() << "cost term '" << name << "' is not a state term";
    return {};
  }
  return term->reference();
}

Eigen::VectorXd termWeights(const CostStack& stack, const std::string& name) {
  const int i = stack.find(name);
  if (i < 0) {
    ADD_FAILURE() << "no cost term '" << name << "'";
    return {};
  }
  return stack.entries()[i].activation.weights();
}

bool hasTimeWindows(const CostStack& stack) {
  for (const CostEntry& e : stack.entries())
    if (!e.windows.empty()) return true;
  return false;
}

double relativeError(double actual, double target) { return std::abs(actual - target) / std::abs(target); }

}  // namespace glissade::testing
