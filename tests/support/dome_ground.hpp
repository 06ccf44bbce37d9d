#pragma once
// A curved test ground whose contact frame depends on the contact position: the outside of a
// sphere ("dome") of radius R centred at c. For a contact sphere of radius r centred at p,
//   gap d = |p - c| - R - r,  normal n = (p - c) / |p - c| = gradient,  N = (I - n n^T) / |p - c|.
// It exercises the frame-derivative terms of the contact step (stepper.hpp), which a plane skips.
#include "glissade/contact/ground.hpp"

namespace glissade::testing {

class DomeGround final : public Ground {
 public:
  DomeGround(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
  std::string type() const override { return "dome"; }
  void query(const Vec3& centre, double radius, GroundQuery& out) const override;
  double height(double x, double y) const override;
  GroundGeometry geometry() const override { return {}; }

 private:
  Vec3 centre_;
  double radius_;
};

}  // namespace glissade::testing
