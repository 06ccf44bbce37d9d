#include "glissade/sim/stepper_plant.hpp"

#include <stdexcept>

#include "glissade/model/state.hpp"

namespace glissade {

namespace {

StepperOptions plantStepperOptions(double dt, const ContactOptions& contact) {
  if (!(dt > 0.0)) throw std::invalid_argument("StepperPlant: dt must be > 0 s");
  StepperOptions o;
  o.dt = dt;
  o.contact = contact;
  o.saturateInputs = false;
  return o;
}

}  // namespace

StepperPlant::StepperPlant(const Model& model, double dt, const ContactOptions& contact)
    : stepper_(model, plantStepperOptions(dt, contact)),
      data_(stepper_.createData()),
      x_(stepper_.nx()),
      next_(stepper_.nx()),
      externalForce_(Eigen::VectorXd::Zero(model.nv())),
      contactForces_(Matrix3X::Zero(3, model.ncontacts())) {
  x_ << model.qNominal(), Eigen::VectorXd::Zero(model.nv());
}

void StepperPlant::reset(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != stepper_.nx()) throw std::invalid_argument("StepperPlant::reset: x has the wrong size");
  x_ = x;
  baseForce_.setZero();
  contactForces_.setZero();
}

bool StepperPlant::advance(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const Model& model = stepper_.model();
  const Vec3 local = baseRotation(x_.head(model.nq())).transpose() * baseForce_;
  externalForce_.head<3>() = local;
  externalForce_.segment<3>(3) = model.body(0).inertia.com.cross(local);
  if (!usable(stepper_.step(data_, x_, tau, next_, &externalForce_))) return false;
  x_ = next_;
  const double dt = stepper_.options().dt;
  for (int i = 0; i < contactForces_.cols(); ++i) contactForces_.col(i) = data_.contacts[i].impulse / dt;
  return true;
}

}  // namespace glissade
