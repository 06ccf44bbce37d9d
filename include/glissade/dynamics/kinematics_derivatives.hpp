#pragma once
// Configuration derivatives of the contact-point kinematics, in the tangent space of q.
//
// contactVelocityDerivative:  data.dContactVelocity_dq (3 nc x nv) = d (J(q) v) / d q  at fixed v,
//   the derivative of the world-frame contact-centre velocities.
// contactForceDerivative:     data.dContactForce_dq (nv x nv) = d (J(q)^T F) / d q  at fixed F,
//   F (3 nc) world-frame contact forces.
//
// With S_k the world motion subspace of DoF k and p the contact centre:
//   d J_k / d q_m = [S_m x S_k]_lin + [S_m x S_k]_ang x p   (if m supports k, else 0)
//                   + S_k.ang x J_m                            (the contact point moves)
// Requires forwardKinematics and contactKinematics at q.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

void contactVelocityDerivative(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v);

void contactForceDerivative(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& contactForces);

}  // namespace glissade
