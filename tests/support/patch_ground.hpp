#pragma once
// A flat test ground with a friction patch: the plane z = height everywhere, with the Coulomb
// coefficient `friction` for contact spheres centred at x > edge and none elsewhere (the
// scenario's mu applies there, ground.hpp). It exercises the per-contact coefficient of the
// contact step (stepper.hpp) without the geometry of a terrain.
#include "glissade/contact/ground.hpp"

namespace glissade::testing {

class PatchGround final : public Ground {
 public:
  PatchGround(double height, double edge, double friction) : height_(height), edge_(edge), friction_(friction) {}
  std::string type() const override { return "patch"; }
  void query(const Vec3& centre, double radius, GroundQuery& out) const override;
  double height(double, double) const override { return height_; }
  GroundGeometry geometry() const override { return {}; }

 private:
  double height_;
  double edge_;      // [m]
  double friction_;  // [-], > 0
};

}  // namespace glissade::testing
