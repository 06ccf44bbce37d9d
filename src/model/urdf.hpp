#pragma once
// URDF as the robot loader reads it (robot_loader.cpp): the links and joints of a <robot>, in
// file order, and the tree they form.
//
// Read: <link name> with an optional <inertial> (<origin xyz rpy>, <mass value>, <inertia ixx ixy
// ixz iyy iyz izz>); <joint name type> with <parent link>, <child link>, optional <origin xyz rpy>
// (default identity), <axis xyz> (default 1 0 0), <limit lower upper> (defaults 0) and <mimic>.
// Everything else (visual, collision, material, transmission, gazebo, ...) is ignored. Numbers
// are read in the C locale; vectors are three numbers separated by spaces.
//
// Checked (an InputError naming the file, the element and what was expected): well-formed XML,
// a <robot> root, names present and unique, known joint types, numbers; every joint joining two
// links that exist; and a tree: every link has at most one parent joint, exactly one link (the
// root) has none, and every link hangs from the root (no cycle, nothing detached).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glissade/model/spatial.hpp"

namespace glissade::detail {

struct UrdfPose {
  Vec3 xyz = Vec3::Zero();
  Vec3 rpy = Vec3::Zero();  ///< roll, pitch, yaw [rad]: R = Rz(yaw) Ry(pitch) Rx(roll)
  /// The pose as a transform, rotation through the unit quaternion of the rpy angles.
  SE3 transform() const;
};

struct UrdfInertial {
  UrdfPose origin;
  double mass = 0.0;
  double ixx = 0.0, ixy = 0.0, ixz = 0.0, iyy = 0.0, iyz = 0.0, izz = 0.0;
};

struct UrdfLink {
  std::string name;
  std::optional<UrdfInertial> inertial;
  int parentJoint = -1;          ///< index into UrdfModel::joints; -1 for the root
  std::vector<int> childJoints;  ///< in file order
};

enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };
const char* toString(UrdfJointType type);

struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::Fixed;
  int parent = -1, child = -1;  ///< link indices
  UrdfPose origin;
  Vec3 axis = Vec3::UnitX();
  std::optional<std::pair<double, double>> limits;  ///< <limit lower upper>
  bool mimic = false;
};

struct UrdfModel {
  std::string file;  ///< for messages
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  int root = 0;      ///< index of the root link

  int linkIndex(const std::string& name) const;   ///< or -1
  int jointIndex(const std::string& name) const;  ///< or -1
  [[noreturn]] void fail(const std::string& element, const std::string& expected) const;
};

std::string linkElement(const std::string& name);
std::string jointElement(const std::string& name);

/// Reads the URDF `text` of `file` (above). Throws InputError.
UrdfModel parseUrdf(const std::string& text, const std::string& file);

}  // namespace glissade::detail
