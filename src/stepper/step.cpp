#include <cmath>

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/mass_matrix_factorization.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/model/state.hpp"
#include "glissade/stepper/input_saturation.hpp"
#include "glissade/stepper/stepper.hpp"
#include "contact_frame_rows.hpp"

namespace glissade {

const char* toString(StepStatus status) {
  switch (status) {
    case StepStatus::Ok: return "ok";
    case StepStatus::ContactInexact: return "contact solve inexact";
    case StepStatus::MassMatrixFailure: return "mass matrix not positive definite";
    case StepStatus::NonFinite: return "non-finite value";
  }
  return "unknown";
}

StepperData::StepperData(const Model& model)
    : appliedTorque(Eigen::VectorXd::Zero(model.nu())),
      saturationSlope(Eigen::VectorXd::Ones(model.nu())),
      dynamics(model.createData()),
      frames(model.ncontacts()),
      regimes(model.ncontacts()),
      contacts(model.ncontacts()),
      qp(model.ncontacts()) {
  const int nq = model.nq(), nv = model.nv(), nu = model.nu(), nc = model.ncontacts(), m = 3 * nc;
  const int np = 2 * nv + nu;
  qm = Eigen::VectorXd::Zero(nq);
  for (Eigen::VectorXd* v : {&w, &dInv, &vNext, &vMean}) *v = Eigen::VectorXd::Zero(nv);
  for (Eigen::VectorXd* v : {&f, &y, &c, &zarg, &worldForces}) *v = Eigen::VectorXd::Zero(m);
  gaps = Eigen::VectorXd::Zero(nc);
  mu = Eigen::VectorXd::Zero(nc);
  contactJacobian = Eigen::MatrixXd::Zero(m, nv);
  frameTerm = Eigen::MatrixXd::Zero(3, nv);
  JL = Eigen::MatrixXd::Zero(m, nv);
  JLD = Eigen::MatrixXd::Zero(m, nv);
  G = Eigen::MatrixXd::Zero(m, m);
  Pt = Eigen::MatrixXd::Zero(np, nv);
  E = Eigen::MatrixXd::Zero(m, nv);
  rhs = Eigen::MatrixXd::Zero(m, np);
  Z = Eigen::MatrixXd::Zero(m, np);
  W = Eigen::MatrixXd::Zero(m, m);
  Dproj = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::MatrixXd* M : {&intQm, &intVm, &intQn, &intVn}) *M = Eigen::MatrixXd::Zero(nv, nv);
  dImpulse_dx = Eigen::MatrixXd::Zero(m, 2 * nv);
  dImpulse_du = Eigen::MatrixXd::Zero(m, nu);
  dSlipVelocity_dx = Eigen::MatrixXd::Zero(2 * nc, 2 * nv);
  dSlipVelocity_du = Eigen::MatrixXd::Zero(2 * nc, nu);
  slipRows = Eigen::MatrixXd::Zero(2 * nc, nv);
  dSlip_dp = Eigen::MatrixXd::Zero(2 * nc, np);
  lu = Eigen::PartialPivLU<Eigen::MatrixXd>(m);
}

Stepper::Stepper(const Model& model, StepperOptions options) : model_(model), options_(std::move(options)) {}

