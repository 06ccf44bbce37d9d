#pragma once
// MuJoCo MJCF of a glissade Model: the same robot for an independent physics engine.
//
// What the document contains
//  - <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>: inertias come only from
//    the explicit <inertial> elements, never from geoms.
//  - One MuJoCo body per glissade body, nested like the tree and written in glissade's body order
//    (depth-first pre-order), so MuJoCo's body ids are glissade's + 1 (0 is the world) and its
//    qpos / qvel follow glissade's q / v order (conversions: sim/mujoco_state.hpp).
//  - The base body is a child of the world at the origin with <freejoint name="floating_base"/>,
//    so its free-joint qpos is the base pose itself.
//  - A child body's pos / quat is the joint placement (glissade's body frame IS its joint frame),
//    its joint (hinge for revolute, slide for prismatic) sits at the body origin with glissade's
//    axis, no range (limits are not part of glissade's dynamics), armature, damping, stiffness
//    and friction loss 0.
//  - <inertial pos mass diaginertia quat>: glissade's body inertia (merged fixed links included)
//    about its centre of mass, as principal moments and principal axes in the body frame. Not
//    fullinertia: MuJoCo 2.2.2's compiler diagonalizes that only to ~1e-7 relative (its Jacobi
//    iteration stops at rotations below ~1e-6 rad); our own eigendecomposition keeps MuJoCo's
//    inertia equal to ours to round-off (tests/sim/test_mjcf.cpp compares them to 1e-13).
//  - Every contact point (Model::contacts) is a site (for positions / Jacobians) and a sphere geom
//    of its radius at its offset, both named like the contact point. These spheres are the only
//    colliding geoms of the robot: they have contype 1 / conaffinity 0, the ground contype 0 /
//    conaffinity 1, so they touch the ground but not each other; links carry no geometry at all.
//    MuJoCo requires positive sizes, so a point contact (radius 0) gets a sphere of
//    kMinimumFootRadius.
//  - The ground (MjcfOptions::ground, contact/ground.hpp's geometry): world geoms named "ground",
//    "ground_1", "ground_2", ... in the order they are written: the planes, then the boxes, then
//    the heightfields, each in its list's order.
//     plane: a plane geom through its point with its normal as z axis (size 0 0 1: infinite).
//     box: a box geom of size = the half extents at the centre, euler="0 0 yaw" (about world z).
//     heightfield: an <hfield> asset named like its geom, nrow = rows, ncol = cols, size =
//       (sizeX / 2, sizeY / 2, range, lowest - base), and an hfield geom at (origin.x + sizeX / 2,
//       origin.y + sizeY / 2, lowest), where lowest is the lowest height and range = highest -
//       lowest (1 m when all heights are equal: MuJoCo's sizes must be > 0). MuJoCo's hfield row r
//       lies at y = -sizeY / 2 + r * sizeY / (rows - 1) in the geom frame, column c likewise in x,
//       so its row order is glissade's and its sample (r, c) is glissade's. MuJoCo 2.2.2's MJCF
//       cannot carry elevation data (hfield has no `elevation` attribute, and file data would need
//       a second file), so the document's hfields are flat: compileMjcf() writes the samples,
//       (height - lowest) / range, into the compiled model (as MuJoCo's float; the surface then
//       passes through every sample to float precision, ~6e-8 of the range). MuJoCo's surface is
//       the triangulation of the samples (Terrain's interpolant differs from it by at most
//       heightfieldMismatch()), with the solid down to base and vertical walls along the
//       rectangle's border, which Terrain's heightfield does not have (terrain.hpp: no skirt).
//    Friction: every ground geom carries the Coulomb coefficient that applies on it: the options'
//    friction, or inside a friction patch the patch's mu (the last patch containing the point, as
//    contact/terrain.hpp). MuJoCo's friction is per geom, so with patches the ground is cut along
//    the patch boundaries:
//     a horizontal plane (normal exactly (0, 0, 1)) becomes boxes tiling it: the rectangle that
//       spans every patch, widened by kGroundTileReach on each side, cut along every patch's x and
//       y boundaries; each tile's top face lies in the plane and it is kGroundTileReach deep. The
//       plane ends kGroundTileReach beyond the outermost patch edge.
//     a box of yaw 0 whose footprint overlaps a patch (their interiors intersect) becomes boxes
//       cut the same way along the patch boundaries that cross it; other boxes stay whole.
//     each piece's friction is the one at its centre (a piece lies entirely inside or outside
//       each patch).
//    What cannot be cut is rejected (std::invalid_argument naming the primitive): with any patch, a
//    plane that is not horizontal (a slope or a wall: the patch's mu would apply on a strip of it);
//    a yawed box whose bounding rectangle overlaps a patch; a heightfield whose rectangle overlaps
//    a patch (its interior). A patch of zero width has no effect in MuJoCo.
//    Where MuJoCo and glissade differ: glissade takes the mu at the sphere centre, MuJoCo the mu of
//    the geom touched, so they differ within a foot radius of a patch boundary (there a sphere
//    also touches both neighbouring tiles: two contacts, each with its tile's mu).
//    Ground geoms have contype 0 / conaffinity 1 and the contact attributes of the feet except for
//    friction; a ground geom whose friction differs from the feet's gets priority="1", so that
//    MuJoCo takes its friction for the contact (without priority MuJoCo mixes two geoms' friction
//    by their maximum). Without patches every ground geom has the options' friction and no
//    priority: a ground of planes is one plane geom per plane with the feet's contact attributes.
//    tests/sim/test_mujoco_terrain.cpp compares MuJoCo's contacts on this ground with Terrain's.
//  - One motor actuator (gear 1, no control range) per joint, named like it, in glissade's joint
//    order: MuJoCo's ctrl is glissade's u.
//  - Gravity is the model's. Every number is written in its shortest form that reads back as
//    exactly the same double.
#include <string>

