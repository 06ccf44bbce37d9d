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
//  - The ground: one plane geom per plane of MjcfOptions::ground (contact/ground.hpp geometry),
//    named "ground" (then "ground_1", ...), through its point with its normal as z axis.
//  - One motor actuator (gear 1, no control range) per joint, named like it, in glissade's joint
//    order: MuJoCo's ctrl is glissade's u.
//  - Gravity is the model's. Every number is written in its shortest form that reads back as
//    exactly the same double.
#include <string>

#include "glissade/contact/ground.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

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
  GroundGeometry ground;            ///< the ground's primitives (finite, unit normals); empty: no ground
  bool ellipticCones = true;        ///< cone="elliptic" (exact Coulomb cone) or "pyramidal"
  ContactSoftness contact;
  int solverIterations = 100;       ///< main constraint solver iterations, >= 1
  double solverTolerance = 1e-10;   ///< main constraint solver tolerance [-], >= 0
  int noslipIterations = 0;         ///< noslip post-solver iterations (0: off); removes the slip
                                    ///< that soft friction constraints allow, >= 0
};

/// The MJCF document of `model` (see the top of this file). Throws std::invalid_argument when an
/// option is out of its range.
std::string toMjcf(const Model& model, const MjcfOptions& options = {});

}  // namespace glissade
