// Complementarity correction (2), drift compensation and the contact-model options
// (contact/contact_model.hpp), and the shape of the paper's Fig. 2 for a point mass.
#include "glissade/contact/contact_model.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "glissade/contact/cone_projection.hpp"
#include "glissade/contact/cone_qp.hpp"

namespace glissade {
namespace {

TEST(ContactModel, ComplementarityCorrectionValues) {
  const ContactOptions o;  // paper: c1 = 8, c2 = 20, c3 = 10
  EXPECT_DOUBLE_EQ(complementarityCorrection(0.0, o).value, 0.1);
  EXPECT_NEAR(complementarityCorrection(1.0, o).value, std::exp(8.0) / 10.0, 1e-9);   // ~298
  EXPECT_NEAR(complementarityCorrection(-1.0, o).value, std::exp(-8.0) / 10.0, 1e-15);  // ~3.4e-5
  EXPECT_DOUBLE_EQ(complementarityCorrection(0.0, o).derivative, 0.1 * 8.0 * 20.0);
  // Monotone increasing: the force is pushed to zero as the foot leaves the ground.
  double previous = 0.0;
  for (double d = -0.1; d <= 0.1; d += 1e-3) {
    const double value = complementarityCorrection(d, o).value;
    EXPECT_GT(value, previous);
    previous = value;
  }
}

TEST(ContactModel, ComplementarityCorrectionDerivativeMatchesCentralDifferences) {
  ContactOptions o;
  for (double c2 : {20.0, 5.0}) {
    o.c2 = c2;
    for (double d : {-0.2, -0.03, -0.004, 0.0, 0.002, 0.01, 0.05, 0.3}) {
      const double h = 1e-7;
      const double fd = (complementarityCorrection(d + h, o).value -
                         complementarityCorrection(d - h, o).value) / (2.0 * h);
      const double exact = complementarityCorrection(d, o).derivative;
      EXPECT_NEAR(exact, fd, 1e-6 * std::max(1.0, std::abs(exact))) << "d = " << d;
    }
  }
}

TEST(ContactModel, DriftCompensation) {
  ContactOptions o;
  const double dt = 0.01;
  EXPECT_DOUBLE_EQ(driftCompensation(-0.002, dt, o).value, -0.2);
  EXPECT_DOUBLE_EQ(driftCompensation(-0.002, dt, o).derivative, 100.0);
  EXPECT_EQ(driftCompensation(0.0, dt, o).value, 0.0);  // kink: the side d >= 0
  EXPECT_EQ(driftCompensation(0.0, dt, o).derivative, 0.0);
  EXPECT_EQ(driftCompensation(0.01, dt, o).value, 0.0);
  o.driftCompensation = false;
  EXPECT_EQ(driftCompensation(-0.002, dt, o).value, 0.0);
  EXPECT_EQ(driftCompensation(-0.002, dt, o).derivative, 0.0);
}

TEST(ContactModel, FlatGroundGapAndFrame) {
  const FlatGround ground(0.1);
  GroundQuery q;
  ground.query(Vec3(0.3, -0.2, 0.12), 0.02, q);
  EXPECT_NEAR(q.gap, 0.0, 1e-16);
  ground.query(Vec3(5.0, 7.0, 0.11), 0.02, q);
  EXPECT_NEAR(q.gap, -0.01, 1e-16);
  EXPECT_TRUE(q.constantNormal);
  ContactFrame frame;
  contactFrame(q, frame);
  EXPECT_EQ(frame.rotation, Mat3::Identity());  // t1, t2, n = world x, y, z exactly
  EXPECT_TRUE(frame.constant);
  EXPECT_EQ(ground.height(1.0, 2.0), 0.1);
  ASSERT_EQ(ground.geometry().planes.size(), 1u);
  EXPECT_EQ(ground.geometry().planes[0].point.z(), 0.1);
  EXPECT_THROW(FlatGround(std::nan("")), std::invalid_argument);
}

TEST(ContactModel, AddContactTermsTouchesOnlyTheNormalEntries) {
  ContactOptions o;
  const double dt = 0.01;
  Eigen::VectorXd gaps(3);
  gaps << -0.001, 0.0, 0.05;
  const Eigen::MatrixXd G0 = Eigen::MatrixXd::Constant(9, 9, 0.5);
  const Eigen::VectorXd c0 = Eigen::VectorXd::Constant(9, -0.1);
  Eigen::MatrixXd G = G0;
  Eigen::VectorXd c = c0;
  addContactTerms(gaps, dt, o, G, c);
  Eigen::MatrixXd dG = G - G0;
  Eigen::VectorXd dc = c - c0;
  for (int i = 0; i < 3; ++i) {
    const int k = 3 * i + 2;
    EXPECT_DOUBLE_EQ(dG(k, k), complementarityCorrection(gaps[i], o).value);
    EXPECT_DOUBLE_EQ(dc[k], driftCompensation(gaps[i], dt, o).value);
    dG(k, k) = 0.0;
    dc[k] = 0.0;
  }
  EXPECT_EQ(dG, Eigen::MatrixXd::Zero(9, 9));
  EXPECT_EQ(dc, Eigen::VectorXd::Zero(9));
  EXPECT_DOUBLE_EQ(c[2], -0.1 - 0.1);  // the penetrating contact got d/dt = -0.1 m/s
}

TEST(ContactModel, OptionValidation) {
  EXPECT_EQ(invalidContactOption(ContactOptions{}), nullptr);
  const auto message = [](auto change) {
    ContactOptions o;
    change(o);
    const char* m = invalidContactOption(o);
    return std::string(m ? m : "");
  };
  EXPECT_NE(message([](ContactOptions& o) { o.mu = 0.0; }).find("mu"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.mu = std::nan(""); }).find("mu"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.c1 = INFINITY; }).find("c1"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.c2 = -1.0; }).find("c2"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.c3 = 0.0; }).find("c3"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.ground = nullptr; }).find("ground"), std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.tolerance = 0.0; }).find("tolerance"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.maxIterations = 0; }).find("maxIterations"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.maxNewtonIterations = -1; })
                .find("maxNewtonIterations"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.polishThreshold = 1.0; }).find("polishThreshold"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.friction = static_cast<FrictionModel>(3); })
                .find("friction"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.maxCoulombIterations = -1; })
                .find("maxCoulombIterations"),
            std::string::npos);
  EXPECT_NE(message([](ContactOptions& o) { o.qp.maxFixedPointIterations = -1; })
                .find("maxFixedPointIterations"),
            std::string::npos);
  ContactOptions coulomb;
  coulomb.friction = FrictionModel::Coulomb;
  EXPECT_EQ(invalidContactOption(coulomb), nullptr);
}

