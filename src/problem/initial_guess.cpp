#include "glissade/problem/initial_guess.hpp"

#include <Eigen/Cholesky>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/model/data.hpp"
#include "glissade/stepper/input_saturation.hpp"

namespace glissade {

Eigen::VectorXd gravityCompensation(const Model& model, const Eigen::VectorXd& q, const Ground& ground) {
  Data data = model.createData();
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, ground, frames);
  std::vector<int> support;
  for (int c = 0; c < model.ncontacts(); ++c)
    if (frames[c].gap < kSupportGap) support.push_back(c);
  if (support.empty())
    for (int c = 0; c < model.ncontacts(); ++c) support.push_back(c);
  Eigen::MatrixXd J(3 * support.size(), model.nv());
  for (std::size_t i = 0; i < support.size(); ++i) J.middleRows<3>(3 * i) = data.contactJacobian.middleRows<3>(3 * support[i]);
  Eigen::VectorXd g(model.nv());
  nonlinearEffects(model, data, Eigen::VectorXd::Zero(model.nv()), g);
  const Eigen::MatrixXd Jb = J.leftCols<6>();
  // Least-norm F with Jb^T F = g_base (a small ridge keeps it defined with fewer than 3 contacts).
  const Eigen::MatrixXd JtJ = Jb.transpose() * Jb + 1e-12 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::VectorXd F = Jb * JtJ.ldlt().solve(g.head<6>());
  return g.tail(model.nu()) - J.rightCols(model.nu()).transpose() * F;
}

StandingGuess standingGuess(const Model& model, const Eigen::VectorXd& x0, InitialGuess guess, int horizon,
                            bool saturated, const Ground& ground, const StandingGains& gains) {
  const int nu = model.nu(), nv = model.nv();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu);
  StandingGuess out;
  if (guess == InitialGuess::GravityCompensation) {
    const Eigen::VectorXd tau = gravityCompensation(model, x0.head(model.nq()), ground);
    Eigen::VectorXd slope = Eigen::VectorXd::Ones(nu);
    if (saturated) {
      unsaturateInput(tau, model.effortLimit(), u);
      Eigen::VectorXd applied(nu);
      saturateInput(u, model.effortLimit(), applied, &slope);
    } else {
      u = tau;
    }
    // Torque gains divided by the saturation slope at u give control gains.
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nu, 2 * nv);
    for (int j = 0; j < nu; ++j) {
      K(j, 6 + j) = -gains.stiffness / slope[j];
      K(j, nv + 6 + j) = -gains.damping / slope[j];
    }
    out.xs.assign(horizon + 1, x0);
    out.Ks.assign(horizon, K);
  }
  out.us.assign(horizon, u);
  return out;
}

}  // namespace glissade
