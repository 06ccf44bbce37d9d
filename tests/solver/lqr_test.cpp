// The solver against closed-form answers on linear-quadratic problems.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <Eigen/LU>

#include "glissade/solver/feedback_policy.hpp"
#include "glissade/solver/ilqr.hpp"
#include "glissade/solver/linear_quadratic_problem.hpp"
#include "glissade/solver/riccati.hpp"
#include "test_problems.hpp"

namespace glissade {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Trajectory {
  std::vector<VectorXd> xs, us;
};

// Direct solution of the KKT system of the whole trajectory:
//   minimize 1/2 z^T H z + g^T z  subject to  C z = d,   z = (x_1 .. x_N, u_0 .. u_{N-1}),
// with the dynamics x_{n+1} - A_n x_n - B_n u_n = c_n as the rows of C (x_0 is data).
Trajectory solveKkt(const LinearQuadraticProblem& p, const VectorXd& x0) {
  const int nx = p.nx(), nu = p.nu(), N = p.horizon();
  const int nz = N * (nx + nu), nc = N * nx;
  auto xi = [&](int n) { return (n - 1) * nx; };  // n >= 1
  auto ui = [&](int n) { return N * nx + n * nu; };
  MatrixXd H = MatrixXd::Zero(nz, nz), C = MatrixXd::Zero(nc, nz);
  VectorXd g = VectorXd::Zero(nz), d = VectorXd::Zero(nc);
  for (int n = 0; n < N; ++n) {
    const LinearQuadraticProblem::Knot& k = p.knots[n];
    H.block(ui(n), ui(n), nu, nu) += k.R;
    g.segment(ui(n), nu) += k.r;
    if (n == 0) {
      g.segment(ui(0), nu) += k.S * x0;
      d.segment(0, nx) = k.c + k.A * x0;
    } else {
      H.block(xi(n), xi(n), nx, nx) += k.Q;
      H.block(ui(n), xi(n), nu, nx) += k.S;
      H.block(xi(n), ui(n), nx, nu) += k.S.transpose();
      g.segment(xi(n), nx) += k.q;
      C.block(n * nx, xi(n), nx, nx) = -k.A;
      d.segment(n * nx, nx) = k.c;
    }
    C.block(n * nx, xi(n + 1), nx, nx).setIdentity();
    C.block(n * nx, ui(n), nx, nu) = -k.B;
  }
  H.block(xi(N), xi(N), nx, nx) += p.terminal.Q;
  g.segment(xi(N), nx) += p.terminal.q;

  MatrixXd kkt = MatrixXd::Zero(nz + nc, nz + nc);
  kkt.topLeftCorner(nz, nz) = H;
  kkt.topRightCorner(nz, nc) = C.transpose();
  kkt.bottomLeftCorner(nc, nz) = C;
  VectorXd rhs(nz + nc);
  rhs << -g, d;
  const VectorXd z = kkt.fullPivLu().solve(rhs);
  EXPECT_LT((kkt * z - rhs).norm(), 1e-10 * rhs.norm());

  Trajectory t;
  t.xs.push_back(x0);
  for (int n = 1; n <= N; ++n) t.xs.push_back(z.segment(xi(n), nx));
  for (int n = 0; n < N; ++n) t.us.push_back(z.segment(ui(n), nu));
  return t;
}

// max_n |a_n - b_n|_inf / max_n |b_n|_inf
double relativeError(std::span<const VectorXd> a, std::span<const VectorXd> b) {
  double error = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < b.size(); ++n) {
    error = std::max(error, (a[n] - b[n]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, b[n].lpNorm<Eigen::Infinity>());
  }
  return error / scale;
}

std::vector<VectorXd> randomControls(int nu, int N, std::uint32_t seed, double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, scale);
  std::vector<VectorXd> us(N, VectorXd::Zero(nu));
  for (VectorXd& u : us)
    for (int i = 0; i < nu; ++i) u[i] = normal(rng);
  return us;
}

