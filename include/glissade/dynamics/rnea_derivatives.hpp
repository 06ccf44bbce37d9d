#pragma once
// Analytic derivatives of the RNEA with contact forces (Carpentier & Mansard, "Analytical
// derivatives of rigid body dynamics algorithms", RSS 2018, world-frame formulation).
//
//   tau(q, v, a, F) = M(q) a + h(q, v) - sum_f J_f(q)^T F_f          (see rnea.hpp)
//
//   data.dtau_dq = d tau / d q   (nv x nv, q perturbed in the tangent space: q (+) dq)
//   data.dtau_dv = d tau / d v   (nv x nv)
//   data.M       = d tau / d a   (nv x nv)
//   d tau / d F  = -J^T           (data.contactJacobian, not copied)
//
// Foot forces are world-frame vectors applied at the sphere centres: their directions do not
// rotate with the body; only their points of application move. Requires forwardKinematics and
// contactKinematics at q. Also writes data.tau (same value as rnea) and data.oIc.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

void rneaDerivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& a);

void rneaDerivatives(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& a,
                     const Eigen::Ref<const Eigen::VectorXd>& contactForces);

}  // namespace glissade
