#pragma once
// A cost stack: named cost terms (cost_term.hpp), each with its activation and time windows, whose
// sum is a stage's cost (paper eq. 5-6):
//
//   l(x, u, t) = sum over entries e active at t of  a_e( r_e(x, u, t) )
//
// Entries are evaluated in the order they were added. Every entry reports its own value under its
// name (summary.json lists every term by name). A stack is a value: copying it shares the
// (immutable) terms.
#include <memory>
#include <string>
#include <vector>

#include "glissade/problem/activation.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

struct CostEntry {
  std::string name;                       ///< unique within the stack
  std::shared_ptr<const CostTerm> term;   ///< non-null
  Activation activation;                  ///< of the term's residual size
  std::vector<TimeWindow> windows;        ///< absolute time [s]; empty: always active
};

/// Per-thread data of a stack, sized by CostStack::createData.
struct CostStackData {
  std::vector<std::unique_ptr<CostTermData>> terms;
  std::vector<Eigen::VectorXd> gradients, hessians;  ///< activation g, h per entry
  Eigen::VectorXd values;                            ///< per entry, of the last evaluation (0 if inactive)
};

class CostStack {
 public:
  /// Throws std::invalid_argument for an empty or duplicate name, a null term, windows with
  /// start >= end, or an activation whose size is not the term's residual size.
  void add(CostEntry entry);

  const std::vector<CostEntry>& entries() const { return entries_; }
  int size() const { return static_cast<int>(entries_.size()); }
  bool empty() const { return entries_.empty(); }
  /// Index of the entry named `name`, or -1.
  int find(const std::string& name) const;
  /// The union of the entries' needs.
  StageNeeds needs() const;
  /// Whether some entry depends on the control.
  bool dependsOnControl() const;

  CostStackData createData(const Model& model) const;

  /// The cost at `point` (data.values per entry). No allocation.
  double evaluate(const StagePoint& point, CostStackData& data) const;
  /// The cost and its Gauss-Newton model, added into `out`. No allocation.
  double addGaussNewton(const StagePoint& point, CostStackData& data, CostDerivatives& out) const;

 private:
  /// The cost, and with `out` its Gauss-Newton model.
  double accumulate(const StagePoint& point, CostStackData& data, CostDerivatives* out) const;

  std::vector<CostEntry> entries_;
};

}  // namespace glissade
