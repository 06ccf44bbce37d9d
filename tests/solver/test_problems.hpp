#pragma once
// Problems for the solver tests and a finite-difference check of a problem's linearization.
#include <Eigen/Geometry>

#include "glissade/problem/shooting_problem.hpp"

namespace glissade::testing {

/// Damped pendulum, x = (theta [rad], omega [rad/s]), u = torque [N m], semi-implicit Euler:
///   omega+ = omega + dt (-(g/l) sin theta - b omega + u / (m l^2)),  theta+ = theta + dt omega+.
/// Cost: 1/2 r u^2 per knot ("torque"), 1/2 w ((theta - pi)^2 + omega^2) at the end ("terminal").
class PendulumProblem final : public VectorSpaceProblem {
 public:
  double m = 1.0, l = 1.0, g = 9.81, b = 0.1, dt = 0.02;
  double r = 0.01, w = 1000.0;
  int N = 150;

  int nx() const override { return 2; }
  int nu() const override { return 1; }
  int horizon() const override { return N; }
  int costPartCount() const override { return 2; }
  std::string costPartName(int part) const override { return part == 0 ? "torque" : "terminal"; }
  std::unique_ptr<ProblemWorkspace> createWorkspace() const override;
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const override;
};

/// Free rigid body in SO(3): x = (unit quaternion q (x, y, z, w) body -> world, body angular
/// velocity omega [rad/s]), nx = 7, ndx = 6 with tangent (dtheta (right, body frame), domega);
/// u = body torque [N m]. Euler's equation, then the rotation:
///   omega+ = omega + dt I^-1 (u - omega x I omega),  q+ = q Exp(dt omega+).
/// Cost: 1/2 r |u|^2 + 1/2 v |omega|^2 per knot ("effort"); at the end ("terminal")
/// 1/2 wR |Log(q_target^-1 q)|^2 + 1/2 wW |omega|^2 with its Gauss-Newton Hessian.
class RigidBodyProblem final : public ShootingProblem {
 public:
  RigidBodyProblem();

  Eigen::Vector3d inertia{0.5, 1.0, 1.5};  ///< principal moments [kg m^2]
  Eigen::Quaterniond target;
  double dt = 0.02, r = 0.01, v = 0.01, wR = 1000.0, wW = 100.0;
  int N = 100;

  int nx() const override { return 7; }
  int ndx() const override { return 6; }
  int nu() const override { return 3; }
  int horizon() const override { return N; }
  int costPartCount() const override { return 2; }
  std::string costPartName(int part) const override { return part == 0 ? "effort" : "terminal"; }
  std::unique_ptr<ProblemWorkspace> createWorkspace() const override;
  void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const override;
  void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const override;
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const override;

  /// Orientation error Log(q_target^-1 q) of a state [rad].
  Eigen::Vector3d attitudeError(const ConstVectorRef& x) const;
  /// A state with orientation q and angular velocity omega.
  static Eigen::VectorXd state(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega);
};

/// The scalar problems below: x and u in R, one cost part "cost", the terminal cost 1/2 x^2.
class ScalarProblem : public VectorSpaceProblem {
 public:
  int nx() const final { return 1; }
  int nu() const final { return 1; }
  int costPartCount() const final { return 1; }
  std::string costPartName(int) const final { return "cost"; }
  std::unique_ptr<ProblemWorkspace> createWorkspace() const final;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const final;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const final;
};

/// Scalar integrator x+ = x + 0.1 u with the nonconvex cost 1/4 u^4 - 1/2 u^2 + 1/2 x^2 per knot,
/// linearized with the exact Hessian l_uu = 3 u^2 - 1 (negative near u = 0, so the first
/// factorizations fail).
class DoubleWellProblem final : public ScalarProblem {
 public:
  int N = 5;

  int horizon() const override { return N; }
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
};

/// Scalar integrator x+ = x + u over one knot with the non-smooth cost |u - target| + 1/2 x^2,
/// linearized with the subgradient sign(u - target) and a unit l_uu: the model overshoots the
/// kink, so the accepted steps shrink towards it until none decreases the cost at any
/// regularization (a minimum of a non-smooth cost, where iLQR's steps stop moving).
class KinkProblem final : public ScalarProblem {
 public:
  double target = 0.3;

  int horizon() const override { return 1; }
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
};

/// Wraps a problem and makes it fail numerically for large controls: step() fails when
/// |u|_inf > stepLimit, linearize() when |u|_inf > linearizeLimit. A failure either returns false
/// or (silentNaN) returns true with a NaN in the output, which the solver must detect itself.
/// With invertGradient, linearize() reports the negated cost gradient: a model that predicts a
/// decrease where the cost rises, so no step passes the line search although every rollout is valid.
class FailingProblem final : public ShootingProblem {
 public:
  FailingProblem(const ShootingProblem& inner, double stepLimit, double linearizeLimit, bool silentNaN,
                 bool invertGradient = false)
      : inner_(inner),
        stepLimit_(stepLimit),
        linearizeLimit_(linearizeLimit),
        silentNaN_(silentNaN),
        invertGradient_(invertGradient) {}

  int nx() const override { return inner_.nx(); }
  int ndx() const override { return inner_.ndx(); }
  int nu() const override { return inner_.nu(); }
  int horizon() const override { return inner_.horizon(); }
  int costPartCount() const override { return inner_.costPartCount(); }
  std::string costPartName(int part) const override { return inner_.costPartName(part); }
  std::unique_ptr<ProblemWorkspace> createWorkspace() const override { return inner_.createWorkspace(); }
  void integrate(const ConstVectorRef& x, const ConstVectorRef& dx, VectorRef out) const override {
    inner_.integrate(x, dx, out);
  }
  void difference(const ConstVectorRef& x0, const ConstVectorRef& x1, VectorRef out) const override {
    inner_.difference(x0, x1, out);
  }
  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const override {
    return inner_.terminalCost(x, ws, cost, parts);
  }
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const override {
    return inner_.linearizeTerminal(x, ws, out);
  }

 private:
  const ShootingProblem& inner_;
  double stepLimit_, linearizeLimit_;
  bool silentNaN_, invertGradient_;
};

/// Central finite differences of knot n on the problem's manifold, step h:
///   A e_i = ((f(x (+) h e_i, u) (-) f0) - (f(x (+) -h e_i, u) (-) f0)) / 2h, f0 = f(x, u),
/// likewise B, lx, lu. Fills only those first-order fields. Returns false if an evaluation fails.
bool finiteDifferenceKnot(const ShootingProblem& problem, int n, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          ProblemWorkspace& ws, KnotDerivatives& out, double h = 1e-6);
/// Gradient lx of the terminal cost by central differences on the manifold.
bool finiteDifferenceTerminal(const ShootingProblem& problem, const Eigen::VectorXd& x, ProblemWorkspace& ws,
                              TerminalDerivatives& out, double h = 1e-6);

}  // namespace glissade::testing