VectorXd randomState(int nx, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  VectorXd x(nx);
  for (int i = 0; i < nx; ++i) x[i] = normal(rng);
  return x;
}

SolverOptions exactOptions(int threads) {
  SolverOptions o;
  o.threads = threads;
  o.regularizationInitial = 0.0;  // the pure Riccati step
  return o;
}

TEST(LqrTest, OneIterationReachesTheKktOptimumFromAnyControls) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const LinearQuadraticProblem p = LinearQuadraticProblem::random(6, 3, 20, seed);
    const VectorXd x0 = randomState(6, seed + 100);
    const Trajectory kkt = solveKkt(p, x0);
    for (int threads : {1, 2}) {
      SolverOptions o = exactOptions(threads);
      o.maxIterations = 1;
      IlqrSolver solver(p, o);
      const std::vector<VectorXd> guess = randomControls(3, 20, seed + 200, 5.0);
      EXPECT_EQ(solver.solve(x0, {guess}), SolverStatus::IterationLimit);
      ASSERT_EQ(solver.iterations().size(), 1u);
      EXPECT_EQ(solver.iterations()[0].stepSize, 1.0);
      EXPECT_GT(solver.iterations()[0].actualDecrease, 0.0);
      EXPECT_LT(relativeError(solver.us(), kkt.us), 1e-9) << "seed " << seed << " threads " << threads;
      EXPECT_LT(relativeError(solver.xs(), kkt.xs), 1e-9) << "seed " << seed << " threads " << threads;
      EXPECT_EQ(solver.xs()[0], x0);
    }
  }
}

TEST(LqrTest, SecondIterationStopsOnTheExpectedDecrease) {
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(5, 2, 15, 4);
  SolverOptions o = exactOptions(2);
  o.maxIterations = 10;
  IlqrSolver solver(p, o);
  EXPECT_EQ(solver.solve(randomState(5, 5), {randomControls(2, 15, 6, 1.0)}), SolverStatus::ConvergedExpectedDecrease);
  ASSERT_EQ(solver.iterations().size(), 2u);
  EXPECT_EQ(solver.iterations()[1].stepSize, 0.0);
  EXPECT_LE(solver.iterations()[1].expectedFullStepDecrease, 1e-12 * std::abs(solver.cost()));
}

TEST(LqrTest, PredictedDecreaseEqualsActualDecreaseForEveryStepSize) {
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(6, 3, 25, 7);
  const VectorXd x0 = randomState(6, 8);
  const std::vector<VectorXd> guess = randomControls(3, 25, 9, 3.0);
  for (double alpha : {1.0, 0.6, 0.25, 0.05}) {
    SolverOptions o = exactOptions(1);
    o.maxIterations = 1;
    o.maxStepSize = alpha;
    IlqrSolver solver(p, o);
    solver.solve(x0, {guess});
    const IterationStatistics& s = solver.iterations()[0];
    ASSERT_EQ(s.stepSize, alpha);
    EXPECT_EQ(s.regularization, 0.0);
    EXPECT_GT(s.actualDecrease, 0.0);
    EXPECT_NEAR(s.expectedDecrease, s.actualDecrease, 1e-10 * s.actualDecrease) << "alpha " << alpha;
    EXPECT_EQ(s.expectedDecrease, s.expectedFullStepDecrease);  // alpha is the first trial here
  }
}

TEST(LqrTest, CostPartsAddUpToTheCost) {
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(4, 2, 10, 10);
  IlqrSolver solver(p, exactOptions(1));
  solver.solve(randomState(4, 11), {randomControls(2, 10, 12, 1.0)});
  ASSERT_EQ(solver.costParts().size(), 2);
  EXPECT_EQ(p.costPartName(0), "running");
  EXPECT_EQ(p.costPartName(1), "terminal");
  EXPECT_NEAR(solver.costParts().sum(), solver.cost(), 1e-12 * std::abs(solver.cost()));
  for (const IterationStatistics& s : solver.iterations())
    EXPECT_NEAR(s.costParts.sum(), s.cost, 1e-12 * std::abs(s.cost));
  EXPECT_NE(solver.costParts()[0], 0.0);
  EXPECT_NE(solver.costParts()[1], 0.0);
}

