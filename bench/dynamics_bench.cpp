// Rigid-body algorithms on the shipped quadruped: RNEA and its analytic derivatives in one run
// (target: derivatives <= 4x RNEA, each pair with and without foot forces), also from the
// configuration, plus the other kernels of a contact step.
#include <random>

#include <benchmark/benchmark.h>

#include "bench_robots.hpp"
#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/kinematics_derivatives.hpp"
#include "glissade/dynamics/mass_matrix_factorization.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/dynamics/rnea_derivatives.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/state.hpp"

namespace glissade::bench {
namespace {

struct Inputs {
  explicit Inputs(const Model& m) : data(m.createData()) {
    std::mt19937 rng(0);
    std::normal_distribution<double> n(0.0, 1.0);
    q = randomConfiguration(m, rng);
    v = Eigen::VectorXd::NullaryExpr(m.nv(), [&] { return n(rng); });
    a = Eigen::VectorXd::NullaryExpr(m.nv(), [&] { return n(rng); });
    F = Eigen::VectorXd::NullaryExpr(3 * m.ncontacts(), [&] { return 50.0 * n(rng); });
    forwardKinematics(m, data, q);
    contactKinematics(m, data);
    crba(m, data);
  }
  Data data;
  Eigen::VectorXd q, v, a, F;
};

void BM_ForwardKinematics(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  for (auto _ : state) {
    forwardKinematics(m, in.data, in.q);
    benchmark::DoNotOptimize(in.data.J.data());
  }
}
BENCHMARK(BM_ForwardKinematics);

// RNEA and its derivatives, with the ground forces on the four feet or without them.
void rneaKernel(const Model& m, Inputs& in, bool feet) {
  if (feet)
    rnea(m, in.data, in.v, in.a, in.F);
  else
    rnea(m, in.data, in.v, in.a);
}
void rneaDerivativesKernel(const Model& m, Inputs& in, bool feet) {
  if (feet)
    rneaDerivatives(m, in.data, in.v, in.a, in.F);
  else
    rneaDerivatives(m, in.data, in.v, in.a);
}

// Argument foot_forces: 0 without, 1 with.
void BM_Rnea(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  const bool feet = state.range(0) != 0;
  for (auto _ : state) {
    rneaKernel(m, in, feet);
    benchmark::DoNotOptimize(in.data.tau.data());
  }
}
BENCHMARK(BM_Rnea)->ArgName("foot_forces")->Arg(0)->Arg(1);

void BM_RneaDerivatives(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  const bool feet = state.range(0) != 0;
  for (auto _ : state) {
    rneaDerivativesKernel(m, in, feet);
    benchmark::DoNotOptimize(in.data.dtau_dq.data());
  }
}
BENCHMARK(BM_RneaDerivatives)->ArgName("foot_forces")->Arg(0)->Arg(1);

// The same pairs from the configuration, kinematics included (the scope of Pinocchio's rnea and
// computeRNEADerivatives, which compute the joint placements themselves); with foot forces, foot
// kinematics too.
void kinematics(const Model& m, Inputs& in, bool feet) {
  forwardKinematics(m, in.data, in.q);
  if (feet) contactKinematics(m, in.data);
}

void BM_RneaFromConfiguration(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  const bool feet = state.range(0) != 0;
  for (auto _ : state) {
    kinematics(m, in, feet);
    rneaKernel(m, in, feet);
    benchmark::DoNotOptimize(in.data.tau.data());
  }
}
BENCHMARK(BM_RneaFromConfiguration)->ArgName("foot_forces")->Arg(0)->Arg(1);

void BM_RneaDerivativesFromConfiguration(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  const bool feet = state.range(0) != 0;
  for (auto _ : state) {
    kinematics(m, in, feet);
    rneaDerivativesKernel(m, in, feet);
    benchmark::DoNotOptimize(in.data.dtau_dq.data());
  }
}
BENCHMARK(BM_RneaDerivativesFromConfiguration)->ArgName("foot_forces")->Arg(0)->Arg(1);

void BM_FootVelocityDerivative(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  for (auto _ : state) {
    contactVelocityDerivative(m, in.data, in.v);
    benchmark::DoNotOptimize(in.data.dContactVelocity_dq.data());
  }
}
BENCHMARK(BM_FootVelocityDerivative);

void BM_Crba(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  for (auto _ : state) {
    crba(m, in.data);
    benchmark::DoNotOptimize(in.data.M.data());
  }
}
BENCHMARK(BM_Crba);

void BM_FactorizeAndSolveMassMatrix(benchmark::State& state) {
  const Model& m = quadruped();
  Inputs in(m);
  Eigen::VectorXd b = in.v;
  for (auto _ : state) {
    factorizeMassMatrix(m, in.data);
    b = in.v;
    solveMassMatrix(m, in.data, b);
    benchmark::DoNotOptimize(b.data());
  }
}
BENCHMARK(BM_FactorizeAndSolveMassMatrix);

}  // namespace
}  // namespace glissade::bench
