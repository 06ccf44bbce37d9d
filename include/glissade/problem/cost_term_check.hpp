#pragma once
// Finite-difference check of a cost term: the reference every term's derivatives are tested
// against (every registered type gets it from tests/problem; a term of one's own calls it).
//
// At the point (x, u, t) the term is evaluated as a running stage evaluates it (the step from
// (x, u) with `stepper`, then the kinematics the term needs), and compared with central
// differences on the state manifold (numerics/finite_differences.hpp, step h):
//   residualX   Rx against d r / d dx          residualU   Ru against d r / d u
//   gradientX   the term's Gauss-Newton lx against d a(r) / d dx (the cost's gradient)
//   gradientU   lu against d a(r) / d u
//   gaussNewton the term's addGaussNewton() against the dense model formed from its Rx, Ru
//               (lx, lu, lxx, luu, lux; cost_term.hpp)
// A term that does not depend on u is compared with Ru = 0, lu = 0 (the stack never asks it for
// them), so a term that declares so wrongly fails.
// each a relative error (fd::relativeError with floor 1). Points where r or a(r) has a kink
// within h of (x, u) (a bound, a saturation, a clearance reached) give large errors; test on
// random points away from them.
#include <memory>

#include "glissade/problem/cost_stack.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

struct CostTermCheck {
  double residualX = 0.0, residualU = 0.0;
  double gradientX = 0.0, gradientU = 0.0;
  double gaussNewton = 0.0;
  double value = 0.0;  ///< a(r) at the point
  bool evaluated = false;  ///< the step at the point was usable
  double worst() const;
};

CostTermCheck checkCostTerm(const std::shared_ptr<const Stepper>& stepper, const CostEntry& entry, double t,
                            const Eigen::VectorXd& x, const Eigen::VectorXd& u, double h = 1e-6);

}  // namespace glissade
