// The contact step on the shipped quadruped against MuJoCo on the same robot, in one run
// (targets: step no slower than mj_step; stepDerivatives <= 5x step and >= 10x faster than
// mjd_transitionFD).
//
// State: the nominal standing pose pressed 1 mm into the ground (all four feet in contact, in
// both engines), zero velocity, gravity-compensating joint torques. Every iteration starts from
// that same state. Both engines step dt = 0.01 s (the plan's time step). MuJoCo gets the MJCF of
// sim/mjcf.hpp with a ground plane, elliptic cones, mu = 0.7 and its other defaults (Newton
// solver, 100 iterations, tolerance 1e-10; MuJoCo warm-starts its solver from the previous
// step, which here is the same state). mjd_transitionFD uses forward differences (eps = 1e-6).
// Counters: contacts (MuJoCo's d->ncon, must be 4), and for ours the feet in contact.
#include <vector>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "bench_robots.hpp"
#include "glissade/model/data.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/sim/mjcf.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "glissade/sim/mujoco_state.hpp"
#include "glissade/stepper/input_saturation.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade::bench {
namespace {

constexpr double kDt = 0.01;
constexpr double kPressed = -0.001;  // [m] base lowered so that every foot sphere penetrates

struct Standing {
  explicit Standing(const Model& m) : x(Eigen::VectorXd::Zero(m.nq() + m.nv())), uHat(m.nu()), u(m.nu()) {
    x.head(m.nq()) = m.qNominal();
    x[2] += kPressed;
    uHat = gravityCompensation(m, x.head(m.nq()), FlatGround(0.0));
    unsaturateInput(uHat, m.effortLimit(), u);
  }
  Eigen::VectorXd x;
  Eigen::VectorXd uHat;  // applied joint torques [N m]
  Eigen::VectorXd u;     // optimizer control whose saturation is uHat
};

StepperOptions stepperOptions() {
  StepperOptions options;
  options.dt = kDt;
  return options;
}

int feetInContact(const StepperData& data) {
  int n = 0;
  for (const ContactState& c : data.contacts) n += c.impulse[2] > 0.0;
  return n;
}

void BM_Step(benchmark::State& state) {
  const Model& m = quadruped();
  const Standing s(m);
  const Stepper stepper(m, stepperOptions());
  StepperData data = stepper.createData();
  Eigen::VectorXd xNext(stepper.nx());
  for (auto _ : state) {
    const StepStatus status = stepper.step(data, s.x, s.u, xNext);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(xNext.data());
  }
  state.counters["contacts"] = feetInContact(data);
}
BENCHMARK(BM_Step);

// The step derivatives' inputs and outputs at the standing state, made before timing.
struct StandingDerivatives {
  explicit StandingDerivatives(const Model& m)
      : standing(m), stepper(m, stepperOptions()), data(stepper.createData()), xNext(stepper.nx()),
        A(stepper.ndx(), stepper.ndx()), B(stepper.ndx(), stepper.nu()) {}
  StepStatus run() { return stepper.stepDerivatives(data, standing.x, standing.u, xNext, A, B); }
  Standing standing;
  Stepper stepper;
  StepperData data;
  Eigen::VectorXd xNext;
  Eigen::MatrixXd A, B;
};

void BM_StepDerivatives(benchmark::State& state) {
  StandingDerivatives d(quadruped());
  for (auto _ : state) {
    const StepStatus status = d.run();
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(d.A.data());
    benchmark::DoNotOptimize(d.B.data());
  }
  state.counters["contacts"] = feetInContact(d.data);
}
BENCHMARK(BM_StepDerivatives);

// The contact outcome's derivatives after a step's (Stepper::contactDerivatives, what the
// friction_power term asks for), at the same standing state; the step derivatives run once before.
void BM_ContactDerivatives(benchmark::State& state) {
  StandingDerivatives d(quadruped());
  d.run();
  for (auto _ : state) {
    d.stepper.contactDerivatives(d.data);
    benchmark::DoNotOptimize(d.data.dImpulse_dx.data());
    benchmark::DoNotOptimize(d.data.dSlipVelocity_du.data());
  }
  state.counters["contacts"] = feetInContact(d.data);
}
BENCHMARK(BM_ContactDerivatives);

// MuJoCo on the generated MJCF of the same robot, starting every step from the standing state.
struct Mujoco {
  explicit Mujoco(const Model& m) : standing(m), model(MujocoModel::fromXml(toMjcf(m, options()), "anymal.xml")) {
    qpos = Eigen::VectorXd::Zero(m.nq());
    qvel = Eigen::VectorXd::Zero(m.nv());
    toMujocoConfiguration(m, standing.x.head(m.nq()), qpos);
    toMujocoVelocity(m, standing.x.head(m.nq()), standing.x.tail(m.nv()), qvel);
    reset();
    mj_forward(model.model(), model.data());
  }
  static MjcfOptions options() {
    MjcfOptions o;
    o.timestep = kDt;
    o.friction = 0.7;
    o.ground = FlatGround(0.0).geometry();
    o.ellipticCones = true;
    return o;
  }
  void reset() {
    mjData* d = model.data();
    const mjModel* mm = model.model();
    for (int i = 0; i < mm->nq; ++i) d->qpos[i] = qpos[i];
    for (int i = 0; i < mm->nv; ++i) d->qvel[i] = qvel[i];
    for (int i = 0; i < mm->nu; ++i) d->ctrl[i] = standing.uHat[i];
  }
  Standing standing;
  MujocoModel model;
  Eigen::VectorXd qpos, qvel;
};

void BM_MujocoStep(benchmark::State& state) {
  Mujoco mj(quadruped());
  for (auto _ : state) {
    mj.reset();
    mj_step(mj.model.model(), mj.model.data());
    benchmark::DoNotOptimize(mj.model.data()->qpos);
  }
  state.counters["contacts"] = mj.model.data()->ncon;
}
BENCHMARK(BM_MujocoStep);

void BM_MujocoTransitionFD(benchmark::State& state) {
  Mujoco mj(quadruped());
  const mjModel* m = mj.model.model();
  const int nx = 2 * m->nv + m->na;
  std::vector<mjtNum> A(static_cast<std::size_t>(nx) * nx), B(static_cast<std::size_t>(nx) * m->nu);
  for (auto _ : state) {
    mj.reset();
    mjd_transitionFD(m, mj.model.data(), 1e-6, 0, A.data(), B.data(), nullptr, nullptr);
    benchmark::DoNotOptimize(A.data());
  }
  mj.reset();
  mj_forward(m, mj.model.data());
  state.counters["contacts"] = mj.model.data()->ncon;
}
BENCHMARK(BM_MujocoTransitionFD)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace glissade::bench
