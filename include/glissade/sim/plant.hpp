#pragma once
// A simulated robot driven by joint torques held constant over fixed control periods: what the
// tracking controller (sim/tracking.hpp) runs against. Two implementations: MujocoPlant (an
// independent physics engine, sim/mujoco_plant.hpp) and StepperPlant (our own time stepping,
// sim/stepper_plant.hpp, to check the controller and the conversions against the plan itself).
//
// States are glissade states x = (q, v) (model/state.hpp); torques are joint torques in
// glissade's joint order [N m, or N for prismatic joints]. A plant applies the torques it is
// given: clipping at the effort limits is the controller's business.
//
// External base force (a disturbance, e.g. the push of `glissade mpc`): a world-frame force F [N]
// acting at the centre of mass of the base body (the base link's own COM, not the robot's),
// held from setBaseForce() until the next call or reset(). Both plants apply it at that point:
// MuJoCo's xfrc_applied acts at the body's COM; the stepper plant adds the generalized force of F
// at that point, (R^T F, c x R^T F, 0) with c the base COM in the base frame (model/state.hpp).
#include <Eigen/Core>

#include "glissade/model/spatial.hpp"

namespace glissade {

class Plant {
 public:
  virtual ~Plant() = default;

  /// Duration of one advance() [s].
  virtual double controlPeriod() const = 0;
  /// Sets the state to x = (q, v) and the base force to zero; the time starts again from 0.
  virtual void reset(const Eigen::Ref<const Eigen::VectorXd>& x) = 0;
  /// Sets the external force on the base (world frame [N], at the base body's COM), held until changed.
  virtual void setBaseForce(const Vec3& force) = 0;
  /// Applies `tau` (nu) for one control period. Returns false when the simulation broke down
  /// (non-finite or diverging state); state() and contactForces() are then meaningless.
  virtual bool advance(const Eigen::Ref<const Eigen::VectorXd>& tau) = 0;
  /// The current state x = (q, v).
  virtual const Eigen::VectorXd& state() const = 0;
  /// Ground force on each contact point averaged over the last control period, world frame [N] (3 x nc).
  virtual const Matrix3X& contactForces() const = 0;
};

}  // namespace glissade