// Paper Fig. 2: normal force versus penetration at zero velocity, with and without drift
// compensation, here for a 40 kg point mass on one contact (G = I/m plus the correction,
// c = gravity over the step plus the drift term).
double restingForce(double gap, bool drift, FrictionModel model = FrictionModel::Relaxed) {
  const double m = 40.0, g = 9.81, dt = 0.01;
  ContactOptions o;
  o.driftCompensation = drift;
  Eigen::MatrixXd G = Eigen::MatrixXd::Identity(3, 3) / m;
  Eigen::VectorXd c(3);
  c << 0.0, 0.0, -g * dt;
  addContactTerms(Eigen::VectorXd::Constant(1, gap), dt, o, G, c);
  ConeQpSolver solver(1);
  Eigen::VectorXd f(3);
  const ConeQpResult result = solver.solve(G, c, Eigen::VectorXd::Constant(1, o.mu), f, {}, model);
  EXPECT_TRUE(result.converged());
  EXPECT_NEAR(f[0], 0.0, 1e-15);
  EXPECT_NEAR(f[1], 0.0, 1e-15);
  return f[2] / dt;  // [N]
}

TEST(ContactModel, ForceVersusPenetrationHasTheShapeOfFigure2) {
  const double weight = 40.0 * 9.81;
  double previousDrift = INFINITY, previousNoDrift = INFINITY;
  for (double d = -0.05; d <= 0.05; d += 5e-4) {
    const double withDrift = restingForce(d, true), without = restingForce(d, false);
    EXPECT_LE(withDrift, previousDrift);  // monotone: more penetration, more force
    EXPECT_LE(without, previousNoDrift);
    if (d >= 0.0) {
      EXPECT_EQ(withDrift, without);  // without penetration the two models coincide
    } else {
      EXPECT_GT(withDrift, without);
    }
    previousDrift = withDrift;
    previousNoDrift = without;
  }
  // At the surface the correction 0.1 /kg against 1/m = 0.025 /kg leaves a fifth of the weight.
  EXPECT_NEAR(restingForce(0.0, false), weight * 0.025 / 0.125, 1e-9 * weight);
  // 5 cm up: unloaded (below 1% of the weight).
  EXPECT_LT(restingForce(0.05, false), 0.01 * weight);
  // Deep penetration without drift compensation tends to the quasi-static (perfect) force ...
  EXPECT_NEAR(restingForce(-0.05, false), weight, 0.01 * weight);
  // ... and with it the repulsion grows aggressively: 1 mm doubles it.
  EXPECT_GT(restingForce(-0.001, true), 1.9 * restingForce(-0.001, false));
}

