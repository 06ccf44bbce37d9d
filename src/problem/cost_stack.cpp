#include "glissade/problem/cost_stack.hpp"

#include <stdexcept>

namespace glissade {

void CostStack::add(CostEntry entry) {
  const std::string what = "cost term '" + entry.name + "': ";
  if (entry.name.empty()) throw std::invalid_argument("a cost term needs a name");
  if (find(entry.name) >= 0) throw std::invalid_argument(what + "the name is used twice");
  if (!entry.term) throw std::invalid_argument(what + "no term");
  if (entry.activation.size() != entry.term->residualSize())
    throw std::invalid_argument(what + "the activation has " + std::to_string(entry.activation.size()) +
                                " weights for a residual of size " + std::to_string(entry.term->residualSize()));
  for (const TimeWindow& w : entry.windows)
    if (!(w.start < w.end)) throw std::invalid_argument(what + "a time window needs start < end");
  entries_.push_back(std::move(entry));
}

int CostStack::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (entries_[i].name == name) return i;
  return -1;
}

StageNeeds CostStack::needs() const {
  StageNeeds n;
  for (const CostEntry& e : entries_) n |= e.term->needs();
  return n;
}

bool CostStack::dependsOnControl() const {
  for (const CostEntry& e : entries_)
    if (e.term->dependsOnControl()) return true;
  return false;
}

CostStackData CostStack::createData(const Model& model) const {
  CostStackData d;
  for (const CostEntry& e : entries_) {
    d.terms.push_back(e.term->createData(model));
    d.gradients.push_back(Eigen::VectorXd::Zero(e.term->residualSize()));
    d.hessians.push_back(Eigen::VectorXd::Zero(e.term->residualSize()));
  }
  d.values = Eigen::VectorXd::Zero(size());
  return d;
}

double CostStack::evaluate(const StagePoint& point, CostStackData& data) const { return accumulate(point, data, nullptr); }

double CostStack::addGaussNewton(const StagePoint& point, CostStackData& data, CostDerivatives& out) const {
  return accumulate(point, data, &out);
}

double CostStack::accumulate(const StagePoint& point, CostStackData& data, CostDerivatives* out) const {
  double cost = 0.0;
  for (int i = 0; i < size(); ++i) {
    const CostEntry& e = entries_[i];
    data.values[i] = 0.0;
    if (!active(e.windows, point.time)) continue;
    CostTermData& d = *data.terms[i];
    e.term->residual(point, d);
    data.values[i] = out ? e.activation.evaluate(d.r, &data.gradients[i], &data.hessians[i]) : e.activation.evaluate(d.r);
    cost += data.values[i];
    if (out) e.term->addGaussNewton(point, d, data.gradients[i], data.hessians[i], *out);
  }
  return cost;
}

}  // namespace glissade
