#pragma once
// The optimal control problem as stages (stage.hpp): one running stage per knot n < N (the contact
// step of Algorithm 1 and a cost stack) and a terminal stage, exposed to the solver as a
// ShootingProblem (paper II-B, problem (3)-(4)). State x = (q, v) (nx = nq + nv, ndx = 2 nv),
// control u (nu) before saturation (7).
//
// Knot n is evaluated at absolute time t_n = startTime() + n dt (dt: the stages' common time step);
// the terminal stage at t_N. Cost parts: one per term name, in order of first appearance over the
// running stages and then the terminal stage; a name used in several stages (the running
// "regularization" of every knot) is one part, the sum over those stages.
//
// Stages may be shared between knots (one StageModel for every running knot is the usual case);
// each thread's workspace holds one StageData per distinct StageModel.
#include <memory>
#include <string>
#include <vector>

#include "glissade/problem/stage.hpp"

namespace glissade {

class StageProblem final : public ShootingProblem {
 public:
  /// `running`: N >= 1 non-null running stages of one model with one time step; `terminal`: a
  /// terminal stage of that model. Throws std::invalid_argument otherwise.
  StageProblem(std::vector<std::shared_ptr<const StageModel>> running, std::shared_ptr<const StageModel> terminal);
  /// The usual problem: the step of `stepper` with the costs `running` at each of `horizon` knots,
  /// and `terminal` at the end (on the stepper's ground).
  StageProblem(const Model& model, const StepperOptions& stepper, CostStack running, CostStack terminal, int horizon);

  int nx() const override { return model_.nq() + model_.nv(); }
  int ndx() const override { return 2 * model_.nv(); }
  int nu() const override { return model_.nu(); }
  int horizon() const override { return static_cast<int>(running_.size()); }
  int costPartCount() const override { return static_cast<int>(partNames_.size()); }
  std::string costPartName(int part) const override { return partNames_[part]; }
  double timeStep() const override { return dt_; }

  std::unique_ptr<ProblemWorkspace> createWorkspace() const override;
  void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const override;
  void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const override;
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const override;

  const Model& model() const { return model_; }
  /// Running stage n < N, or the terminal stage for n == N.
  const StageModel& stage(int n) const;
  /// The step of running stage n < N.
  const Stepper& stepper(int n = 0) const { return *running_[n]->stepper(); }
  double dt() const { return dt_; }
  /// Absolute time of knot n [s].
  double time(int n) const { return knotTime(n); }

 private:
  struct Workspace;
  /// Adds the stage's term values into `parts`.
  void addParts(int distinct, const StageData& data, VectorRef parts) const;

  const Model& model_;
  std::vector<std::shared_ptr<const StageModel>> running_;
  std::shared_ptr<const StageModel> terminal_;
  double dt_ = 0.0;
  std::vector<const StageModel*> distinct_;  ///< the distinct stage models; the terminal one last
  std::vector<int> distinctOf_;              ///< N + 1: index into distinct_ of every knot's stage
  std::vector<std::vector<int>> partOf_;     ///< per distinct stage: part index of every entry
  std::vector<std::string> partNames_;
};

}  // namespace glissade
