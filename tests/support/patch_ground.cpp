#include "patch_ground.hpp"

namespace glissade::testing {

void PatchGround::query(const Vec3& centre, double radius, GroundQuery& out) const {
  out = GroundQuery{};
  out.gap = centre.z() - height_ - radius;
  out.friction = centre.x() > edge_ ? friction_ : 0.0;
}

}  // namespace glissade::testing
