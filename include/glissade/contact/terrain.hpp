#pragma once
// Terrain: a ground (ground.hpp) made of planes of any normal (slopes), boxes (steps, stairs,
// platforms) and heightfields, with friction patches on top of the scenario's mu.
//
// The solid ground is the union of the primitives. For a contact sphere of radius r centred at p:
//   gap d(p) = min over primitives of d_k(p) - r, where d_k is the primitive's signed distance
//   (below), and gradient, normal and normal Jacobian are those of the primitive that attains the
//   minimum (the first one listed, in the order planes, boxes, heightfields, on a tie). Where two
//   primitives are equally near (the foot of a step, where the floor meets the riser) the gap is
//   continuous and its gradient jumps: the derivative there is that of the primitive chosen.
//
//   plane through a with unit normal n:  d = n . (p - a);  gradient = normal = n;  N = 0.
//   box (centre c, half extents h, yaw psi; q = R_z(psi)^T (p - c) in the box frame):
//     outside, e = q - clamp(q, -h, h) != 0:  d = |e|, normal = R_z(psi) e / |e| (the direction
//       from the nearest surface point), N = R (I - m m^T) S R^T / |e| with m = e / |e| and S the
//       diagonal of the coordinates outside their slab (|q_i| > h_i); on a face S has one entry
//       and N = 0, near an edge or a corner the normal turns around it (N != 0).
//     inside: d = max_i (|q_i| - h_i) < 0 (the exact signed distance of a box), normal = the
//       outward face normal of the maximizing axis (ties: x before y before z), N = 0.
//     The normal is continuous outside the box; on its surface it is the face normal, and at an
//     edge it jumps between the two faces' normals (documented behaviour at edges: the sphere
//     centre's nearest point decides, exactly as for any sphere-box distance).
//   heightfield with surface z = h(x, y) (the interpolant below), s = sqrt(1 + |grad h|^2):
//     d = (p_z - h(x, y)) / s  (the distance to the surface's tangent plane at (x, y): exact on a
//       plane, to second order in the curvature otherwise), normal n = (-h_x, -h_y, 1) / s,
//       gradient = the exact gradient of d (it equals n on the surface), N = d n / d p (from the
//       Hessian of h). Outside its rectangle a heightfield is not part of the ground (it has no
//       skirt: combine it with a plane or boxes for what lies around it).
//     Interpolation: bicubic Catmull-Rom (cubic Hermite with central-difference slopes; one-sided
//     at the border samples): it passes through every sample, and h and grad h are continuous
//     everywhere on the rectangle (C1), so the normal is defined everywhere and varies
//     continuously; the Hessian, and so N, jumps across cell boundaries. Between samples it
//     differs from the triangulated surface of a simulator's heightfield (MuJoCo's hfield, which
//     also passes through the samples) by at most heightfieldMismatch(): the linear-interpolation
//     error bound on a triangle of the grid, (1/2) M (l / 2)^2 with l the cell diagonal and M the
//     largest curvature of the interpolant (estimated on a 5 x 5 sampling of every cell with a
//     25% margin).
//   height(x, y) = the highest surface of any primitive above or at (x, y) (planes included;
//     a vertical plane has none): the ground below a point, for fall detection; where there is
//     none (beside a heightfield alone), the lowest point of the geometry.
//   Where no primitive applies at all (a heightfield alone, the sphere beside its rectangle) the
//   gap is kNoGroundGap with the vertical normal: the contact is far in the air.
//
// Friction: query() reports patchFriction(patches, p_x, p_y): the mu of the last patch containing
// (p_x, p_y), 0 outside every patch (frictionCoefficient then applies the scenario's mu).
//
// A terrain is built from its geometry description and reports it back unchanged (geometry()),
// which plan files and the MuJoCo plant use to rebuild the same ground. Construction validates it
// and throws std::invalid_argument naming the primitive and the field (finite numbers, unit-length
// normals (normalized if within 1e-6), positive half extents and sizes, rows and cols >= 2 with
// rows * cols finite heights, base below every height, min <= max and mu > 0 for patches, at
// least one plane, box or heightfield). Immutable and shared; query() does not allocate or throw.
#include <vector>

#include "glissade/contact/ground.hpp"

namespace glissade {

namespace detail {
/// A heightfield's samples with one ring of ghost samples (linear extrapolation past the border,
/// which makes the border slopes one-sided), the cell sizes and their inverses: what sampling
/// reads, laid out once.
struct PaddedHeightfield {
  explicit PaddedHeightfield(const GroundHeightfield& field);
  const GroundHeightfield* field;
  int stride;                  ///< cols + 2
  std::vector<double> z;       ///< (rows + 2) x (cols + 2), row-major
  double dx, dy, invDx, invDy;
};
}  // namespace detail

/// The gap reported where no primitive applies [m].
inline constexpr double kNoGroundGap = 1e3;

class Terrain final : public Ground {
 public:
  explicit Terrain(GroundGeometry geometry);
  Terrain(const Terrain&) = delete;  // fields_ point into geometry_
  Terrain& operator=(const Terrain&) = delete;

  std::string type() const override { return "terrain"; }
  void query(const Vec3& centre, double radius, GroundQuery& out) const override;
  double height(double x, double y) const override;
  GroundGeometry geometry() const override { return geometry_; }

 private:
  struct BoxFrame {
    Mat3 rotation;  ///< R_z(yaw)
  };
  GroundGeometry geometry_;
  std::vector<BoxFrame> boxFrames_;                   ///< per box
  std::vector<detail::PaddedHeightfield> fields_;     ///< per heightfield (pointing into geometry_)
  double lowest_;  ///< the lowest point of the geometry [m] (height() where nothing is below)
};

/// Height of heightfield `field`'s interpolant (above) at (x, y) [m], with its gradient and
/// Hessian; (x, y) is clamped to the rectangle.
struct HeightfieldSample {
  double height = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< [-]
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();   ///< [1/m]
};
HeightfieldSample sampleHeightfield(const GroundHeightfield& field, double x, double y);

/// The mu of the last of `patches` containing (x, y) (boundary included), 0 outside every patch.
double patchFriction(const std::vector<FrictionPatch>& patches, double x, double y);

/// The bound above on |Catmull-Rom surface - triangulated surface| for `field` [m].
double heightfieldMismatch(const GroundHeightfield& field);

}  // namespace glissade
