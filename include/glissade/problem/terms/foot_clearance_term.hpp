#pragma once
// Swing-foot clearance: a contact point that moves horizontally must do so at least a clearance h
// above the ground. Per contact point c (2 residuals each),
//
//   r_c = phi(h - d_c(q)) v_xy,c(q, v),     phi(s) = max(0, s)
//
// with d_c the gap of c's sphere to the ground (contact/ground.hpp) and v_xy,c the world
// horizontal velocity of its centre (rows x, y of J_c v). Its quadratic cost w phi^2 |v_xy|^2
// damps horizontal foot motion near the ground, so a foot lifts before it swings forward instead
// of scuffing or sliding; a foot at rest (v = 0) or higher than h costs nothing. Jacobians:
//   d r_c / d q = phi dv_xy/dq - v_xy phi'(h - d) g_c^T J_c,    d r_c / d v = phi J_c,xy
// (g_c the ground's gap gradient, dv_xy/dq the rows of d(J v)/dq); phi' = 1 where h > d, else 0
// (the cost is C^1 there). No dependence on u.
//
// Scenario key `foot_clearance` (running), one mapping or a list:
//   {clearance: h [m] > 0, weight: w [s^2/m^4] >= 0,
//    contacts: [names] (default: every contact point of the robot),
//    windows: [[t0, t1], ...] [s] (optional), name: (default "foot_clearance")}
#include <vector>

#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term.hpp"

namespace glissade {

class FootClearanceTerm final : public CostTerm {
 public:
  /// Contact points `contacts` (indices, non-empty, each in range) and clearance [m] > 0.
  /// Throws std::invalid_argument otherwise.
  FootClearanceTerm(const Model& model, std::vector<int> contacts, double clearance);

  int residualSize() const override { return 2 * static_cast<int>(contacts_.size()); }
  bool dependsOnControl() const override { return false; }
  StageNeeds needs() const override { return {true, true, true}; }
  void residual(const StagePoint& point, CostTermData& data) const override;
  void jacobians(const StagePoint& point, CostTermData& data) const override;

 private:
  std::vector<int> contacts_;
  double clearance_;
  int nv_;
};

CostTermType footClearanceCostType();

}  // namespace glissade
