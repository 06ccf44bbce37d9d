// problem/plan.hpp: the cone violation of a plan's metrics measures each contact against its own
// Coulomb coefficient, from the plan's ground (a friction patch under the quadruped's front feet).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "glissade/contact/flat_ground.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/problem/plan.hpp"
#include "glissade/stepper/stepper.hpp"
#include "patch_ground.hpp"

namespace glissade {
namespace {

// Twenty steps of the quadruped moving forward and down onto the ground, its front feet (x > 0)
// loaded and sliding when they are on ice (mu 0.2).
Plan forwardOnto(const Model& model, std::shared_ptr<const Ground> ground) {
  StepperOptions options;
  options.contact.ground = std::move(ground);
  const Stepper stepper(model, options);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model.nq() + model.nv());
  x.head(model.nq()) = model.qNominal();
  x[2] -= 0.001;
  x[model.nq() + 0] = 0.3;
  x[model.nq() + 2] = -0.2;
  return rolloutPlan(stepper, x, std::vector<Eigen::VectorXd>(20, Eigen::VectorXd::Zero(model.nu())));
}

TEST(PlanMetrics, ConeViolationUsesEachContactsCoefficient) {
  const Model model = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/anymal.yaml");
  const double weight = model.totalMass() * model.gravity().norm();
  const auto ice = std::make_shared<const testing::PatchGround>(0.0, 0.0, 0.2);
  // Planned on the patch: every force is in its own contact's cone.
  const Plan onIce = forwardOnto(model, ice);
  for (const StepStatus s : onIce.status) ASSERT_TRUE(usable(s));
  EXPECT_LE(computeMetrics(model, onIce).maxConeViolation, 1e-12 * weight);
  // The plan records the coefficient each contact had: the patch's under the front feet, the
  // ground's under the hind feet.
  ASSERT_EQ(onIce.friction.size(), onIce.u.size());
  for (const Eigen::VectorXd& mu : onIce.friction) {
    EXPECT_EQ(mu[0], 0.2);
    EXPECT_EQ(mu[2], 0.2);
    EXPECT_EQ(mu[1], 0.7);
    EXPECT_EQ(mu[3], 0.7);
  }
  // Planned on uniform ground (mu 0.7): the front feet take more friction than ice allows. Read
  // with the patch's coefficients, the same forces leave the front feet's cones; with the uniform
  // ground's they do not.
  Plan uniform = forwardOnto(model, std::make_shared<const FlatGround>(0.0));
  EXPECT_LE(computeMetrics(model, uniform).maxConeViolation, 1e-12 * weight);
  double excess = 0.0;  // the largest |F_t| - 0.2 F_n of a front foot [N]
  for (int n = 0; n < uniform.knots(); ++n)
    for (const int i : {0, 2}) {
      const Vec3 F = uniform.contactForces[n].col(i);
      excess = std::max(excess, std::hypot(F.x(), F.y()) - 0.2 * F.z());
    }
  ASSERT_GT(excess, 0.01 * weight);
  uniform.friction = onIce.friction;
  EXPECT_NEAR(computeMetrics(model, uniform).maxConeViolation, excess, 1e-9 * weight);
}

}  // namespace
}  // namespace glissade
