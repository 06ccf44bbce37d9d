#pragma once
// A time-varying linear-quadratic problem on R^nx: the exact model the Riccati recursion solves,
// used to test the solver against closed-form answers and to benchmark it.
//
//   x_{n+1} = A_n x_n + B_n u_n + c_n
//   l_n(x, u) = 1/2 x^T Q_n x + 1/2 u^T R_n u + u^T S_n x + q_n^T x + r_n^T u
//   l_N(x)    = 1/2 x^T Q_N x + q_N^T x
//
// Dimensions: A_n nx x nx, B_n nx x nu, S_n nu x nx; Q_n, R_n, Q_N symmetric. The problem is
// convex when every [Q_n S_n^T; S_n R_n] is positive semidefinite, R_n positive definite and
// Q_N positive semidefinite. Cost parts: "running" (all l_n) and "terminal" (l_N).
// The matrices are public data: change them between solves, never during one.
#include <cstdint>
#include <vector>

#include "glissade/problem/shooting_problem.hpp"

namespace glissade {

class LinearQuadraticProblem final : public VectorSpaceProblem {
 public:
  struct Knot {
    Eigen::MatrixXd A, B;     ///< nx x nx, nx x nu
    Eigen::VectorXd c;        ///< nx
    Eigen::MatrixXd Q, R, S;  ///< nx x nx, nu x nu, nu x nx
    Eigen::VectorXd q, r;     ///< nx, nu
  };
  struct Terminal {
    Eigen::MatrixXd Q;  ///< nx x nx
    Eigen::VectorXd q;  ///< nx
  };

  /// All matrices and vectors zero.
  LinearQuadraticProblem(int nx, int nu, int horizon);

  /// A random convex instance: A_n = 0.95 x (random orthogonal matrix), so the open-loop system is
  /// stable and oscillatory; B_n, c_n, q_n, r_n, q_N Gaussian (B_n scaled by 1/sqrt(nx));
  /// [Q_n S_n^T; S_n R_n] = G^T G / (nx + nu) + 0.1 I with G Gaussian, Q_N likewise.
  static LinearQuadraticProblem random(int nx, int nu, int horizon, std::uint32_t seed);

  std::vector<Knot> knots;  ///< N entries
  Terminal terminal;

  int nx() const override { return nx_; }
  int nu() const override { return nu_; }
  int horizon() const override { return static_cast<int>(knots.size()); }
  int costPartCount() const override { return 2; }
  std::string costPartName(int part) const override;
  std::unique_ptr<ProblemWorkspace> createWorkspace() const override;

  bool step(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws, VectorRef xnext,
            double& cost, VectorRef parts) const override;
  bool terminalCost(const ConstVectorRef& x, ProblemWorkspace& ws, double& cost, VectorRef parts) const override;
  bool linearize(int n, const ConstVectorRef& x, const ConstVectorRef& u, ProblemWorkspace& ws,
                 KnotDerivatives& out) const override;
  bool linearizeTerminal(const ConstVectorRef& x, ProblemWorkspace& ws, TerminalDerivatives& out) const override;

 private:
  int nx_;
  int nu_;
};

}  // namespace glissade
