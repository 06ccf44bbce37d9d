#include "glissade/dynamics/rnea_derivatives.hpp"

#include <algorithm>

#include "contact_wrenches.hpp"
#include "tree_sparsity.hpp"

namespace glissade {

namespace {

using Matrix63 = Eigen::Matrix<double, 6, 3>;

// B = (v x*) I - I (v x) + (. x* h) for a body with world inertia I = [m 1, -[s]x; [s]x, Io],
// twist v = [v; w] and momentum h = I v: the time derivative of the inertia plus the momentum
// term, so that f = I a + v x* I v varies by I da + B dv for variations moving with the body.
// Its first three columns are zero (a linear motion changes neither); the last three are
//   [ -2 [h_lin]x                                                    ]
//   [ 2 (v.s) 1 - s v^T - v s^T + [w]x Io - Io [w]x - [h_ang]x        ]
// Written entry by entry into `B` (the workspace, read only in the backward pass).
void coriolisColumns(const Mat6& I, const Vec6& v, const Vec6& h, Matrix63& B) {
  const Vec3 s(I(5, 1), I(3, 2), I(4, 0));  // from the block [s]x
  const Vec3 vl = v.head<3>(), w = v.tail<3>(), ha = h.tail<3>();
  Mat3 A;  // [w]x Io, column by column
  for (int c = 0; c < 3; ++c) A.col(c) = w.cross(I.block<3, 1>(3, 3 + c));
  const double sv = 2.0 * vl.dot(s);
  const double hx = -2.0 * h[0], hy = -2.0 * h[1], hz = -2.0 * h[2];  // -2 [h_lin]x
  B(0, 0) = 0.0, B(1, 0) = hz, B(2, 0) = -hy;
  B(0, 1) = -hz, B(1, 1) = 0.0, B(2, 1) = hx;
  B(0, 2) = hy, B(1, 2) = -hx, B(2, 2) = 0.0;
  // Entry by entry ([w]x Io - Io [w]x = A + A^T), written once: no partial stores to re-read.
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) B(3 + r, c) = A(r, c) + A(c, r) - s[r] * vl[c] - vl[r] * s[c] + (r == c ? sv : 0.0);
  B(3, 1) += ha.z();  // - [h_ang]x
  B(4, 0) -= ha.z();
  B(3, 2) -= ha.y();
  B(5, 0) += ha.y();
  B(4, 2) += ha.x();
  B(5, 1) -= ha.x();
}

// One body of the backward pass, with N DoFs (6 for the base, 1 for a joint): the products of its
// DoFs with the composites, their rows of M, d tau/dq and d tau/dv over the subtree (column by
// column, N contiguous entries each) and their columns below it; then the composites move up.
// `feet`: foot forces are applied (the composites Cc hold their turning terms).
template <int N>
void backwardStep(const Model& model, Data& data, int i, bool feet) {
  using Mat6N = Eigen::Matrix<double, 6, N>;
  using MatN6 = Eigen::Matrix<double, N, 6>;
  using MatN3 = Eigen::Matrix<double, N, 3>;
  // The base's dV/dq is zero and its dA/dq = ((-g) x w_k, 0) is linear: only that part enters.
  // Its first three DoFs translate: no angular motion, no dA/dq, and tau does not depend on them
  // (columns 0-2 of d tau/dq are zero). Products with angular parts and with dA/dq therefore take
  // the last NA DoFs only, from `turning` on: the base's rotations, or the joint's one DoF.
  constexpr bool base = N == 6;
  constexpr int NA = base ? 3 : 1;
  const detail::BodyDofs dofs = detail::bodyDofs(model, i);
  const int first = dofs.first, end = first + N, subtreeEnd = first + dofs.subtree, turning = end - NA;
  const Mat6& Ic = data.oIc[i];
  const Matrix63& Bc = data.oBc[i];
  const Matrix63& Cc = data.oCc[i];
  const Vec6& Fi = data.of[i];
  // Local copies; their 3-row parts are copied from the workspace, not from these copies (a
  // 16-byte load across halves just stored stalls on store forwarding).
  const Mat6N S = data.J.middleCols<N>(first);
  const MatN3 SaTAll = data.J.middleCols<N>(first).template bottomRows<3>().transpose();
  const Mat6N dAq = data.dAdq.middleCols<N>(first), dAv = data.dAdv.middleCols<N>(first);
  const MatN3 dAqLinTAll = data.dAdq.middleCols<N>(first).template topRows<3>().transpose();
  const auto SaT = SaTAll.template bottomRows<NA>();
  const auto dAqLinT = dAqLinTAll.template bottomRows<NA>();
  const MatN3 dVT = data.dVdq.middleCols<N>(first).template bottomRows<3>().transpose();
  data.tau.segment<N>(first).noalias() = S.transpose() * Fi;
  data.dFda.middleCols<N>(first).noalias() = Ic * S;
  if constexpr (base)  // (the translating columns are not read)
    data.dFdq.middleCols<NA>(turning).noalias() = Ic.template leftCols<3>() * dAqLinT.transpose();
  else
    data.dFdq.middleCols<N>(first).noalias() = Ic * dAq + Bc * dVT.transpose();
  if (feet) data.dFdq.middleCols<NA>(turning).noalias() += Cc * SaT.transpose();
  data.dFdv.middleCols<N>(first).noalias() = Ic * dAv;
  data.dFdv.middleCols<NA>(turning).noalias() += Bc * SaT.transpose();
  if constexpr (!base) {  // S^T Bc and S^T Cc, for the DoFs above (the base has none)
    data.dIcJ.middleCols<N>(first).noalias() = Bc.transpose() * S;
    if (feet) data.dCcJ.middleCols<N>(first).noalias() = Cc.transpose() * S;
  }

  const MatN6 ST = S.transpose();
  for (int j = first; j < subtreeEnd; ++j) {
    const Eigen::Matrix<double, N, 1> m = ST * data.dFda.col(j);
    data.M.col(j).segment<N>(first) = m;
    if (j >= end) data.M.row(j).segment<N>(first) = m.transpose();  // symmetric
    if (base && j < turning)
      data.dtau_dq.col(j).segment<N>(first).setZero();
    else
      data.dtau_dq.col(j).segment<N>(first).noalias() = ST * data.dFdq.col(j);
    data.dtau_dv.col(j).segment<N>(first).noalias() = ST * data.dFdv.col(j);
  }
  if constexpr (base)  // the base's own block: its lower triangle from the upper one
    for (int c = 0; c < N; ++c)
      for (int r = c + 1; r < N; ++r) data.M(first + r, first + c) = data.M(first + c, first + r);
  const MatN6 dAvT = dAv.transpose();
  // The rows below keep N entries, the translating ones too: a 3-row product would round its
  // last entry differently (Eigen's scalar tail), and with it the optimized plans.
  for (int j = end; j < subtreeEnd; ++j) {
    const Vec6 Fa = data.dFda.col(j);
    const Vec3 Bt = data.dIcJ.col(j);
    Eigen::Matrix<double, N, 1> rowQ;
    if constexpr (base)
      rowQ.noalias() = dAqLinTAll * Fa.template head<3>();
    else
      rowQ.noalias() = dAq.transpose() * Fa + dVT * Bt;
    if (feet) rowQ.noalias() += SaTAll * data.dCcJ.col(j);
    data.dtau_dq.row(j).segment<N>(first) = rowQ.transpose();
    data.dtau_dv.row(j).segment<N>(first) = (dAvT * Fa + SaTAll * Bt).transpose();
  }
  if constexpr (!base) {  // the rotation of the subtree's force, for the DoFs above
    data.dFdq.col(first) += crossForce(S, Fi);
    const int p = model.body(i).parent;
    data.oIc[p] += Ic;
    data.oBc[p] += Bc;
    if (feet) data.oCc[p] += Cc;
    data.of[p] += Fi;
  }
}

// Notation (world frame): S_k motion subspace of DoF k (data.J), v_i / a_i body twist and
// acceleration minus gravity, I_i body inertia, f_i = I_i a_i + v_i x* I_i v_i minus the foot
// forces applied to body i (as spatial forces [F; p x F] about the origin).
// For DoF k of body i with parent body p (the world, with twist 0 and acceleration -g, for the base):
//   dV/dq_k = v_p x S_k,  dA/dq_k = a_p x S_k + v_p x dV/dq_k,  dA/dv_k = v_i x S_k + dV/dq_k
// are the parts of the body twists/accelerations that do not move rigidly with DoF k; the rigid
// part is accounted for by the composite B (coriolisColumns) and by the rotation of the subtree's
// force, S_k x* F_k. Then, with Ic and Bc composites over subtrees and F_k the subtree force:
//   d tau_j / d q_k = S_j^T (Bc_k dV/dq_k + Ic_k dA/dq_k + S_k x* F_k)   (k in subtree of j)
//   d tau_j / d q_k = S_j^T (Bc_j dV/dq_k + Ic_j dA/dq_k)                 (j strictly below k)
// and the same with (S_k, dA/dv_k) in place of (dV/dq_k, dA/dq_k) for d tau / d v. (The DoFs of
// the base support each other both ways; their block takes the second form.) This treats a foot
// force as rigidly attached to its body; the world-fixed direction of F adds, for j and k both
// supporting the foot's body, J_j . (w_k x F) (J_j foot Jacobian column, w_k angular part of S_k)
// = S_j^T C w_k with C = [-[F]x; -[p]x [F]x] (w_k x F applied at the foot's centre p). Summed over
// the feet of each subtree as Cc, it enters like Bc with w_k in place of the angular part of
// dV/dq_k: S_j^T Cc_k w_k (k in subtree of j), S_j^T Cc_j w_k (j strictly below k).
// For a joint, v_i x S_k = v_p x S_k (S_k x S_k = 0): dA/dv_k = 2 dV/dq_k, and the velocity
// product of a_i is dV/dq_k qd_k. Only the angular part of a motion enters B and C.
void derivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>* contactForces) {
  const int nb = model.nbodies();
  const bool feet = contactForces != nullptr && model.ncontacts() > 0;

  // Forward pass: kinematics and the non-rigid parts of their variations.
  for (int i = 0; i < nb; ++i) {
    if (i == 0) {
      data.ov[0].noalias() = data.J.leftCols<6>() * v.head<6>();
      data.oa[0].noalias() = data.J.leftCols<6>() * a.head<6>();
      data.oa[0].head<3>() -= model.gravity();
      data.dVdq.leftCols<6>().setZero();  // the world does not move
      for (int k = 0; k < 6; ++k) {
        const Vec6 S = data.J.col(k);
        data.dAdq.col(k) << -model.gravity().cross(S.tail<3>()), Vec3::Zero();  // (-g, 0) x S
        data.dAdv.col(k) = crossMotion(data.ov[0], S);
      }
    } else {
      const int k = Model::velocityIndex(i);
      const int p = model.body(i).parent;
      const Vec6 S = data.J.col(k);
      const Vec6 dV = crossMotion(data.ov[p], S);
      data.ov[i] = data.ov[p] + S * v[k];
      data.oa[i] = data.oa[p] + S * a[k] + dV * v[k];
      data.dVdq.col(k) = dV;
      data.dAdq.col(k) = crossMotion(data.oa[p], S) + crossMotion(data.ov[p], dV);
      data.dAdv.col(k) = 2.0 * dV;
    }
    data.oh[i].noalias() = data.oI[i] * data.ov[i];
    data.of[i].noalias() = data.oI[i] * data.oa[i];
    data.of[i] += crossForce(data.ov[i], data.oh[i]);
    data.oIc[i] = data.oI[i];
    coriolisColumns(data.oI[i], data.ov[i], data.oh[i], data.oBc[i]);
  }
  if (feet) {
    // One fill of the contiguous composites (per-body fills compile to slow short `rep stos`).
    std::fill(data.oCc.front().data(), data.oCc.back().data() + data.oCc.back().size(), 0.0);
    detail::subtractFootWrenches(model, data, *contactForces);
    for (int f = 0; f < model.ncontacts(); ++f) {
      const int body = model.contacts()[f].body;
      const Mat3 Fx = skew(contactForces->segment<3>(3 * f));
      const Vec3 p = data.contactPosition.col(f);
      data.oCc[body].topRows<3>() -= Fx;
      data.oCc[body].bottomRows<3>().noalias() -= skew(p) * Fx;
    }
  }

  // Backward pass over composites.
  for (int i = nb - 1; i > 0; --i) backwardStep<1>(model, data, i, feet);
  backwardStep<6>(model, data, 0, feet);
}

}  // namespace

void rneaDerivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& a) {
  derivatives(model, data, v, a, nullptr);
}

void rneaDerivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& a,
                     const Eigen::Ref<const Eigen::VectorXd>& contactForces) {
  derivatives(model, data, v, a, &contactForces);
}

}  // namespace glissade
