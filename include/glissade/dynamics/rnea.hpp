#pragma once
// Recursive Newton-Euler Algorithm (Featherstone RBDA, Table 5.1), world-frame variant.
//
//   tau = M(q) a + h(q, v) - sum_f J_f(q)^T F_f                               [N, N m]
//
// with h the Coriolis, centrifugal and gravity terms, J_f the contact translational Jacobians
// (contactKinematics) and F_f (3 per contact point, world frame, N) the force the ground exerts on contact f,
// applied at its sphere centre. The base rows of tau are the wrench the base "actuator" would
// need, expressed in the base frame (zero for a physically consistent free-floating motion).
//
// Requires forwardKinematics(model, data, q); the overload with contact forces also contactKinematics.
// Writes data.tau, data.ov, data.oa, data.oh, data.of.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a);

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& contactForces);

/// h(q, v) = rnea(v, a = 0) into `out` (nv).
void nonlinearEffects(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> out);

}  // namespace glissade
