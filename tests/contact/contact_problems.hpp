#pragma once
// Generators of contact problems (1) for the contact tests and bench/contact_bench.cpp.
// Header-only, no test framework: the benchmark includes it too.
//
// Realistic problems come from the Delassus matrix G = J M^-1 J^T of a sketch of a legged robot:
// a floating base (mass m, principal inertia I about its centre of mass) and nc point feet, foot i
// at r_i from the centre of mass and carried by its own 3-DoF leg (foot Jacobian L_i, joint
// inertias m_i on the diagonal). With the base and legs decoupled in M,
//   G_ij = [I, -[r_i]x] diag(m I3, I)^-1 [I, -[r_j]x]^T  +  delta_ij L_i diag(m_i)^-1 L_i^T,
// which has the entries of a real quadruped's Delassus matrix (0.03 .. 3 /kg, dense coupling
// through the base). Each foot then gets a gap and a free velocity chosen for a target regime,
// and the contact terms of contact_model.hpp are added.
#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include "glissade/contact/contact_model.hpp"

namespace glissade::testing {

struct ConeQpProblem {
  Eigen::MatrixXd G;
  Eigen::VectorXd c;
  double mu = 0.7;  // the same for every contact
  int contacts() const { return static_cast<int>(c.size() / 3); }
};

/// The per-contact coefficients of a uniform mu for the contacts of v (3 nc entries: c, f, y, z).
inline Eigen::VectorXd uniformMu(const Eigen::Ref<const Eigen::VectorXd>& v, double mu) {
  return Eigen::VectorXd::Constant(v.size() / 3, mu);
}

struct RobotSketch {
  double baseMass = 30.0;                                       // [kg]
  Eigen::Vector3d baseInertia = Eigen::Vector3d(0.4, 1.0, 1.2);  // [kg m^2]
  std::vector<Eigen::Vector3d> feet;                            // r_i [m]
  std::vector<Eigen::Matrix3d> legJacobians;                    // L_i [m]
  std::vector<Eigen::Vector3d> legInertias;                     // m_i [kg m^2]
};

inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

/// Foot Jacobian of a hip-thigh-shank leg (abduction about x, flexion about y twice) with the
/// given joint angles, thigh and shank 0.25 m: column k is axis_k x (foot - joint_k).
inline Eigen::Matrix3d legJacobian(double abduction, double hip, double knee) {
  const double l = 0.25;
  const Eigen::Vector3d ax = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ay = Eigen::AngleAxisd(abduction, ax) * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d knee0 = l * (Eigen::AngleAxisd(abduction, ax) *
                                     (Eigen::AngleAxisd(hip, Eigen::Vector3d::UnitY()) * down));
  const Eigen::Vector3d foot =
      knee0 + l * (Eigen::AngleAxisd(abduction, ax) *
                   (Eigen::AngleAxisd(hip + knee, Eigen::Vector3d::UnitY()) * down));
  Eigen::Matrix3d J;
  J.col(0) = ax.cross(foot);
  J.col(1) = ay.cross(foot);
  J.col(2) = ay.cross(foot - knee0);
  return J;
}

/// A 30 kg quadruped standing (feet at the corners of a 0.7 m x 0.4 m rectangle, 0.4 m below the
/// centre of mass), or the same base with 8 feet (two rows of four).
inline RobotSketch standingRobot(int feet) {
  RobotSketch robot;
  for (int i = 0; i < feet; ++i) {
    const double x = feet == 4 ? ((i < 2) ? 0.35 : -0.35) : 0.35 - 0.7 * (i / 2) / 3.0;
    const double y = (i % 2 == 0) ? 0.2 : -0.2;
    robot.feet.emplace_back(x, y, -0.4);
    robot.legJacobians.push_back(legJacobian(0.05 * (i % 2 == 0 ? 1 : -1), 0.6, -1.2));
    robot.legInertias.emplace_back(0.08, 0.12, 0.03);
  }
  return robot;
}

/// A random robot of the same kind: mass, inertia, foot placement and leg postures drawn.
inline RobotSketch randomRobot(int feet, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double a, double b) { return a + (b - a) * u(rng); };
  RobotSketch robot;
  robot.baseMass = in(10.0, 80.0);
  robot.baseInertia = {in(0.1, 1.0), in(0.3, 3.0), in(0.3, 3.0)};
  for (int i = 0; i < feet; ++i) {
    robot.feet.emplace_back(in(-0.5, 0.5), in(-0.3, 0.3), in(-0.6, -0.25));
    robot.legJacobians.push_back(legJacobian(in(-0.4, 0.4), in(-1.2, 1.2), in(-2.4, -0.3)));
    robot.legInertias.emplace_back(in(0.02, 0.3), in(0.02, 0.3), in(0.005, 0.1));
  }
  return robot;
}

