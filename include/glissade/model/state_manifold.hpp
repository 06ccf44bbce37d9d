#pragma once
// The state space as a manifold: what a feedback law or a solver needs of a state x, its size nx,
// the size ndx of its tangent space and the two group operations
//   out = x (+) dx    (integrate: move x along the tangent vector dx)
//   out = x1 (-) x0   (difference: the tangent vector that moves x0 to x1, x0 (+) out = x1).
// Shooting problems (problem/shooting_problem.hpp) are state manifolds; RobotStateManifold is a
// robot's x = (q, v) with q on the robot's configuration manifold (model/state.hpp), for code that
// has a robot and no problem (executing a plan's feedback policy, sim/tracking.hpp).
#include <Eigen/Core>

#include "glissade/model/model.hpp"

namespace glissade {

class StateManifold {
 public:
  using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
  using VectorRef = Eigen::Ref<Eigen::VectorXd>;

  virtual ~StateManifold() = default;

  virtual int nx() const = 0;
  virtual int ndx() const = 0;
  /// out = x (+) dx. `out` never aliases `x`.
  virtual void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const = 0;
  /// out = x1 (-) x0.
  virtual void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const = 0;
};

/// x = (q, v) of `model` (nx = nq + nv, ndx = 2 nv): stateIntegrate and stateDifference. Keeps a
/// reference to the model.
class RobotStateManifold final : public StateManifold {
 public:
  explicit RobotStateManifold(const Model& model) : model_(model) {}
  int nx() const override { return model_.nq() + model_.nv(); }
  int ndx() const override { return 2 * model_.nv(); }
  void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const override;
  void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const override;

 private:
  const Model& model_;
};

}  // namespace glissade
