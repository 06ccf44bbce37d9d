// The contact step on terrain (contact/terrain.hpp), physically: a block on a real slope (gravity
// vertical, the ground tilted) holds when tan(theta) < mu and slides down at
// g (sin(theta) - mu cos(theta)) with exact Coulomb friction when tan(theta) > mu; a block dropped
// onto a step's tread rests on it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "glissade/contact/flat_ground.hpp"
#include "glissade/contact/terrain.hpp"
#include "glissade/stepper/stepper.hpp"
#include "stepper_fixture.hpp"

namespace glissade {
namespace {

constexpr double kSide = 0.2;  // [m]

std::shared_ptr<const Ground> slope(double theta) {
  GroundGeometry g;
  g.planes.push_back({Vec3::Zero(), Vec3(-std::sin(theta), 0.0, std::cos(theta))});
  return std::make_shared<const Terrain>(g);
}

// The box resting on the slope through the origin that rises along +x, its bottom on the plane.
Eigen::VectorXd onSlope(const Model& box, double theta) {
  Eigen::VectorXd x = testing::standingState(box);
  const Vec3 n(-std::sin(theta), 0.0, std::cos(theta));
  x.head<3>() = 0.5 * kSide * n;
  x.segment<4>(3) << 0.0, std::sin(-0.5 * theta), 0.0, std::cos(-0.5 * theta);
  return x;
}

// Distance travelled down the slope from the start [m] at 0.5, 1 and 1.5 s, and the largest
// cone violation and penetration on the way.
struct SlopeRun {
  double s[3] = {0, 0, 0};
  double maxPenetration = 0.0;
  bool inCones = true;
};

SlopeRun slide(double theta, double mu) {
  const Model box = testing::box(1.0, kSide);
  StepperOptions options;
  options.contact.ground = slope(theta);
  options.contact.mu = mu;
  options.contact.friction = FrictionModel::Coulomb;
  const Stepper stepper(box, options);
  StepperData data = stepper.createData();
  Eigen::VectorXd x = onSlope(box, theta), next(x.size());
  const Vec3 start = x.head<3>(), down(-std::cos(theta), 0.0, -std::sin(theta));
  const Eigen::VectorXd u(0);
  SlopeRun run;
  for (int n = 1; n <= 150; ++n) {
    EXPECT_TRUE(usable(stepper.step(data, x, u, next))) << "step " << n;
    x = next;
    for (const ContactState& c : data.contacts) {  // the cone about the contact normal (world impulses)
      const double normal = c.impulse.dot(c.normal);
      run.inCones = run.inCones && (c.impulse - normal * c.normal).norm() <= mu * normal * (1.0 + 1e-9) + 1e-15;
    }
    run.maxPenetration = std::max(run.maxPenetration, -data.gaps.minCoeff());
    if (n % 50 == 0) run.s[n / 50 - 1] = (x.head<3>() - start).dot(down);
  }
  return run;
}

TEST(TerrainPhysics, BlockOnASlopeHoldsBelowTheFrictionAngle) {
  for (const double degrees : {10.0, 20.0}) {
    const double theta = degrees * M_PI / 180.0, mu = 1.2 * std::tan(theta);
    const SlopeRun r = slide(theta, mu);
    EXPECT_TRUE(r.inCones) << degrees;
    EXPECT_LT(std::abs(r.s[2]), 1e-4) << degrees << " deg: the block crept";
    EXPECT_LT(std::abs(r.s[2] - r.s[1]), 1e-9) << degrees << " deg: still moving after 1 s";
    EXPECT_LT(r.maxPenetration, 1e-3) << degrees;
  }
}

TEST(TerrainPhysics, BlockSlidesDownASlopeAtCoulombAcceleration) {
  for (const double degrees : {20.0, 35.0})
    for (const double ratio : {0.3, 0.8}) {  // mu = ratio tan(theta)
      const double theta = degrees * M_PI / 180.0, mu = ratio * std::tan(theta);
      const SlopeRun r = slide(theta, mu);
      const double expected = 9.81 * (std::sin(theta) - mu * std::cos(theta));
      // Second difference of the positions at 0.5, 1 and 1.5 s: exact for a constant acceleration.
      const double a = (r.s[2] - 2.0 * r.s[1] + r.s[0]) / 0.25;
      RecordProperty("acceleration / g (sin - mu cos), " + std::to_string(degrees) + " deg, mu " + std::to_string(mu),
                     std::to_string(a / expected));
      EXPECT_NEAR(a, expected, 0.01 * expected) << degrees << " deg, mu " << mu;
      EXPECT_GT(r.s[0], 0.0);
      EXPECT_TRUE(r.inCones);
      EXPECT_LT(r.maxPenetration, 1e-3);
    }
}

// A block dropped onto a tread moves exactly as one dropped onto flat ground at the tread's height:
// away from the tread's edges the box's distance is that of its top face.
TEST(TerrainPhysics, BlockDroppedOnATreadFallsAsOnFlatGroundAtItsHeight) {
  const Model box = testing::box(1.0, kSide);
  GroundGeometry g;
  g.planes.push_back({Vec3::Zero(), Vec3::UnitZ()});
  g.boxes.push_back({Vec3(0.5, 0.0, 0.075), Vec3(0.3, 0.5, 0.075), 0.0});  // a 15 cm step from x = 0.2
  StepperOptions onStep, onFlat;
  onStep.contact.ground = std::make_shared<const Terrain>(g);
  onFlat.contact.ground = std::make_shared<const FlatGround>(0.15);
  const Stepper step(box, onStep), flat(box, onFlat);
  StepperData stepData = step.createData(), flatData = flat.createData();
  Eigen::VectorXd x = testing::standingState(box, 0.25), y = x, next(x.size());
  x[0] = y[0] = 0.45;
  const Eigen::VectorXd u(0);
  double largest = 0.0;
  for (int n = 0; n < 400; ++n) {
    ASSERT_TRUE(usable(step.step(stepData, x, u, next)));
    x = next;
    ASSERT_TRUE(usable(flat.step(flatData, y, u, next)));
    y = next;
    largest = std::max(largest, (x - y).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(largest, 1e-12);
  EXPECT_NEAR(x[2], 0.15 + 0.5 * kSide, 1e-3);  // resting on the tread, 15 cm up
  EXPECT_LT(x.tail(box.nv()).norm(), 1e-6);
}

}  // namespace
}  // namespace glissade
