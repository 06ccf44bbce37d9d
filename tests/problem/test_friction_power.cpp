// The friction power term (problem/terms/friction_power_term.hpp) against finite differences in
// every contact regime, with the regime of every foot asserted, for both friction models: zero
// in the air and sticking, -mu F_n |v_t| on a sliding foot, and a weight in robot units.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/problem/cost_term_check.hpp"
#include "glissade/problem/terms/friction_power_term.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {
namespace {

const Model& anymal() {
  static const Model m = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/anymal.yaml");
  return m;
}

// The nominal pose `height` [m] up (negative: pressed into the ground), with velocity v.
Eigen::VectorXd state(const Model& m, double height, const Eigen::VectorXd& v) {
  Eigen::VectorXd x(m.nq() + m.nv());
  x.head(m.nq()) = m.qNominal();
  x[2] += height;
  x.tail(m.nv()) = v;
  return x;
}

struct Case {
  std::string name;
  Eigen::VectorXd x, u;
  std::vector<ContactRegime> regimes;
};

std::vector<Case> cases(const Model& m) {
  using R = ContactRegime;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(m.nv());
  Eigen::VectorXd torques(m.nu());
  for (int j = 0; j < m.nu(); ++j) torques[j] = 5.0 * std::sin(j);
  Eigen::VectorXd up = still, sideways = still, mixed = still;
  up[2] = 1.0;
  sideways[1] = 2.0;
  mixed[0] = 1.0;
  mixed[2] = -0.1;
  return {{"in the air", state(m, 0.3, up), Eigen::VectorXd::Zero(m.nu()), {R::Separated, R::Separated, R::Separated, R::Separated}},
          {"sticking", state(m, -0.001, still), torques, {R::Stick, R::Stick, R::Stick, R::Stick}},
          {"sliding", state(m, -0.001, sideways), Eigen::VectorXd::Zero(m.nu()), {R::Slide, R::Slide, R::Slide, R::Slide}},
          {"front feet sticking, hind feet sliding", state(m, -0.001, mixed), torques,
           {R::Stick, R::Slide, R::Stick, R::Slide}}};
}

TEST(FrictionPower, MatchesFiniteDifferencesAndThePhysicsInEveryRegime) {
  const Model& m = anymal();
  const double dt = 0.01;
  const auto term = std::make_shared<const FrictionPowerTerm>(m, std::vector<int>{0, 1, 2, 3}, dt);
  const CostEntry entry{"friction power", term, Activation::quadratic(Eigen::VectorXd::Constant(4, 1e-4)), {}};
  for (const FrictionModel friction : {FrictionModel::Relaxed, FrictionModel::Coulomb}) {
    StepperOptions options;
    options.dt = dt;
    options.contact.friction = friction;
    options.contact.qp.tolerance = 1e-14;
    const auto stepper = std::make_shared<const Stepper>(m, options);
    for (const Case& c : cases(m)) {
      const std::string what = c.name + " (" + toString(friction) + ")";
      StepperData data = stepper->createData();
      Eigen::VectorXd next(stepper->nx());
      ASSERT_TRUE(usable(stepper->step(data, c.x, c.u, next))) << what;
      int sliding = 0;
      for (int i = 0; i < m.ncontacts(); ++i) {
        ASSERT_EQ(data.contacts[i].regime.regime, c.regimes[i]) << what << ": foot " << m.contact(i).name;
        const Eigen::Vector2d ft = data.f.segment<2>(3 * i) / dt, vt = data.y.segment<2>(3 * i);
        const double power = ft.dot(vt), fn = data.f[3 * i + 2] / dt;
        if (c.regimes[i] == ContactRegime::Slide) {  // friction opposes sliding at mu F_n
          EXPECT_NEAR(power, -data.mu[i] * fn * vt.norm(), 1e-8 * fn * vt.norm()) << what;
          EXPECT_LT(power, -1.0) << what << ": W";
          ++sliding;
        } else {
          EXPECT_NEAR(power, 0.0, 1e-9) << what;
        }
      }
      const CostTermCheck check = checkCostTerm(stepper, entry, 0.0, c.x, c.u);
      ASSERT_TRUE(check.evaluated) << what;
      if (sliding > 0) EXPECT_GT(check.value, 0.0) << what;
      EXPECT_LT(check.worst(), 1e-6) << what << ": Rx " << check.residualX << ", Ru " << check.residualU << ", lx "
                                     << check.gradientX << ", lu " << check.gradientU << ", Gauss-Newton "
                                     << check.gaussNewton;
    }
  }
}

TEST(FrictionPower, ScenarioKeyTakesContactsAndRobotUnits) {
  const Model& m = anymal();
  const CostTermRegistry registry = CostTermRegistry::builtin();
  const CostTermType* type = registry.find("friction_power");
  ASSERT_NE(type, nullptr);
  const YamlReader yaml("test");
  const Eigen::VectorXd x0 = state(m, 0.0, Eigen::VectorXd::Zero(m.nv()));
  std::vector<ParsedCostTerm> si, robot;
  type->parse(CostParseContext{yaml, m, x0, 1.0, WeightUnits{}, 0.01}, YAML::Load("{weight: 2, contacts: [LF, RH]}"),
              "costs.friction_power", si);
  const WeightUnits units = WeightUnits::robot(m);
  type->parse(CostParseContext{yaml, m, x0, 1.0, units, 0.01}, YAML::Load("{weight: 2}"), "costs.friction_power", robot);
  ASSERT_EQ(si.size(), 1u);
  ASSERT_EQ(robot.size(), 1u);
  EXPECT_EQ(si[0].entry.term->residualSize(), 2);
  EXPECT_EQ(robot[0].entry.term->residualSize(), 4);
  const double unit = units.force * units.linearVelocity;  // m g sqrt(g L) [W]
  EXPECT_NEAR(robot[0].entry.activation.weights()[0], 2.0 / (unit * unit), 1e-15);
  EXPECT_EQ(si[0].entry.activation.weights()[0], 2.0);
  try {
    std::vector<ParsedCostTerm> bad;
    type->parse(CostParseContext{yaml, m, x0, 1.0, WeightUnits{}, 0.01}, YAML::Load("{weight: 2, contacts: [LF, XX]}"),
                "costs.friction_power", bad);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "costs.friction_power.contacts[1]");
  }
}

}  // namespace
}  // namespace glissade
