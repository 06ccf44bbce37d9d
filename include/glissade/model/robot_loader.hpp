#pragma once
// Loading a robot: a robot YAML file that names a URDF and adds what URDF does not say (the
// floating base, the contact points, the standing pose, the actuator limits, locked joints).
//
// Robot YAML schema (every key is checked; an unknown or duplicated key is an error):
//
//   name: anymal                    # required, a name (1 to kMaxNameBytes bytes, no control characters)
//   urdf: anymal.urdf               # required, string: URDF path, relative to this YAML file
//   base: base                      # required, string: the URDF root link; it gets the floating base
//   feet:                           # list of contact points (the feet); each entry a mapping:
//     - name: LF                    #   required, a name, unique among all contact points
//       link: LF_FOOT               #   required, any URDF link (a link attached by fixed or locked
//                                   #   joints is resolved to the moving body it belongs to)
//       radius: 0.031               #   required, number >= 0 [m]: contact sphere radius, at most
//                                   #   kMaxContactRadiusInRobotSizes times the robot's size
//       offset: [0, 0, 0.02325]     #   optional, 3 numbers [m], default [0, 0, 0]: sphere centre
//                                   #   in the frame of `link`, each at most kMaxRobotLength
//   contacts:                       # list of further contact points (knees, sole corners, hands,
//     - {name: LF_KNEE, link: LF_SHANK, radius: 0.04}  # the base): the same entries as `feet`
//                                   # At least one of feet / contacts must be a non-empty list.
//                                   # Model::contacts() lists the feet first, then `contacts`,
//                                   # each in file order.
//   nominal:                        # required: the standing configuration
//     base_position: [0, 0, 0.49]   #   required, 3 numbers [m], each at most kMaxRobotLength
//     base_orientation: [0, 0, 0, 1]  # optional, quaternion x y z w (unit norm to 1e-6),
//                                   #   default identity
//     joints: {LF_HAA: -0.1, ...}   #   required mapping: exactly the moving, non-locked joints,
//                                   #   each within its URDF position limits [rad or m]
//   effort_limit: 80                # required: one number > 0 for every joint, or a mapping
//                                   #   joint -> number > 0 [N m, or N for prismatic joints]
//   velocity_limit: 15              # required: same form [rad/s, or m/s for prismatic joints]
//   locked_joints: {LF_HAA: 0.0}    # optional mapping joint -> value [rad or m]: the joint is
//                                   #   fixed at that value (within its URDF limits) and the
//                                   #   model loses that degree of freedom
//
// A limit mapping must name every moving, non-locked joint; it may also name locked joints
// (their values are checked, then unused). At least one joint must move: a robot whose joints
// are all fixed or locked has nothing to control.
//
// URDF interpretation:
//  - revolute, continuous and prismatic joints become tree joints (continuous: position limits
//    -inf/+inf; revolute/prismatic: the URDF <limit lower upper>). floating and planar joints,
//    and mimic joints, are rejected. The URDF <limit effort velocity> and <dynamics> are not used.
//  - fixed joints, and locked joints at their locked value, are merged into the parent body:
//    inertias are combined and the frames of the merged links are composed, so a foot (or a
//    descendant joint) on a merged link refers to its moving ancestor with the composed offset.
//  - joint axes are normalized; an origin rpy is R = Rz(yaw) Ry(pitch) Rx(roll).
//  - a link without <inertial> has zero mass; every moving body (base included) must end up with
//    a positive mass and a symmetric positive definite rotational inertia after merging.
//  - magnitudes (see the limits below): an <inertial> mass at most kMaxLinkMass, its inertia
//    entries at most kMaxLinkInertia, every <origin xyz> entry at most kMaxRobotLength; a moving
//    body's mass at least kMinBodyMassRatio of the robot's.
//  - the base link must be the root of the URDF tree (the whole tree is the model).
//  - body order: depth-first, the children of a link in the order their joints appear in the
//    URDF file. (Pinocchio, through urdfdom, visits children sorted by joint name; the two orders
//    agree when joints are written in name order, as in models/anymal.)
//  - the URDF is read by glissade's own strict reader (src/model/urdf.hpp): well-formed XML and a
//    tree of links, checked before anything is built.
//
// Errors: every problem with the files throws glissade::InputError naming the file (the YAML
// file, or the URDF file for problems inside it), the YAML key (dotted: `feet[2].radius`,
// `nominal.joints.LF_HAA`) or the URDF element (`joint 'LF_HAA'`, `link 'LF_SHANK'`), and what
// was expected. Nothing is returned on error.
#include <string>

#include "glissade/model/model.hpp"

namespace glissade {

/// Limits on the magnitudes of a robot description (the loader refuses what is beyond them,
/// naming the file and the key or element): beyond them the dynamics would overflow, lose all
/// precision, or describe no legged robot. The scenario limits (io/scenario.hpp) derive from
/// the robot that passes these. YAML numbers are also at most kMaxInputMagnitude
/// (io/yaml_reader.hpp).
inline constexpr double kMaxRobotLength = 100.0;  ///< [m] URDF <origin xyz> entries, contact offsets,
                                                  ///< the nominal base position
inline constexpr double kMaxLinkMass = 1e6;       ///< [kg] a URDF <inertial> mass
inline constexpr double kMaxLinkInertia = kMaxLinkMass * kMaxRobotLength * kMaxRobotLength;  ///< [kg m^2]
inline constexpr double kMinBodyMassRatio = 1e-9;  ///< a moving body's mass over the robot's total mass
                                                   ///< (lighter makes the mass matrix singular in double)
inline constexpr double kMaxContactRadiusInRobotSizes = 10.0;  ///< contact radius over the robot's size:
                                                               ///< Model::reach(), at least the nominal base height

/// Loads the robot described by the robot YAML file at `yamlPath` (schema above).
/// Throws InputError on any invalid input.
Model loadRobot(const std::string& yamlPath);

}  // namespace glissade
