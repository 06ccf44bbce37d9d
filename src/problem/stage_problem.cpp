#include "glissade/problem/stage_problem.hpp"

#include <algorithm>
#include <stdexcept>

#include "glissade/model/state.hpp"

namespace glissade {

namespace {

const Model& runningModel(const std::vector<std::shared_ptr<const StageModel>>& running) {
  if (running.empty() || !running[0]) throw std::invalid_argument("StageProblem: the horizon needs at least one knot");
  return running[0]->model();
}

std::vector<std::shared_ptr<const StageModel>> uniform(const Model& model, const StepperOptions& stepper,
                                                       CostStack costs, int horizon) {
  if (horizon < 1) throw std::invalid_argument("StageProblem: the horizon needs at least one knot");
  auto stage = std::make_shared<const StageModel>(std::make_shared<const Stepper>(model, stepper), std::move(costs));
  return std::vector<std::shared_ptr<const StageModel>>(horizon, stage);
}

}  // namespace

struct StageProblem::Workspace final : ProblemWorkspace {
  std::vector<StageData> data;  // one per distinct stage model
};

StageProblem::StageProblem(std::vector<std::shared_ptr<const StageModel>> running,
                           std::shared_ptr<const StageModel> terminal)
    : model_(runningModel(running)), running_(std::move(running)), terminal_(std::move(terminal)) {
  if (!terminal_ || !terminal_->terminal()) throw std::invalid_argument("StageProblem: the last stage must be terminal");
  if (&terminal_->model() != &model_) throw std::invalid_argument("StageProblem: every stage must have the same model");
  dt_ = running_[0]->stepper()->options().dt;
  for (const auto& stage : running_) {
    if (!stage || stage->terminal()) throw std::invalid_argument("StageProblem: every knot before the last needs a running stage");
    if (&stage->model() != &model_) throw std::invalid_argument("StageProblem: every stage must have the same model");
    if (stage->stepper()->options().dt != dt_) throw std::invalid_argument("StageProblem: every stage must have the same dt");
  }
  auto indexOf = [&](const StageModel* stage) {
    const auto it = std::find(distinct_.begin(), distinct_.end(), stage);
    if (it != distinct_.end()) return static_cast<int>(it - distinct_.begin());
    distinct_.push_back(stage);
    std::vector<int> parts;
    for (const CostEntry& e : stage->costs().entries()) {
      const auto name = std::find(partNames_.begin(), partNames_.end(), e.name);
      parts.push_back(static_cast<int>(name - partNames_.begin()));
      if (name == partNames_.end()) partNames_.push_back(e.name);
    }
    partOf_.push_back(std::move(parts));
    return static_cast<int>(distinct_.size()) - 1;
  };
  for (const auto& stage : running_) distinctOf_.push_back(indexOf(stage.get()));
  distinctOf_.push_back(indexOf(terminal_.get()));
}

StageProblem::StageProblem(const Model& model, const StepperOptions& stepper, CostStack running, CostStack terminal,
                           int horizon)
    : StageProblem(uniform(model, stepper, std::move(running), horizon),
                   std::make_shared<const StageModel>(model, stepper.contact.ground, std::move(terminal))) {}

const StageModel& StageProblem::stage(int n) const { return n == horizon() ? *terminal_ : *running_[n]; }

std::unique_ptr<ProblemWorkspace> StageProblem::createWorkspace() const {
  auto ws = std::make_unique<Workspace>();
  for (const StageModel* stage : distinct_) ws->data.push_back(stage->createData());
  return ws;
}

void StageProblem::integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const {
  stateIntegrate(model_, x, dx, out);
}

void StageProblem::difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const {
  stateDifference(model_, x0, x1, out);
}

void StageProblem::addParts(int distinct, const StageData& data, VectorRef parts) const {
  const std::vector<int>& partOf = partOf_[distinct];
  for (std::size_t i = 0; i < partOf.size(); ++i) parts[partOf[i]] += data.costs.values[static_cast<Eigen::Index>(i)];
}

bool StageProblem::step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& base,
                        VectorRef xnext, double& cost, VectorRef parts) const {
  const int k = distinctOf_[n];
  StageData& data = static_cast<Workspace&>(base).data[k];
  if (!running_[n]->evaluate(knotTime(n), x, u, data, xnext, cost)) return false;
  addParts(k, data, parts);
  return true;
}

bool StageProblem::terminalCost(const ConstVectorRef& x, ProblemWorkspace& base, double& cost, VectorRef parts) const {
  const int k = distinctOf_.back();
  StageData& data = static_cast<Workspace&>(base).data[k];
  if (!terminal_->evaluateTerminal(knotTime(horizon()), x, data, cost)) return false;
  addParts(k, data, parts);
  return true;
}

bool StageProblem::linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& base,
                             KnotDerivatives& out) const {
  StageData& data = static_cast<Workspace&>(base).data[distinctOf_[n]];
  return running_[n]->linearize(knotTime(n), x, u, data, out);
}

bool StageProblem::linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& base, TerminalDerivatives& out) const {
  StageData& data = static_cast<Workspace&>(base).data[distinctOf_.back()];
  return terminal_->linearizeTerminal(knotTime(horizon()), x, data, out);
}

}  // namespace glissade
