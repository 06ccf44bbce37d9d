#pragma once
// The ground the contact points act against (the ground interface of the contact step).
//
// For a contact sphere of radius r [m] whose centre is at p (world) [m], a ground model gives
//   gap d(p)        signed distance from the sphere's surface to the ground [m], < 0 when it
//                   penetrates
//   gradient g(p)   d d / d p (world) [-]; for the distance to a smooth surface this is the normal
//   normal n(p)     unit, world, pointing out of the ground, and its Jacobian N = d n / d p [1/m]
// and the contact frame R = [t1 t2 n] (world columns) follows from the normal by one rule
// (contactFrame): t1 is the projection of a reference axis onto the tangent plane, normalized,
// t2 = n x t1. The reference axis is world x, or world y when |n . x| > 0.9; the tangent basis is
// arbitrary within the tangent plane (the friction cone is isotropic), so the switch changes
// coordinates, not physics. The frame's derivatives d R / d p_k follow from N by the chain rule;
// a ground whose normal does not depend on p (a plane) reports N = 0 and the frame is constant,
// which lets the contact step skip the frame-derivative terms.
//
// The contact step (stepper/stepper.hpp) expresses every contact in its frame: impulse and
// velocity rows (t1, t2, n), the normal last. Units: SI.
//
// Geometry: what a simulator or viewer needs to rebuild the ground (the MuJoCo plant, the report):
// a list of primitives. Only planes exist today (a point on the plane and its unit normal).
//
// Implementations are immutable and shared between threads; query() is called in the hot path:
// it must not allocate or throw, and must return finite values for finite input.
#include <array>
#include <string>
#include <vector>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"
#include "glissade/model/spatial.hpp"

namespace glissade {

/// What a ground model answers for one contact sphere (see above).
struct GroundQuery {
  double gap = 0.0;                          ///< [m]
  Vec3 gapGradient = Vec3::UnitZ();          ///< d gap / d centre [-]
  Vec3 normal = Vec3::UnitZ();               ///< unit, world
  Mat3 normalJacobian = Mat3::Zero();        ///< d normal / d centre [1/m]
  bool constantNormal = true;                ///< normalJacobian is zero everywhere near this point
};

/// The contact frame of one contact sphere.
struct ContactFrame {
  double gap = 0.0;                          ///< [m]
  Vec3 gapGradient = Vec3::UnitZ();          ///< d gap / d centre [-]
  Mat3 rotation = Mat3::Identity();          ///< columns t1, t2, n (world): contact -> world
  /// d rotation / d centre_k for k = x, y, z [1/m]; zero when `constant`.
  std::array<Mat3, 3> rotationDerivative = {Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  bool constant = true;                      ///< the frame does not depend on the centre
  Vec3 normal() const { return rotation.col(2); }
};

/// Primitives of a ground's geometry.
struct GroundPlane {
  Vec3 point = Vec3::Zero();                 ///< a point on the plane [m]
  Vec3 normal = Vec3::UnitZ();               ///< unit, out of the ground
};
struct GroundGeometry {
  std::vector<GroundPlane> planes;
};

class Ground {
 public:
  virtual ~Ground() = default;
  /// Short type name ("flat"), as plans and reports record it.
  virtual std::string type() const = 0;
  /// Gap, normal and their derivatives for a sphere of `radius` [m] centred at `centre` [m].
  virtual void query(const Vec3& centre, double radius, GroundQuery& out) const = 0;
  /// Height of the ground surface below the point (x, y) [m] (base height above the ground for
  /// fall detection).
  virtual double height(double x, double y) const = 0;
  virtual GroundGeometry geometry() const = 0;
};

/// The frame rule above: fills `out` from `query` (no allocation).
void contactFrame(const GroundQuery& query, ContactFrame& out);

/// Frames of every contact point of `model` at the sphere centres data.contactPosition
/// (contactKinematics), into frames[0 .. ncontacts).
void contactFrames(const Model& model, const Data& data, const Ground& ground, std::vector<ContactFrame>& frames);

}  // namespace glissade
