#include "glissade/contact/cone_projection.hpp"
#include "glissade/dynamics/kinematics_derivatives.hpp"
#include "glissade/dynamics/mass_matrix_factorization.hpp"
#include "glissade/dynamics/rnea_derivatives.hpp"
#include "glissade/model/state.hpp"
#include "glissade/numerics/finite.hpp"
#include "glissade/stepper/stepper.hpp"
#include "contact_frame_rows.hpp"

namespace glissade {

namespace {

// out = h V in for V = d(q (+) dq)/d dq, the identity but for its top-left 6 x 6 block V6.
template <class In, class Out>
void integrationTimes(const Mat6& V6, double h, const In& in, Out&& out) {
  const int n = static_cast<int>(in.rows()) - 6;
  out.template topRows<6>().noalias() = (h * V6).lazyProduct(in.template topRows<6>());
  out.bottomRows(n) = h * in.bottomRows(n);
}

// From derivatives in p = (q_m, v0, u_hat) (rows x np, nv + nv + nu columns) to those in q0, v0
// and u, through q_m = q0 (+) (dt/2) v0 (Qm, Vm: the base blocks of its integration Jacobians; the
// identity elsewhere) and u_hat(u) (its diagonal slope).
template <class In, class OutQ, class OutV, class OutU>
void chainToStateAndControl(const In& dp, const Mat6& Qm, const Mat6& Vm, double dt, const Eigen::VectorXd& slope,
                            OutQ&& dq, OutV&& dv, OutU&& du) {
  const int nu = static_cast<int>(slope.size()), nv = nu + 6;
  const auto dqm = dp.leftCols(nv);
  dq.template leftCols<6>().noalias() = dqm.template leftCols<6>().lazyProduct(Qm);
  dq.rightCols(nu) = dqm.rightCols(nu);
  dv = dp.middleCols(nv, nv);
  dv.template leftCols<6>().noalias() += dqm.template leftCols<6>().lazyProduct((0.5 * dt) * Vm);
  dv.rightCols(nu) += (0.5 * dt) * dqm.rightCols(nu);
  du = dp.rightCols(nu) * slope.asDiagonal();
}

}  // namespace

void Stepper::contactDerivatives(StepperData& data) const {
  const int nv = model_.nv(), nc = model_.ncontacts();
  const double dt = options_.dt;
  const Mat6 Qm = data.intQm.topLeftCorner<6, 6>(), Vm = data.intVm.topLeftCorner<6, 6>();
  chainToStateAndControl(data.Z, Qm, Vm, dt, data.saturationSlope, data.dImpulse_dx.leftCols(nv),
                         data.dImpulse_dx.rightCols(nv), data.dImpulse_du);
  // y_t = R^T J_w v+ (rows t1, t2): E's rows at fixed v+ plus J_t dv+/dp, Pt = (dv+/dp)^T.
  for (int i = 0; i < nc; ++i) data.slipRows.middleRows<2>(2 * i) = data.contactJacobian.middleRows<2>(3 * i);
  data.dSlip_dp.noalias() = data.slipRows * data.Pt.transpose();
  for (int i = 0; i < nc; ++i) data.dSlip_dp.block(2 * i, 0, 2, nv) += data.E.middleRows<2>(3 * i);
  chainToStateAndControl(data.dSlip_dp, Qm, Vm, dt, data.saturationSlope, data.dSlipVelocity_dx.leftCols(nv),
                         data.dSlipVelocity_dx.rightCols(nv), data.dSlipVelocity_du);
}

StepStatus Stepper::stepDerivatives(StepperData& data, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> xNext,
                                    Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::MatrixXd> B) const {
  const StepStatus status = step(data, x, u, xNext);
  if (!usable(status)) return status;
  const Model& model = model_;
  const int nq = model.nq(), nv = model.nv(), nu = model.nu(), nc = model.ncontacts();
  const double dt = options_.dt;
  Data& dyn = data.dynamics;
  const auto q0 = x.head(nq);
  const auto v0 = x.tail(nv);

  // Residual F1 = dt RNEA(q_m, v0, (v+ - v0)/dt, f/dt) - dt S^T u_hat: derivatives in p = (q_m, v0, u_hat),
  // stored transposed and solved against L^T: Pt = (L^-T dF1/dp)^T.
  data.vMean = (data.vNext - v0) / dt;  // acceleration (vMean is reused below)
  for (int i = 0; i < nc; ++i)          // world contact forces [N]
    data.worldForces.segment<3>(3 * i).noalias() = data.frames[i].rotation * (data.f.segment<3>(3 * i) / dt);
  rneaDerivatives(model, dyn, v0, data.vMean, data.worldForces);
  data.Pt.topRows(nv) = dt * dyn.dtau_dq.transpose();
  data.Pt.middleRows(nv, nv) = dt * dyn.dtau_dv.transpose() - dyn.M;
  data.Pt.bottomRows(nu).setZero();
  data.Pt.bottomRightCorner(nu, nu).diagonal().setConstant(-dt);

  // dy/dq_m at fixed (v+, f): contact velocity kinematics in the contact frames plus the gap
  // terms on the normals; frames that move with the contact add their terms (stepper.hpp).
  contactVelocityDerivative(model, dyn, data.vNext);
  for (int i = 0; i < nc; ++i) {
    const ContactFrame& frame = data.frames[i];
    const auto Jw = dyn.contactJacobian.middleRows<3>(3 * i);
    auto Ei = data.E.middleRows<3>(3 * i);
    detail::rowsInContactFrame(frame.rotation, model.supportDofs(model.contact(i).body), dyn.dContactVelocity_dq, i,
                               data.E);
    if (!frame.constant) {
      const Vec3 velocity = Jw * data.vNext, impulse = data.f.segment<3>(3 * i);
      Mat3 T, U;
      for (int k = 0; k < 3; ++k) {
        T.col(k) = frame.rotationDerivative[k] * impulse;
        U.col(k) = frame.rotationDerivative[k].transpose() * velocity;
      }
      Ei.noalias() += U * Jw;
      data.frameTerm.noalias() = T.transpose() * Jw;
      data.Pt.topRows(nv).noalias() -= Jw.transpose() * data.frameTerm;
    }
    const double fn = data.f[3 * i + 2];
    const double slope = complementarityCorrection(data.gaps[i], options_.contact).derivative * fn +
                         driftCompensation(data.gaps[i], dt, options_.contact).derivative;
    for (int k = 0; k < nv; ++k) data.E(3 * i + 2, k) += slope * frame.gapGradient.dot(Jw.col(k));  // d gap / d q
  }
  solveLTransposeRows(model, dyn, data.Pt);
  // J M^-1 dF1/dp - [E 0 0]
  data.rhs.noalias() = data.JLD * data.Pt.transpose();
  data.rhs.leftCols(nv) -= data.E;

  // Projection Jacobian at z = f - rho y (Coulomb: f - rho y^) with rho = F / V, the point and
  // scales the regime classifier uses, so D's branch is the reported regime.
  const bool coulomb = options_.contact.friction == FrictionModel::Coulomb;
  data.y = data.c;
  data.y.noalias() += data.G * data.f;
  const ConeQpResidual scales = coneQpResidual(data.G, data.c, data.mu, data.f);
  const double F = scales.forceScale > 0.0 ? scales.forceScale : 1.0;
  const double V = scales.velocityScale > 0.0 ? scales.velocityScale : 1.0;
  const double rho = F / V;
  if (coulomb)
    deSaxceVelocities(data.y, data.mu, data.zarg);
  else
    data.zarg = data.y;
  data.zarg = data.f - rho * data.zarg;
  coneProductProjectionJacobian(data.zarg, data.mu, data.Dproj);

  // (I - D + K G~) df = K rhs dp with K = rho D (Coulomb: rho D R, R = dy^/dy), D and R block
  // diagonal (one 3 x 3 block per contact). The relaxed branch passes rho D as an expression, so
  // its rows are computed exactly as without the Coulomb option.
  auto contactRows = [&](int i, const Mat3& Di, const auto& K) {
    data.W.middleRows<3>(3 * i).noalias() = K.lazyProduct(data.G.middleRows<3>(3 * i));
    data.W.block<3, 3>(3 * i, 3 * i) += Mat3::Identity() - Di;
    data.Z.middleRows<3>(3 * i).noalias() = K.lazyProduct(data.rhs.middleRows<3>(3 * i));
  };
  for (int i = 0; i < nc; ++i) {
    const Mat3 Di = data.Dproj.block<3, 3>(3 * i, 3 * i);
    if (coulomb)
      contactRows(i, Di, Mat3(rho * Di * deSaxceJacobian(data.y.segment<3>(3 * i), data.mu[i])));
    else
      contactRows(i, Di, rho * Di);
  }
  data.lu.compute(data.W);
  // Redundant contacts (more than three sticking points on one rigid body, such as sole corners)
  // make the system singular but consistent (header): regularize when the pivots show it.
  const auto pivots = data.lu.matrixLU().diagonal().cwiseAbs();
  const double largest = pivots.maxCoeff();
  if (pivots.minCoeff() < kRedundantPivotRatio * largest) {
    data.W.diagonal().array() += kRedundantRegularization * largest;
    data.lu.compute(data.W);
  }
  data.rhs = data.Z;
  data.Z.noalias() = data.lu.solve(data.rhs);
  // (dv+/dp)^T = (df/dp^T JL - Pt) D^-1 L^-T
  data.Pt *= -1.0;
  data.Pt.noalias() += data.Z.transpose() * data.JL;
  data.Pt.array().rowwise() *= data.dInv.transpose().array();
  solveLRows(model, dyn, data.Pt);

  // Chain rule through q_m = q0 (+) (dt/2) v0, u_hat(u) and q+ = q0 (+) (dt/2)(v0 + v+); the
  // integration Jacobians are the identity but for their base blocks.
  data.vMean = (0.5 * dt) * v0;
  integrateJacobians(model, q0, data.vMean, data.intQm, data.intVm);
  data.vMean = (0.5 * dt) * (v0 + data.vNext);
  integrateJacobians(model, q0, data.vMean, data.intQn, data.intVn);
  const Mat6 Qm = data.intQm.topLeftCorner<6, 6>(), Vm = data.intVm.topLeftCorner<6, 6>();
  const Mat6 Qn = data.intQn.topLeftCorner<6, 6>(), Vn = data.intVn.topLeftCorner<6, 6>();

  auto dvdq = A.bottomLeftCorner(nv, nv);
  auto dvdv = A.bottomRightCorner(nv, nv);
  auto dvdu = B.bottomRows(nv);
  chainToStateAndControl(data.Pt.transpose(), Qm, Vm, dt, data.saturationSlope, dvdq, dvdv, dvdu);

  auto dqdq = A.topLeftCorner(nv, nv);
  auto dqdv = A.topRightCorner(nv, nv);
  integrationTimes(Vn, 0.5 * dt, dvdq, dqdq);  // + intQn
  dqdq.topLeftCorner<6, 6>() += Qn;
  dqdq.diagonal().tail(nu).array() += 1.0;
  integrationTimes(Vn, 0.5 * dt, dvdv, dqdv);  // + (dt/2) intVn
  dqdv.topLeftCorner<6, 6>() += (0.5 * dt) * Vn;
  dqdv.diagonal().tail(nu).array() += 0.5 * dt;
  integrationTimes(Vn, 0.5 * dt, dvdu, B.topRows(nv));
  if (!allEntriesFinite(A) || !allEntriesFinite(B)) return StepStatus::NonFinite;
  return status;
}

}  // namespace glissade
