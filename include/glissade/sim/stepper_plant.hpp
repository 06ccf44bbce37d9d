#pragma once
// Our own time stepping (stepper/stepper.hpp) as a plant (sim/plant.hpp): one Stepper step per
// control period, so the control period is the step dt. With the plan's dt and contact options
// and the plan's torques it reproduces the plan (the check of `glissade track --engine internal`).
//
// Input saturation (7) is off: a plant applies the torques it is given, and a plan's `u` are the
// already saturated torques. Contact forces are the step's contact impulses divided by dt.
// The base force (plant.hpp) enters the step as the external generalized force of stepper.hpp,
// computed from the state at the start of the step.
#include "glissade/model/model.hpp"
#include "glissade/sim/plant.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

class StepperPlant final : public Plant {
 public:
  /// A plant of `model` (which must outlive it) stepping with time step `dt` [s] and `contact`.
  /// Starts at the model's nominal pose at rest. Throws std::invalid_argument for a dt <= 0.
  StepperPlant(const Model& model, double dt, const ContactOptions& contact);

  double controlPeriod() const override { return stepper_.options().dt; }
  void reset(const Eigen::Ref<const Eigen::VectorXd>& x) override;
  void setBaseForce(const Vec3& force) override { baseForce_ = force; }
  bool advance(const Eigen::Ref<const Eigen::VectorXd>& tau) override;
  const Eigen::VectorXd& state() const override { return x_; }
  const Matrix3X& contactForces() const override { return contactForces_; }

 private:
  Stepper stepper_;
  StepperData data_;
  Eigen::VectorXd x_, next_;
  Vec3 baseForce_ = Vec3::Zero();  ///< world frame [N]
  Eigen::VectorXd externalForce_;  ///< nv: its generalized force
  Matrix3X contactForces_;
};

}  // namespace glissade
