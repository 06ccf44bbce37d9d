#pragma once
// Flat ground: the horizontal plane z = h (world).
//
//   gap d = p_z - r - h,  gradient = normal = e_z,  normal Jacobian 0,  frame R = I
// (t1, t2, n = world x, y, z). height(x, y) = h.
#include "glissade/contact/ground.hpp"

namespace glissade {

class FlatGround final : public Ground {
 public:
  /// `height` [m], finite (std::invalid_argument otherwise).
  explicit FlatGround(double height = 0.0);

  std::string type() const override { return "flat"; }
  void query(const Vec3& centre, double radius, GroundQuery& out) const override;
  double height(double, double) const override { return height_; }
  GroundGeometry geometry() const override;

  double height() const { return height_; }

 private:
  double height_;
};

}  // namespace glissade
