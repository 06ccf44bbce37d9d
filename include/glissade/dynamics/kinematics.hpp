#pragma once
// Forward kinematics and contact-point kinematics of a floating-base tree.
//
// forwardKinematics(model, data, q)
//   data.liMi[i], data.oMi[i]: body placements (body i in parent / in world).
//   data.J (6 x nv): world-frame motion subspace S_k of every DoF k, i.e. the spatial velocity
//   (about the world origin, [v; w]) that a unit velocity of DoF k gives to every body it moves.
//   The base's six columns are Ad(oM0) (base-frame twist -> world twist).
//
// contactKinematics(model, data)           (requires forwardKinematics)
//   data.contactPosition (3 x nc): world position of each contact sphere centre  p_f = oM_b * offset_f.
//   data.contactJacobian (3 nc x nv): world-frame translational Jacobian of the centres,
//   rows 3f..3f+2 = d p_f / d t per unit v:  column k = S_k.lin + S_k.ang x p_f for the DoFs k
//   that support the contact's body, zero elsewhere.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

void contactKinematics(const Model& model, Data& data);

}  // namespace glissade
