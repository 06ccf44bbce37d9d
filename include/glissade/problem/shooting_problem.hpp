#pragma once
// A discrete-time optimal control problem on a manifold, as seen by the single-shooting solver
// (paper II-B, problem (3)-(4) without the inequality constraints, which the stepper handles by
// the input transform (7)):
//
//   minimize over u_0..u_{N-1}   J = sum_{n<N} l_n(x_n, u_n) + l_N(x_N)
//   subject to                   x_{n+1} = f_n(x_n, u_n),   x_0 given.
//
// Dimensions: the state x has nx coordinates and a tangent space of dimension ndx; u has nu.
// Deviations are dx = x1 (-) x0 (difference), and x (+) dx (integrate) is the retraction, e.g. a
// unit quaternion updated by Exp on the right. Every derivative is taken in the tangent space:
//   A  = d f/d dx  (ndx x ndx): f(x (+) dx, u) (-) f(x, u) = A dx + o(|dx|)
//   B  = d f/d u   (ndx x nu)
//   lx = d l/d dx  (ndx), lu (nu); lxx (ndx x ndx), luu (nu x nu), lux (nu x ndx)
// The second-order terms are the problem's quadratic model of the cost (Gauss-Newton or exact);
// they must be symmetric where square. The solver never needs second derivatives of f (iLQR).
//
// Threads: the solver calls step/linearize of different knots concurrently, each thread with its
// own workspace from createWorkspace(). Implementations must therefore be thread-safe in their
// const methods, must give results that depend only on their arguments (not on a workspace's
// history: this is what makes solutions bit-identical for any thread count), must not throw, and
// should not allocate (the solver's no-allocation guarantee extends only as far as the problem's).
//
// Numerical failure (NaN, a failed inner solve, ...) is reported by returning false. The solver
// additionally treats any non-finite output as a failure.
//
// Named cost parts: costPartCount() scalar parts whose sum is the cost (e.g. "regularization",
// "goal", "terminal"). step() and terminalCost() ADD their parts into `parts`; the solver reports
// the parts of every iteration's trajectory.
//
// Absolute time: knot n lies at startTime() + n timeStep() [s]. A time-varying problem evaluates
// its knot n at that time (time windows of cost terms, schedules); the receding-horizon controller
// advances the start time by the knots it shifts (mpc/mpc.hpp). The solver itself does not use
// time. The start time may change only between solves, never during one.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "glissade/model/state_manifold.hpp"

namespace glissade {

/// Per-thread scratch memory of a problem. Problems derive from it and cast back in their methods.
class ProblemWorkspace {
 public:
  virtual ~ProblemWorkspace() = default;
};

/// Linearization of knot n < N. Sized by the constructor; linearize() overwrites every field.
struct KnotDerivatives {
  KnotDerivatives(int ndx, int nu);

  Eigen::MatrixXd A;    ///< ndx x ndx: d x_{n+1} / d x_n
  Eigen::MatrixXd B;    ///< ndx x nu:  d x_{n+1} / d u_n
  Eigen::VectorXd lx;   ///< ndx
  Eigen::VectorXd lu;   ///< nu
  Eigen::MatrixXd lxx;  ///< ndx x ndx, symmetric
  Eigen::MatrixXd luu;  ///< nu x nu, symmetric
  Eigen::MatrixXd lux;  ///< nu x ndx

  bool allFinite() const;
};

/// Quadratic model of the terminal cost l_N.
struct TerminalDerivatives {
  explicit TerminalDerivatives(int ndx);

  Eigen::VectorXd lx;   ///< ndx
  Eigen::MatrixXd lxx;  ///< ndx x ndx, symmetric

  bool allFinite() const;
};

/// The state manifold's nx, ndx, integrate and difference (model/state_manifold.hpp) plus the
/// stages: dynamics, costs and their derivatives.
class ShootingProblem : public StateManifold {
 public:
  virtual int nu() const = 0;
  /// N: number of controls; the trajectory has N + 1 states.
  virtual int horizon() const = 0;

  virtual int costPartCount() const = 0;
  virtual std::string costPartName(int part) const = 0;

  /// Duration of one knot [s] (> 0). Discrete-time problems without a physical time may keep the
  /// default: one unit per knot.
  virtual double timeStep() const { return 1.0; }
  /// Absolute time of knot 0 [s] (default 0).
  double startTime() const { return startTime_; }
  /// Sets the absolute time of knot 0; `t0` must be finite (std::invalid_argument otherwise).
  void setStartTime(double t0);

  /// Scratch memory for one thread.
  virtual std::unique_ptr<ProblemWorkspace> createWorkspace() const = 0;

  /// Knot n: xnext = f_n(x, u) and cost = l_n(x, u); l_n's parts are added into `parts`.
  /// `xnext` never aliases `x`. Returns false on numerical failure.
  virtual bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
                    double& cost, VectorRef parts) const = 0;
  /// cost = l_N(x); its parts are added into `parts`. Returns false on numerical failure.
  virtual bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const = 0;

  /// Derivatives of knot n at (x, u). Returns false on numerical failure.
  virtual bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                         KnotDerivatives& out) const = 0;
  virtual bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const = 0;

 protected:
  /// Absolute time of knot n.
  double knotTime(int n) const { return startTime_ + n * timeStep(); }

 private:
  double startTime_ = 0.0;
};

/// A problem whose state space is R^nx: ndx = nx, x (+) dx = x + dx, x1 (-) x0 = x1 - x0.
class VectorSpaceProblem : public ShootingProblem {
 public:
  int ndx() const final { return nx(); }
  void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const final;
  void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const final;
};

}  // namespace glissade
