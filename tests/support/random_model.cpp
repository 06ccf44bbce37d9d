#include "random_model.hpp"

#include <string>

namespace glissade::testing {

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

static Inertia randomInertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(0.2, 5.0), side(0.05, 0.5), com(-0.2, 0.2);
  const double m = mass(rng), a = side(rng), b = side(rng), c = side(rng);
  const Vec3 principal(m / 12.0 * (b * b + c * c), m / 12.0 * (a * a + c * c), m / 12.0 * (a * a + b * b));
  const Mat3 R = randomRotation(rng);
  return {m, Vec3(com(rng), com(rng), com(rng)), R * principal.asDiagonal() * R.transpose()};
}

Model randomModel(std::mt19937& rng, const RandomModelOptions& options) {
  std::uniform_int_distribution<int> count(options.minBodies, options.maxBodies);
  std::uniform_real_distribution<double> unit(0.0, 1.0), offset(-0.4, 0.4);
  std::normal_distribution<double> n(0.0, 1.0);
  ModelSpec spec;
  spec.name = "random";
  const int nb = count(rng);
  spec.bodies.resize(nb);
  for (int i = 0; i < nb; ++i) {
    BodySpec& b = spec.bodies[i];
    b.name = "body" + std::to_string(i);
    b.inertia = randomInertia(rng);
    if (i == 0) continue;
    b.parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    b.jointName = "joint" + std::to_string(i);
    b.jointType = unit(rng) < options.prismaticProbability ? JointType::Prismatic : JointType::Revolute;
    b.axis = Vec3(n(rng), n(rng), n(rng)).normalized();
    b.placement.R = randomRotation(rng);
    b.placement.p = Vec3(offset(rng), offset(rng), offset(rng));
  }
  const int nu = nb - 1;
  spec.effortLimit = Eigen::VectorXd::Constant(nu, 50.0);
  spec.velocityLimit = Eigen::VectorXd::Constant(nu, 10.0);
  spec.positionLower = Eigen::VectorXd::Constant(nu, -3.0);
  spec.positionUpper = Eigen::VectorXd::Constant(nu, 3.0);
  spec.qNominal = Eigen::VectorXd::Zero(7 + nu);
  spec.qNominal[6] = 1.0;
  const int nf = std::uniform_int_distribution<int>(1, options.maxFeet)(rng);
  for (int f = 0; f < nf; ++f) {
    ContactPoint foot;
    foot.name = "foot" + std::to_string(f);
    foot.body = std::uniform_int_distribution<int>(0, nb - 1)(rng);
    foot.offset = Vec3(offset(rng), offset(rng), offset(rng));
    foot.radius = 0.02 + 0.03 * unit(rng);
    spec.contacts.push_back(foot);
  }
  return Model::build(std::move(spec));
}

ModelSpec specOf(const Model& model) {
  ModelSpec spec;
  spec.name = model.name();
  spec.bodies = model.bodies();
  spec.contacts = model.contacts();
  spec.effortLimit = model.effortLimit();
  spec.velocityLimit = model.velocityLimit();
  spec.positionLower = model.positionLower();
  spec.positionUpper = model.positionUpper();
  spec.qNominal = model.qNominal();
  spec.gravity = model.gravity();
  return spec;
}

}  // namespace glissade::testing