TEST(LqrTest, FactorizationFailureIsReportedAtItsKnotWithZeroGains) {
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(4, 2, 6, 13);
  const int failing = 3;
  std::vector<KnotDerivatives> knots(6, KnotDerivatives(4, 2));
  TerminalDerivatives terminal(4);
  auto ws = p.createWorkspace();
  const VectorXd x = VectorXd::Zero(4), u = VectorXd::Zero(2);
  for (int n = 0; n < 6; ++n) p.linearize(n, x, u, *ws, knots[n]);
  p.linearizeTerminal(x, *ws, terminal);
  knots[failing].luu = -100.0 * MatrixXd::Identity(2, 2);

  std::vector<VectorXd> ks(6, VectorXd::Ones(2));
  std::vector<MatrixXd> Ks(6, MatrixXd::Ones(2, 4));
  RiccatiWorkspace riccati(4, 2);
  const RiccatiResult bad = riccatiBackwardPass(knots, terminal, 1e-9, riccati, ks, Ks);
  EXPECT_FALSE(bad.success);
  EXPECT_EQ(bad.failedKnot, failing);
  EXPECT_TRUE(ks[failing].isZero(0.0));
  EXPECT_TRUE(Ks[failing].isZero(0.0));
  EXPECT_TRUE(ks[failing - 1].isOnes(0.0));  // the pass stopped there

  const RiccatiResult good = riccatiBackwardPass(knots, terminal, 1e3, riccati, ks, Ks);
  EXPECT_TRUE(good.success);
  EXPECT_EQ(good.failedKnot, -1);
  EXPECT_LT(good.gradient, 0.0);
}

