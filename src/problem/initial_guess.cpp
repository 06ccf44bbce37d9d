#include "glissade/problem/initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/model/data.hpp"
#include "glissade/numerics/rounding.hpp"
#include "glissade/stepper/input_saturation.hpp"

namespace glissade {

namespace {

// Kinematics at q with the contact Jacobian's rows of `support` (3 per contact).
Eigen::MatrixXd supportJacobian(const Model& model, Data& data, const std::vector<int>& support) {
  Eigen::MatrixXd J(3 * support.size(), model.nv());
  for (std::size_t i = 0; i < support.size(); ++i) J.middleRows<3>(3 * i) = data.contactJacobian.middleRows<3>(3 * support[i]);
  return J;
}

// The largest eigenvalue of the joint block of the supported mobility (header), 0 if none.
double supportedJointMobility(const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::MatrixXd& J, int nu) {
  const int nv = static_cast<int>(J.cols());
  Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(nv, nv);
  int rank = 0;
  if (J.rows() > 0) {
    const Eigen::MatrixXd Y = llt.matrixL().solve(J.transpose());
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Y, Eigen::ComputeFullU);
    const Eigen::VectorXd& s = svd.singularValues();
    const double cut = s.size() > 0 ? 1e-10 * s[0] : 0.0;
    while (rank < s.size() && s[rank] > cut) ++rank;
    basis = svd.matrixU();
  }
  if (rank >= nv) return 0.0;
  const Eigen::MatrixXd Z = llt.matrixU().solve(basis.rightCols(nv - rank));
  const Eigen::JacobiSVD<Eigen::MatrixXd> joints(Z.bottomRows(nu));
  const double sigma = joints.singularValues().size() > 0 ? joints.singularValues()[0] : 0.0;
  return sigma * sigma;
}

}  // namespace

std::vector<int> supportingContacts(const Model& model, const Data& data, const Ground& ground) {
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, ground, frames);
  std::vector<int> support;
  for (int c = 0; c < model.ncontacts(); ++c)
    if (frames[c].gap < kSupportGap) support.push_back(c);
  return support;
}

Eigen::VectorXd gravityCompensation(const Model& model, const Eigen::VectorXd& q, const Ground& ground) {
  Data data = model.createData();
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  std::vector<int> support = supportingContacts(model, data, ground);
  if (support.empty())
    for (int c = 0; c < model.ncontacts(); ++c) support.push_back(c);
  const Eigen::MatrixXd J = supportJacobian(model, data, support);
  Eigen::VectorXd g(model.nv());
  nonlinearEffects(model, data, Eigen::VectorXd::Zero(model.nv()), g);
  const Eigen::MatrixXd Jb = J.leftCols<6>();
  // Least-norm F with Jb^T F = g_base (a small ridge keeps it defined with fewer than 3 contacts).
  const Eigen::MatrixXd JtJ = Jb.transpose() * Jb + 1e-12 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::VectorXd F = Jb * JtJ.ldlt().solve(g.head<6>());
  return g.tail(model.nu()) - J.rightCols(model.nu()).transpose() * F;
}

StandingGains standingGains(const Model& model, const Eigen::VectorXd& q, const Ground& ground, double dt,
                            const StandingGainDesign& design) {
  StandingGains gains;
  const double inertia = lightestJointInertia(model, q);
  if (!(dt > 0.0) || !(inertia > 0.0)) return gains;
  Data data = model.createData();
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  crba(model, data);
  const Eigen::LLT<Eigen::MatrixXd> llt(data.M);
  if (llt.info() != Eigen::Success) return gains;
  const Eigen::MatrixXd J = supportJacobian(model, data, supportingContacts(model, data, ground));
  double lambda = supportedJointMobility(llt, J, model.nu());
  if (!(lambda > 0.0)) lambda = supportedJointMobility(llt, Eigen::MatrixXd(0, model.nv()), model.nu());
  if (!(lambda > 0.0) || !std::isfinite(lambda)) return gains;
  double kd = design.dampingStep * inertia / dt;
  const double omega = kd / (2.0 * design.dampingRatio * inertia);
  double kp = inertia * omega * omega;
  kd = std::min(kd, design.stanceStep / (dt * lambda));
  kp = std::min(kp, 0.5 * design.stanceStep / (dt * dt * lambda));
  gains.mobility = lambda;
  gains.stiffness = roundSignificant(kp, 2);
  gains.damping = roundSignificant(kd, 2);
  return gains;
}

Eigen::VectorXd supportState(const Model& model, const StepperOptions& stepper, const Eigen::VectorXd& x0) {
  Data data = model.createData();
  forwardKinematics(model, data, x0.head(model.nq()));
  contactKinematics(model, data);
  const Ground& ground = *stepper.contact.ground;
  const std::vector<int> support = supportingContacts(model, data, ground);
  Eigen::VectorXd x = x0;
  if (support.empty()) return x;
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, ground, frames);
  // Every support carries the same impulse, so all rest at the same depth.
  const double impulse = model.totalMass() * model.gravity().norm() * stepper.dt / static_cast<double>(support.size());
  const double depth = -restingGap(impulse, stepper.dt, stepper.contact);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (const int c : support) normal += frames[c].normal();
  if (!(normal.norm() > 0.0) || !(depth > 0.0)) return x;
  x.head<3>() -= depth * normal.normalized();
  return x;
}

StandingGuess standingGuess(const Model& model, const StepperOptions& stepper, const Eigen::VectorXd& x0,
                            InitialGuess guess, int horizon) {
  const int nu = model.nu(), nv = model.nv();
  const Ground& ground = *stepper.contact.ground;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
  StandingGuess out;
  if (guess != InitialGuess::Zero) {
    const Eigen::VectorXd q0 = x0.head(model.nq());
    const Eigen::VectorXd tau = gravityCompensation(model, q0, ground);
    Eigen::VectorXd slope = Eigen::VectorXd::Ones(nu);
    if (stepper.saturateInputs) {
      unsaturateInput(tau, model.effortLimit(), u);
      Eigen::VectorXd applied(nu);
      saturateInput(u, model.effortLimit(), applied, &slope);
    } else {
      u = tau;
    }
    out.gains = standingGains(model, q0, ground, stepper.dt);
    // Torque gains divided by the saturation slope at u give control gains.
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nu, 2 * nv);
    for (int j = 0; j < nu; ++j) {
      K(j, 6 + j) = -out.gains.stiffness / slope[j];
      K(j, nv + 6 + j) = -out.gains.damping / slope[j];
    }
    out.xs.assign(horizon + 1, x0);
    out.Ks.assign(horizon, K);
  }
  out.us.assign(horizon, u);
  return out;
}

}  // namespace glissade