StepStatus Stepper::step(StepperData& data, const Eigen::Ref<const Eigen::VectorXd>& x,
                         const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> xNext,
                         const Eigen::VectorXd* externalForce) const {
  const Model& model = model_;
  const int nq = model.nq(), nv = model.nv(), nc = model.ncontacts();
  const double dt = options_.dt;
  Data& dyn = data.dynamics;
  const auto q0 = x.head(nq);
  const auto v0 = x.tail(nv);
  if (!x.allFinite() || !u.allFinite() || (externalForce && !externalForce->allFinite())) {
    xNext = x;
    return StepStatus::NonFinite;
  }
  if (options_.saturateInputs)
    saturateInput(u, model.effortLimit(), data.appliedTorque, &data.saturationSlope);
  else
    data.appliedTorque = u;

  // 1.-2. Forward-Euler half step of the positions, and the contact quantities at the midpoint,
  // each contact in its ground frame.
  data.vMean = (0.5 * dt) * v0;
  halfStepContactFrames(model, dyn, q0, data.vMean, *options_.contact.ground, data.qm, data.frames);
  for (int i = 0; i < nc; ++i) {
    data.mu[i] = frictionCoefficient(data.frames[i].friction, options_.contact.mu);
    data.gaps[i] = data.frames[i].gap;
    detail::rowsInContactFrame(data.frames[i].rotation, model.supportDofs(model.contact(i).body), dyn.contactJacobian,
                               i, data.contactJacobian);
  }
  crba(model, dyn);
  if (!factorizeMassMatrix(model, dyn)) {
    xNext = x;
    return StepStatus::MassMatrixFailure;
  }
  // c = J (v0 + M^-1 dt (S^T u_hat - h)) and G = J M^-1 J^T through the halves of M = L^T D L.
  nonlinearEffects(model, dyn, v0, data.w);  // h(q_m, v0)
  if (externalForce) data.w -= *externalForce;
  data.w *= -dt;
  data.w.tail(model.nu()) += dt * data.appliedTorque;
  solveLTranspose(model, dyn, data.w);
  delassusMatrix(model, dyn, data.contactJacobian, data.JL, data.G);
  data.dInv = dyn.D.cwiseInverse();
  data.JLD.noalias() = data.JL * data.dInv.asDiagonal();
  data.c.noalias() = data.contactJacobian * v0;
  data.c.noalias() += data.JLD * data.w;
  addContactTerms(data.gaps, dt, options_.contact, data.G, data.c);

  // 3. Contact impulses: the cone QP (1) or the exact Coulomb problem (options_.contact.friction).
  const FrictionModel friction = options_.contact.friction;
  ConeQpOptions qpOptions = options_.contact.qp;
  qpOptions.useInitialGuess = options_.warmStartContacts;
  if (!options_.warmStartContacts) data.f.setZero();
  if (nc > 0) data.qpResult = data.qp.solve(data.G, data.c, data.mu, data.f, qpOptions, friction);

  // 4.-5. Velocity update and trapezoidal position update.
  data.vNext = data.w;
  data.vNext.noalias() += data.JL.transpose() * data.f;
  data.vNext.array() /= dyn.D.array();
  solveL(model, dyn, data.vNext);
  data.vNext += v0;
  data.vMean = (0.5 * dt) * (v0 + data.vNext);
  integrate(model, q0, data.vMean, xNext.head(nq));
  xNext.tail(nv) = data.vNext;

  data.y = data.c;
  data.y.noalias() += data.G * data.f;
  if (nc > 0) classifyContacts(data.G, data.c, data.mu, data.f, data.regimes, 1e-6, friction);
  for (int i = 0; i < nc; ++i) {
    ContactState& s = data.contacts[i];
    const Mat3& R = data.frames[i].rotation;
    s.gap = data.gaps[i];
    s.impulse.noalias() = R * data.f.segment<3>(3 * i);
    s.velocity.noalias() = R * data.y.segment<3>(3 * i);
    s.normal = R.col(2);
    s.regime = data.regimes[i];
  }
  if (!xNext.allFinite()) return StepStatus::NonFinite;
  if (nc > 0 && data.qpResult.status == ConeQpStatus::NonFiniteInput) return StepStatus::NonFinite;
  if (nc > 0 && !data.qpResult.converged()) return StepStatus::ContactInexact;
  return StepStatus::Ok;
}

void halfStepContactFrames(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& halfStep, const Ground& ground, Eigen::VectorXd& qm,
                           std::vector<ContactFrame>& frames) {
  integrate(model, q, halfStep, qm);
  forwardKinematics(model, data, qm);
  contactKinematics(model, data);
  contactFrames(model, data, ground, frames);
}

}  // namespace glissade