TEST(LqrTest, FiniteDifferencesReproduceTheExactLinearization) {
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(5, 3, 4, 14);
  auto ws = p.createWorkspace();
  const VectorXd x = randomState(5, 15), u = randomState(3, 16);
  KnotDerivatives exact(5, 3), fd(5, 3);
  p.linearize(2, x, u, *ws, exact);
  ASSERT_TRUE(testing::finiteDifferenceKnot(p, 2, x, u, *ws, fd));
  EXPECT_LT((fd.A - exact.A).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_LT((fd.B - exact.B).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_LT((fd.lx - exact.lx).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_LT((fd.lu - exact.lu).lpNorm<Eigen::Infinity>(), 1e-7);
  TerminalDerivatives exactN(5), fdN(5);
  p.linearizeTerminal(x, *ws, exactN);
  ASSERT_TRUE(testing::finiteDifferenceTerminal(p, x, *ws, fdN));
  EXPECT_LT((fdN.lx - exactN.lx).lpNorm<Eigen::Infinity>(), 1e-7);
}

// The textbook LQR recursion with the cross term S (u^T S x): the optimal gains K_n of the problem.
std::vector<MatrixXd> lqrGains(const LinearQuadraticProblem& p) {
  const int N = p.horizon();
  std::vector<MatrixXd> K(N);
  MatrixXd P = p.terminal.Q;
  for (int n = N - 1; n >= 0; --n) {
    const LinearQuadraticProblem::Knot& k = p.knots[n];
    const MatrixXd H = k.R + k.B.transpose() * P * k.B, G = k.S + k.B.transpose() * P * k.A;
    K[n] = -H.fullPivLu().solve(G);
    P = k.Q + k.A.transpose() * P * k.A + G.transpose() * K[n];
    P = 0.5 * (P + P.transpose()).eval();
  }
  return K;
}

TEST(LqrTest, ThePolicyAtTheSolutionIsTheLqrPolicyAndSolvesEveryOtherStart) {
  const int nx = 6, nu = 3, N = 20;
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(nx, nu, N, 7);
  const VectorXd x0 = randomState(nx, 8);
  for (int threads : {1, 2}) {
    SolverOptions o = exactOptions(threads);
    o.maxIterations = 5;
    IlqrSolver solver(p, o);
    ASSERT_TRUE(converged(solver.solve(x0, {randomControls(nu, N, 9, 1.0)})));
    ASSERT_TRUE(solver.computePolicy(0.0));
    const std::vector<MatrixXd> exact = lqrGains(p);
    for (int n = 0; n < N; ++n)
      EXPECT_LT((solver.Ks()[n] - exact[n]).lpNorm<Eigen::Infinity>(), 1e-9 * exact[n].lpNorm<Eigen::Infinity>())
          << "knot " << n;
    // The policy u = us + K (x - xs) from another start is the optimum from that start (the KKT
    // solution): the law of solver/feedback_policy.hpp at every knot.
    const FeedbackPolicy policy{{solver.xs().begin(), solver.xs().end()},
                                {solver.us().begin(), solver.us().end()},
                                {solver.Ks().begin(), solver.Ks().end()}};
    FeedbackLaw law(p);
    const VectorXd start = x0 + randomState(nx, 10);
    const Trajectory optimum = solveKkt(p, start);
    std::vector<VectorXd> xs{start}, us;
    for (int n = 0; n < N; ++n) {
      VectorXd u(nu);
      law.control(policy, n, xs.back(), u);
      const LinearQuadraticProblem::Knot& k = p.knots[n];
      us.push_back(u);
      xs.push_back(k.A * xs.back() + k.B * u + k.c);
    }
    EXPECT_LT(relativeError(us, optimum.us), 1e-9);
    EXPECT_LT(relativeError(xs, optimum.xs), 1e-9);
  }
  // A regularized policy is softer; the solver's own mu does not change.
  IlqrSolver solver(p, exactOptions(1));
  solver.solve(x0, {randomControls(nu, N, 9, 1.0)});
  const double mu = solver.regularization();
  ASSERT_TRUE(solver.computePolicy(1e3));
  EXPECT_EQ(solver.regularization(), mu);
  EXPECT_LT(solver.Ks()[0].norm(), 0.1 * lqrGains(p)[0].norm());
  EXPECT_THROW(solver.computePolicy(-1.0), std::invalid_argument);
}

TEST(LqrTest, TheRegulatorGainsAreTheLqrGainsAtAnyPoint) {
  // A linear-quadratic problem has the same quadratic model everywhere: the regulator about any
  // constant trajectory is the LQR.
  const LinearQuadraticProblem p = LinearQuadraticProblem::random(5, 2, 15, 11);
  const std::vector<MatrixXd> exact = lqrGains(p);
  for (std::uint32_t seed : {12u, 13u}) {
    std::vector<MatrixXd> Ks;
    ASSERT_TRUE(regulatorGains(p, randomState(5, seed), randomState(2, seed + 1), 0.0, Ks));
    ASSERT_EQ(Ks.size(), exact.size());
    for (std::size_t n = 0; n < Ks.size(); ++n)
      EXPECT_LT((Ks[n] - exact[n]).lpNorm<Eigen::Infinity>(), 1e-9 * exact[n].lpNorm<Eigen::Infinity>()) << "knot " << n;
  }
  // A problem whose control Hessian is not positive definite has no regulator: zero gains.
  LinearQuadraticProblem indefinite = p;
  for (LinearQuadraticProblem::Knot& k : indefinite.knots) k.R = -MatrixXd::Identity(2, 2) * 100.0;
  std::vector<MatrixXd> Ks;
  EXPECT_FALSE(regulatorGains(indefinite, randomState(5, 14), randomState(2, 15), 0.0, Ks));
  ASSERT_EQ(Ks.size(), exact.size());
  for (const MatrixXd& K : Ks) EXPECT_EQ(K.norm(), 0.0);
}

}  // namespace
}  // namespace glissade