#include "glissade/contact/ground.hpp"
#include "glissade/model/model.hpp"
#include "glissade/sim/mujoco_model.hpp"

namespace glissade {

/// How far the boxes that tile a plane cut along friction patches reach beyond the outermost patch
/// edge, horizontally, and how deep they are [m] (sim/mjcf.hpp, friction).
inline constexpr double kGroundTileReach = 100.0;

/// Radius given to the MuJoCo sphere (and site) of a point contact [m]: MuJoCo sizes must be > 0.
inline constexpr double kMinimumFootRadius = 1e-6;

/// MuJoCo's soft-constraint parameters of the contact-ground contacts (MJCF solref / solimp).
///
/// MuJoCo resolves a contact as a spring-damper acting on the constraint violation, mixed with the
/// hard solution by the impedance d in (0, 1). The defaults approach hard contact as far as
/// MuJoCo's integrator allows:
///  - timeConstant 0.002 s (MuJoCo's default 0.02 s): the violation decays 10x faster. MuJoCo
///    (refsafe, on by default) raises it to 2 * timestep, so with timestep 1 ms it is used as is;
///    a smaller value would only be clamped.
///  - dampingRatio 1: critically damped, no bounce.
///  - impedance 0.99 -> 0.99 over 1 mm (MuJoCo's default 0.9 -> 0.95): 99 % of the constraint force
///    is the hard one at any penetration, 1 % is the regularizing spring.
struct ContactSoftness {
  double timeConstant = 0.002;     ///< solref[0] [s], > 0
  double dampingRatio = 1.0;       ///< solref[1] [-], > 0
  double impedanceMin = 0.99;      ///< solimp[0] (d at zero penetration) [-], in (0, 1)
  double impedanceMax = 0.99;      ///< solimp[1] (d at `impedanceWidth`) [-], in (0, 1)
  double impedanceWidth = 0.001;   ///< solimp[2] [m], > 0
  double impedanceMidpoint = 0.5;  ///< solimp[3] [-], in (0, 1)
  double impedancePower = 2.0;     ///< solimp[4] [-], >= 1
};

/// Physics options of the generated document (MJCF <option> and the ground / contact geoms).
struct MjcfOptions {
  double timestep = 0.001;          ///< [s], > 0
  double friction = 0.7;            ///< Coulomb coefficient mu of the contact-ground contacts [-], >= 0
  GroundGeometry ground;            ///< the ground's primitives and friction patches (valid for a
                                    ///< Terrain, contact/terrain.hpp, and representable: see above);
                                    ///< no primitive: no ground
  bool ellipticCones = true;        ///< cone="elliptic" (exact Coulomb cone) or "pyramidal"
  ContactSoftness contact;
  int solverIterations = 100;       ///< main constraint solver iterations, >= 1
  double solverTolerance = 1e-10;   ///< main constraint solver tolerance [-], >= 0
  int noslipIterations = 0;         ///< noslip post-solver iterations (0: off); removes the slip
                                    ///< that soft friction constraints allow, >= 0
};

/// Why MuJoCo cannot represent the ground `ground` (the rejections above, naming the primitive),
/// or "" when it can.
std::string mujocoGroundProblem(const GroundGeometry& ground);

/// The MJCF document of `model` (see the top of this file). Throws std::invalid_argument when an
/// option is out of its range, the ground is not a valid Terrain's geometry (the Terrain
/// constructor's message) or cannot be represented (above).
std::string toMjcf(const Model& model, const MjcfOptions& options = {});

/// The compiled MuJoCo model of toMjcf(model, options) with the heightfields' elevation data
/// written in (above): the model to simulate. `name` labels it in error messages. Throws as
/// toMjcf and MujocoModel::fromXml.
MujocoModel compileMjcf(const Model& model, const MjcfOptions& options = {}, const std::string& name = "model.xml");

}  // namespace glissade
