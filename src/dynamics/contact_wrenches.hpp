#pragma once
// Internal helper of the RNEA kernels: contact forces as external spatial forces on their bodies.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade::detail {

/// data.of[body_f] -= [F_f; p_f x F_f] for every contact point f: the ground force F_f (3 per contact in
/// `contactForces`, world frame, N) applied at the sphere centre p_f (data.contactPosition, m), as a
/// spatial force about the world origin. Projected on a DoF's motion S_k it gives J_f,k . F_f.
inline void subtractFootWrenches(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& contactForces) {
  for (int f = 0; f < model.ncontacts(); ++f) {
    const Vec3 F = contactForces.segment<3>(3 * f);
    const Vec3 p = data.contactPosition.col(f);
    Vec6& fb = data.of[model.contacts()[f].body];
    fb.head<3>() -= F;
    fb.tail<3>() -= p.cross(F);
  }
}

}  // namespace glissade::detail
