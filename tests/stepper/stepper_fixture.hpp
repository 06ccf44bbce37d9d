#pragma once
// Models and states for the stepper tests.
#include <string>

#include "glissade/model/model.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade::testing {

/// models/<name>/<name>.yaml of the source tree.
Model shippedRobot(const std::string& name);

/// The quadruped with four more contact points, spheres of 4 cm on its shanks (LF_KNEE, LH_KNEE,
/// RF_KNEE, RH_KNEE, listed after the feet), from a robot YAML written to the temporary directory.
Model anymalWithKnees();

/// A rigid box of `mass` [kg] and side `side` [m] with point contacts (radius 0) at its four lower
/// corners, no joints; gravity `gravity` (tilt it to emulate an inclined plane).
Model box(double mass, double side, const Vec3& gravity = Vec3(0.0, 0.0, -9.81));

/// x = (q, v) with q the model's nominal configuration lifted by `height` [m] and v = 0.
Eigen::VectorXd standingState(const Model& model, double height = 0.0);

/// Stepper options with a cone-solver tolerance tight enough for finite differences.
StepperOptions preciseOptions();

}  // namespace glissade::testing
