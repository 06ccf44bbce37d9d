#include "dome_ground.hpp"

#include <algorithm>
#include <cmath>

namespace glissade::testing {

void DomeGround::query(const Vec3& p, double radius, GroundQuery& out) const {
  const Vec3 d = p - centre_;
  const double distance = d.norm();
  out.normal = d / distance;
  out.gap = distance - radius_ - radius;
  out.gapGradient = out.normal;
  out.normalJacobian = (Mat3::Identity() - out.normal * out.normal.transpose()) / distance;
  out.constantNormal = false;
}

double DomeGround::height(double x, double y) const {
  const double r2 = (x - centre_.x()) * (x - centre_.x()) + (y - centre_.y()) * (y - centre_.y());
  return centre_.z() + std::sqrt(std::max(radius_ * radius_ - r2, 0.0));
}

}  // namespace glissade::testing
