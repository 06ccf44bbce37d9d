#include "glissade/problem/stage.hpp"

#include <cmath>
#include <stdexcept>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/kinematics_derivatives.hpp"

namespace glissade {

namespace {

const std::shared_ptr<const Stepper>& requireStepper(const std::shared_ptr<const Stepper>& stepper) {
  if (!stepper) throw std::invalid_argument("StageModel: a running stage needs a stepper");
  return stepper;
}

}  // namespace

StageModel::StageModel(std::shared_ptr<const Stepper> stepper, CostStack costs)
    : model_(requireStepper(stepper)->model()),
      stepper_(std::move(stepper)),
      ground_(stepper_->options().contact.ground),
      costs_(std::move(costs)),
      needs_(costs_.needs()) {
  if (!ground_) throw std::invalid_argument("StageModel: the stepper has no ground");
}

StageModel::StageModel(const Model& model, std::shared_ptr<const Ground> ground, CostStack costs)
    : model_(model), ground_(std::move(ground)), costs_(std::move(costs)), needs_(costs_.needs()) {
  if (!ground_) throw std::invalid_argument("StageModel: the terminal stage needs a ground");
  for (const CostEntry& e : costs_.entries())
    if (e.term->dependsOnControl())
      throw std::invalid_argument("cost term '" + e.name + "' depends on the control: it cannot be a terminal cost");
}

StageData StageModel::createData() const {
  StageData d{stepper_ ? std::optional<StepperData>(stepper_->createData()) : std::nullopt,
              StageKinematics(model_),
              costs_.createData(model_),
              Eigen::VectorXd::Zero(model_.nq() + model_.nv()),
              Eigen::VectorXd(),
              Eigen::MatrixXd()};
  return d;
}

StageNeeds StageModel::activeNeeds(double t) const {
  StageNeeds needs;
  if (!needs_.any() && !needs_.stepContactDerivatives) return needs;
  for (const CostEntry& e : costs_.entries())
    if (active(e.windows, t)) needs |= e.term->needs();
  return needs;
}

void StageModel::computeKinematics(double t, const ConstVectorRef& x, StageData& data) const {
  if (!needs_.any()) return;
  const StageNeeds needs = activeNeeds(t);
  if (!needs.any()) return;
  StageKinematics& k = data.kinematics;
  forwardKinematics(model_, k.data, x.head(model_.nq()));
  contactKinematics(model_, k.data);
  if (needs.contactVelocities) {
    const auto v = x.tail(model_.nv());
    k.contactVelocity.noalias() = k.data.contactJacobian * v;
    contactVelocityDerivative(model_, k.data, v);
  }
  if (needs.contactFrames) contactFrames(model_, k.data, *ground_, k.frames);
}

bool StageModel::evaluate(double t, const ConstVectorRef& x, const ConstVectorRef& u, StageData& data, VectorRef xnext,
                          double& cost) const {
  if (!usable(stepper_->step(*data.step, x, u, xnext))) return false;
  computeKinematics(t, x, data);
  const StagePoint point{t, x, u, &*data.step, data.kinematics, model_};
  cost = costs_.evaluate(point, data.costs);
  return std::isfinite(cost);
}

bool StageModel::linearize(double t, const ConstVectorRef& x, const ConstVectorRef& u, StageData& data,
                           KnotDerivatives& out) const {
  if (!usable(stepper_->stepDerivatives(*data.step, x, u, data.xnext, out.A, out.B))) return false;
  if (needs_.stepContactDerivatives && activeNeeds(t).stepContactDerivatives) stepper_->contactDerivatives(*data.step);
  out.lx.setZero();
  out.lu.setZero();
  out.lxx.setZero();
  out.luu.setZero();
  out.lux.setZero();
  computeKinematics(t, x, data);
  const StagePoint point{t, x, u, &*data.step, data.kinematics, model_};
  CostDerivatives d{out.lx, out.lu, out.lxx, out.luu, out.lux};
  costs_.addGaussNewton(point, data.costs, d);
  return out.allFinite();
}

bool StageModel::evaluateTerminal(double t, const ConstVectorRef& x, StageData& data, double& cost) const {
  computeKinematics(t, x, data);
  const Eigen::Ref<const Eigen::VectorXd> u(data.emptyVector);
  const StagePoint point{t, x, u, nullptr, data.kinematics, model_};
  cost = costs_.evaluate(point, data.costs);
  return std::isfinite(cost);
}

bool StageModel::linearizeTerminal(double t, const ConstVectorRef& x, StageData& data, TerminalDerivatives& out) const {
  out.lx.setZero();
  out.lxx.setZero();
  computeKinematics(t, x, data);
  const Eigen::Ref<const Eigen::VectorXd> u(data.emptyVector);
  const StagePoint point{t, x, u, nullptr, data.kinematics, model_};
  CostDerivatives d{out.lx, data.emptyVector, out.lxx, data.emptyMatrix, data.emptyMatrix};
  costs_.addGaussNewton(point, data.costs, d);
  return out.allFinite();
}

}  // namespace glissade
