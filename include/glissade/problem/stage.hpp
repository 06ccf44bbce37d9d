#pragma once
// A stage of the optimal control problem: one knot n at absolute time t_n.
//
//   running stage   x_{n+1} = f(x_n, u_n) (the contact step, stepper.hpp) and the cost
//                   l_n = costs(x_n, u_n, t_n)
//   terminal stage  the final cost l_N = costs(x_N, t_N) (no step; terms must not depend on u)
//
// Evaluation order (what a cost term may rely on): the step from (x, u) into data.step (running),
// then, once for all terms and only as far as the terms active at t_n need it (StageNeeds), the
// kinematics of the knot's configuration q_n into data.kinematics, then the terms in their
// stack's order.
// Linearization: the step's exact derivatives (A, B) and the stack's Gauss-Newton model.
//
// A StageModel is immutable and may serve several knots (every running knot of a scenario shares
// one); StageData is its per-thread data. Nothing allocates once the data exists.
#include <memory>
#include <optional>

#include "glissade/problem/cost_stack.hpp"
#include "glissade/problem/shooting_problem.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

struct StageData {
  std::optional<StepperData> step;  ///< running stages: the step's outputs (stepper.hpp)
  StageKinematics kinematics;       ///< at the knot's configuration (cost_term.hpp)
  CostStackData costs;              ///< per-term data; costs.values: the last value of every term
  Eigen::VectorXd xnext;            ///< nx: the step's result during linearization
  Eigen::VectorXd emptyVector;      ///< the terminal stage's (absent) control
  Eigen::MatrixXd emptyMatrix;
};

class StageModel {
 public:
  using ConstVectorRef = ShootingProblem::ConstVectorRef;
  using VectorRef = ShootingProblem::VectorRef;

  /// A running stage with the step of `stepper` (non-null). Throws std::invalid_argument for a
  /// null stepper.
  StageModel(std::shared_ptr<const Stepper> stepper, CostStack costs);
  /// The terminal stage of `model` (which must outlive it) on `ground` (for terms that need ground
  /// frames). Throws std::invalid_argument when a term depends on the control or ground is null.
  StageModel(const Model& model, std::shared_ptr<const Ground> ground, CostStack costs);

  bool terminal() const { return !stepper_; }
  const Model& model() const { return model_; }
  /// The step (null for the terminal stage).
  const Stepper* stepper() const { return stepper_.get(); }
  const CostStack& costs() const { return costs_; }

  StageData createData() const;

  /// Running: xnext = f(x, u) and cost = l(x, u, t). False on numerical failure (a step that is
  /// not usable, a non-finite cost).
  bool evaluate(double t, const ConstVectorRef& x, const ConstVectorRef& u, StageData& data, VectorRef xnext,
                double& cost) const;
  /// Running: the step derivatives into out.A, out.B and the cost model into the rest of `out`.
  bool linearize(double t, const ConstVectorRef& x, const ConstVectorRef& u, StageData& data,
                 KnotDerivatives& out) const;
  /// Terminal: cost = l_N(x, t).
  bool evaluateTerminal(double t, const ConstVectorRef& x, StageData& data, double& cost) const;
  bool linearizeTerminal(double t, const ConstVectorRef& x, StageData& data, TerminalDerivatives& out) const;

 private:
  /// What the terms active at t need (empty at once when no term needs anything).
  StageNeeds activeNeeds(double t) const;
  /// Fills data.kinematics at q = x.head(nq) as the terms active at t need it.
  void computeKinematics(double t, const ConstVectorRef& x, StageData& data) const;

  const Model& model_;
  std::shared_ptr<const Stepper> stepper_;
  std::shared_ptr<const Ground> ground_;
  CostStack costs_;
  StageNeeds needs_;
};

}  // namespace glissade