inline Eigen::MatrixXd delassus(const RobotSketch& robot) {
  const int nc = static_cast<int>(robot.feet.size());
  Eigen::MatrixXd Jb(3 * nc, 6);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3 * nc, 3 * nc);
  for (int i = 0; i < nc; ++i) {
    Jb.block<3, 3>(3 * i, 0).setIdentity();
    Jb.block<3, 3>(3 * i, 3) = -crossMatrix(robot.feet[i]);
    const Eigen::Matrix3d& L = robot.legJacobians[i];
    G.block<3, 3>(3 * i, 3 * i) = L * robot.legInertias[i].cwiseInverse().asDiagonal() * L.transpose();
  }
  Eigen::Matrix<double, 6, 1> inverseInertia;
  inverseInertia << Eigen::Vector3d::Constant(1.0 / robot.baseMass), robot.baseInertia.cwiseInverse();
  G += Jb * inverseInertia.asDiagonal() * Jb.transpose();
  return G;
}

enum class FootState {
  Stick,       ///< slight penetration, loaded, small tangential velocity
  Slide,       ///< at the ground, loaded, large tangential velocity
  Air,         ///< 2 .. 10 cm above the ground, arbitrary velocity (correction ~300 /kg)
  Separating,  ///< at the ground or slightly above, moving up
};

/// The contact problem of a robot with feet in the given states: free velocities drawn for each
/// state (gravity over dt = 0.01 s included), gaps drawn, then addContactTerms.
inline ConeQpProblem contactProblem(const RobotSketch& robot, std::span<const FootState> states,
                                    std::mt19937& rng, const ContactOptions& options = {}) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double a, double b) { return a + (b - a) * u(rng); };
  const double dt = 0.01;
  ConeQpProblem pb;
  pb.mu = options.mu;
  pb.G = delassus(robot);
  const int nc = static_cast<int>(states.size());
  pb.c.resize(3 * nc);
  Eigen::VectorXd gaps(nc);
  for (int i = 0; i < nc; ++i) {
    auto ci = pb.c.segment<3>(3 * i);
    switch (states[i]) {
      case FootState::Stick:
        gaps[i] = in(-2e-3, 0.0);
        ci << in(-0.03, 0.03), in(-0.03, 0.03), in(-0.3, -0.05);
        break;
      case FootState::Slide: {
        gaps[i] = in(-1e-3, 1e-4);
        const double angle = in(0.0, 2.0 * std::numbers::pi);
        const double speed = in(0.5, 1.5);
        ci << speed * std::cos(angle), speed * std::sin(angle), in(-0.2, -0.05);
        break;
      }
      case FootState::Air:
        gaps[i] = in(0.02, 0.1);
        ci << in(-1.0, 1.0), in(-1.0, 1.0), in(-0.5, 0.5);
        break;
      case FootState::Separating:
        gaps[i] = in(0.0, 5e-3);
        ci << in(-0.05, 0.05), in(-0.05, 0.05), in(0.2, 0.6);
        break;
    }
  }
  addContactTerms(gaps, dt, options, pb.G, pb.c);
  return pb;
}

enum class SpdKind {
  WellConditioned,  ///< A A^T / n + 0.1 I
  IllConditioned,   ///< random eigenvectors, eigenvalues log-uniform in [1e-6, 1e2]
  ExtremeDiagonal,  ///< D^1/2 C D^1/2: C a random correlation matrix, normal diagonal entries
                    ///< log-uniform in [3e-5, 300], tangential ones in [0.01, 3]
};

/// A random symmetric positive definite G (3nc x 3nc) of the given kind.
inline Eigen::MatrixXd randomSpd(int nc, SpdKind kind, std::mt19937& rng) {
  const int n = 3 * nc;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto logUniform = [&](double a, double b) {
    return std::exp(std::log(a) + (std::log(b) - std::log(a)) * 0.5 * (u(rng) + 1.0));
  };
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
  Eigen::MatrixXd G(n, n);
  switch (kind) {
    case SpdKind::WellConditioned:
      G = A * A.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
      break;
    case SpdKind::IllConditioned: {
      const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
      const Eigen::VectorXd eig = Eigen::VectorXd::NullaryExpr(n, [&] { return logUniform(1e-6, 1e2); });
      G = Q * eig.asDiagonal() * Q.transpose();
      break;
    }
    case SpdKind::ExtremeDiagonal: {
      Eigen::MatrixXd C = A * A.transpose() + 0.05 * n * Eigen::MatrixXd::Identity(n, n);
      const Eigen::VectorXd inv = C.diagonal().cwiseSqrt().cwiseInverse();
      Eigen::VectorXd s(n);
      for (int i = 0; i < nc; ++i) {
        s.segment<3>(3 * i) << logUniform(0.01, 3.0), logUniform(0.01, 3.0), logUniform(3e-5, 300.0);
      }
      const Eigen::VectorXd d = inv.cwiseProduct(s.cwiseSqrt());
      G = d.asDiagonal() * C * d.asDiagonal();
      break;
    }
  }
  return 0.5 * (G + G.transpose());
}

/// A random c with entries uniform in [-scale, scale].
inline Eigen::VectorXd randomVector(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
}

}  // namespace glissade::testing
