#pragma once
// Shared checks of optimized scenario plans (acceptance tests of issues 4 and 5).
#include <string>

#include <gtest/gtest.h>

#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"

namespace glissade::testing {

/// Loads scenarios/<name>.yaml of the source tree.
Scenario shippedScenario(const std::string& name, const std::vector<ScenarioOverride>& overrides = {});

/// Physical consistency of a plan: re-simulating its controls with the scenario's stepper
/// reproduces its states exactly, every force is in its cone, penetration stays below `penetration`.
void expectPhysicallyConsistent(const Scenario& scenario, const OptimizationOutcome& outcome, double penetration = 5e-3);

/// Lift-offs of `foot` whose clearance is at least `clearance` [m].
std::vector<LiftOff> liftOffsOf(const PlanMetrics& metrics, int foot, double clearance);

/// The reference of the state term named `name` in `stack` (fails the test when there is none).
Eigen::VectorXd stateReference(const CostStack& stack, const std::string& name);
/// The activation weights of the entry named `name` in `stack`.
Eigen::VectorXd termWeights(const CostStack& stack, const std::string& name);
/// Whether some entry of `stack` has time windows (a gait hint).
bool hasTimeWindows(const CostStack& stack);

/// Relative error |actual - target| / |target|.
double relativeError(double actual, double target);

}  // namespace glissade::testing