// restingGap: the depth where the step carries exactly the weight, so a body at rest stays at rest
// (the force of Fig. 2 crosses the weight there), for a 40 kg mass and for lighter and softer ones.
TEST(ContactModel, RestingGapIsWhereTheStepCarriesTheWeight) {
  const double m = 40.0, weight = m * 9.81, dt = 0.01;
  const ContactOptions paper;
  const double d = restingGap(weight * dt, dt, paper);
  EXPECT_LT(d, 0.0);
  EXPECT_GT(d, -dt * weight * dt * complementarityCorrection(0.0, paper).value);
  EXPECT_NEAR(restingForce(d, true), weight, 1e-9 * weight);
  EXPECT_LT(restingForce(0.9 * d, true), weight);
  EXPECT_GT(restingForce(1.1 * d, true), weight);
  for (const double impulse : {1e-6, 0.06, 1.0, 30.0})
    for (const double c3 : {0.5, 10.0, 300.0}) {
      ContactOptions o;
      o.c3 = c3;
      const double r = restingGap(impulse, dt, o);
      EXPECT_NEAR(r + dt * impulse * complementarityCorrection(r, o).value, 0.0, 1e-14 * std::abs(r))
          << "f " << impulse << " c3 " << c3;
    }
  ContactOptions noDrift;
  noDrift.driftCompensation = false;
  EXPECT_EQ(restingGap(weight * dt, dt, noDrift), 0.0);  // it creeps into the ground instead
  EXPECT_EQ(restingGap(0.0, dt, paper), 0.0);
  EXPECT_EQ(restingGap(NAN, dt, paper), 0.0);
  EXPECT_EQ(restingGap(1.0, 0.0, paper), 0.0);
}

// Without tangential motion the exact Coulomb law and the relaxation agree (they differ only for
// sliding contacts): Fig. 2 is the same for both friction models.
TEST(ContactModel, Figure2IsTheSameForBothFrictionModels) {
  for (double d = -0.05; d <= 0.05; d += 5e-3) {
    for (bool drift : {false, true}) {
      const double relaxed = restingForce(d, drift);
      EXPECT_NEAR(restingForce(d, drift, FrictionModel::Coulomb), relaxed, 1e-12 * relaxed) << "d " << d;
    }
  }
}

}  // namespace
}  // namespace glissade
