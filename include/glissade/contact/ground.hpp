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
// Friction: a ground may set the Coulomb coefficient per region (terrain.hpp's friction patches).
// query() reports it as `friction`, 0 where the ground sets none, and the contact frame carries it;
// the coefficient that applies is frictionCoefficient(frame.friction, scenario mu). It is piecewise
// constant in the contact position, so it has no derivative in the contact step.
//
// Geometry: what a simulator or viewer needs to rebuild the ground (the MuJoCo plant, the report,
// plan files): a list of primitives, each described below, and the friction patches. A Terrain
// (terrain.hpp) is built from exactly this description, so geometry() round-trips.
//
// Implementations are immutable and shared between threads; query() is called in the hot path:
// it must not allocate or throw, and must return finite values for finite input.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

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
  double friction = 0.0;                     ///< Coulomb coefficient set by the ground here, 0: none
};

/// The contact frame of one contact sphere.
struct ContactFrame {
  double gap = 0.0;                          ///< [m]
  Vec3 gapGradient = Vec3::UnitZ();          ///< d gap / d centre [-]
  Mat3 rotation = Mat3::Identity();          ///< columns t1, t2, n (world): contact -> world
  /// d rotation / d centre_k for k = x, y, z [1/m]; zero when `constant`.
  std::array<Mat3, 3> rotationDerivative = {Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  bool constant = true;                      ///< the frame does not depend on the centre
  double friction = 0.0;                     ///< the ground's Coulomb coefficient here, 0: none
  Vec3 normal() const { return rotation.col(2); }
};

/// Primitives of a ground's geometry.
struct GroundPlane {
  Vec3 point = Vec3::Zero();                 ///< a point on the plane [m]
  Vec3 normal = Vec3::UnitZ();               ///< unit, out of the ground
};
/// A box (a step, a platform, a stair tread): centre [m], half extents along its own axes [m] (> 0),
/// and its yaw about world z [rad]; its faces are otherwise axis-aligned.
struct GroundBox {
  Vec3 centre = Vec3::Zero();
  Vec3 halfExtents = Vec3::Constant(0.5);
  double yaw = 0.0;
};
/// A heightfield on a regular grid: rows x cols samples (both >= 2) of the surface height z [m],
/// row-major, row r at y = origin.y + r * sizeY / (rows - 1), column c at
/// x = origin.x + c * sizeX / (cols - 1); it covers [origin.x, origin.x + sizeX] x
/// [origin.y, origin.y + sizeY] and the solid below the surface down to z = base [m].
struct GroundHeightfield {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< [m]
  double sizeX = 1.0;                                ///< [m], > 0
  double sizeY = 1.0;                                ///< [m], > 0
  int rows = 2;
  int cols = 2;
  std::vector<double> heights;                       ///< rows * cols [m], finite
  double base = -1.0;                                ///< bottom of the solid [m], below every height
};
/// A rectangle of world (x, y) with its own Coulomb coefficient: a contact whose sphere centre
/// lies inside it (boundary included) uses mu instead of the scenario's; where patches overlap the
/// later one applies.
struct FrictionPatch {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();     ///< [m]
  Eigen::Vector2d max = Eigen::Vector2d::Zero();     ///< [m], >= min
  double mu = 0.7;                                   ///< [-], > 0
};
struct GroundGeometry {
  std::vector<GroundPlane> planes;
  std::vector<GroundBox> boxes;
  std::vector<GroundHeightfield> heightfields;
  std::vector<FrictionPatch> patches;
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

/// The Coulomb coefficient where the ground sets `groundFriction` (GroundQuery / ContactFrame
/// friction, 0: none): the ground's where it sets one, else the scenario's `mu`.
inline double frictionCoefficient(double groundFriction, double mu) { return groundFriction > 0.0 ? groundFriction : mu; }

}  // namespace glissade
