#include "glissade/model/robot_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "urdf.hpp"

namespace glissade {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// URDF (urdf.hpp reads it and checks that it is a tree).

using detail::UrdfJoint;
using detail::UrdfJointType;
using detail::UrdfLink;
using detail::UrdfModel;
using detail::jointElement;
using detail::linkElement;

UrdfModel loadUrdf(const YamlReader& yaml, const std::string& relative) {
  const std::string file = (fs::path(yaml.file()).parent_path() / relative).string();  // an absolute path stays as is
  const std::optional<std::string> text = readTextFile(file);
  if (!text) yaml.fail("urdf", "a readable URDF file, relative to the robot YAML (cannot read '" + file + "')");
  return detail::parseUrdf(*text, file);
}

bool finite(const SE3& X) { return X.R.allFinite() && X.p.allFinite(); }

/// An <origin xyz> within kMaxRobotLength of its frame, entry by entry.
bool withinReach(const Vec3& xyz) { return (xyz.array().abs() <= kMaxRobotLength).all(); }
const std::string kOriginLimit = "<origin xyz> entries of at most " + formatNumber(kMaxRobotLength) + " m";

double smallestEigenvalue(const Mat3& I) {
  return Eigen::SelfAdjointEigenSolver<Mat3>(I, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

/// The link's inertia in its own frame (zero without <inertial>).
Inertia linkInertia(const UrdfModel& u, const UrdfLink& link) {
  if (!link.inertial) return {};
  const detail::UrdfInertial& in = *link.inertial;
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const SE3 X = in.origin.transform();
  const std::string element = linkElement(link.name);
  if (!std::isfinite(in.mass) || !I.allFinite() || !finite(X)) u.fail(element, "an <inertial> with finite values");
  if (in.mass < 0.0) u.fail(element, "an <inertial> mass >= 0 (got " + formatNumber(in.mass) + " kg)");
  if (in.mass > kMaxLinkMass)
    u.fail(element, "an <inertial> mass of at most " + formatNumber(kMaxLinkMass) + " kg (got " + formatNumber(in.mass) + " kg)");
  if (!(I.cwiseAbs().maxCoeff() <= kMaxLinkInertia))
    u.fail(element, "<inertia> entries of at most " + formatNumber(kMaxLinkInertia) + " kg m^2 (got " +
                        formatNumber(I.cwiseAbs().maxCoeff()) + ")");
  if (!withinReach(in.origin.xyz)) u.fail(element, "an <inertial> with " + kOriginLimit);
  const double lambda = smallestEigenvalue(I);
  if (lambda < -1e-12 * I.norm())
    u.fail(element, "a positive semi-definite <inertia> (smallest eigenvalue " + formatNumber(lambda) + ")");
  return Inertia{in.mass, Vec3::Zero(), I}.transformed(X);
}

/// A moving body (a link and everything fixed to it) must be a proper rigid body, not so light
/// against the whole robot (`totalMass`) that the mass matrix loses it to rounding.
void checkBody(const UrdfModel& u, const BodySpec& b, double totalMass) {
  const std::string element = linkElement(b.name);
  const std::string what = " for the moving body made of this link and the links fixed to it";
  if (!(b.inertia.mass > 0.0)) u.fail(element, "a positive mass" + what + " (got " + formatNumber(b.inertia.mass) + " kg)");
  if (!(b.inertia.mass >= kMinBodyMassRatio * totalMass))
    u.fail(element, "a mass of at least " + formatNumber(kMinBodyMassRatio) + " of the robot's " + formatNumber(totalMass) + " kg" +
                        what + " (got " + formatNumber(b.inertia.mass) + " kg)");
  const double lambda = smallestEigenvalue(b.inertia.inertiaCom);
  if (!(lambda > 1e-12 * b.inertia.inertiaCom.norm()))
    u.fail(element, "a positive definite rotational inertia" + what + " (smallest eigenvalue " + formatNumber(lambda) + ")");
}

SE3 jointOrigin(const UrdfModel& u, const UrdfJoint& j) {
  const SE3 X = j.origin.transform();
  if (!finite(X)) u.fail(jointElement(j.name), "an <origin> with finite values");
  if (!withinReach(j.origin.xyz)) u.fail(jointElement(j.name), "an " + kOriginLimit);
  return X;
}

bool isMovingType(UrdfJointType type) {
  return type == UrdfJointType::Revolute || type == UrdfJointType::Continuous || type == UrdfJointType::Prismatic;
}

JointType treeJointType(const UrdfModel& u, const UrdfJoint& j) {
  if (!isMovingType(j.type))
    u.fail(jointElement(j.name), std::string("a revolute, continuous, prismatic or fixed joint (got ") + toString(j.type) +
                                     "; only the base is floating)");
  return j.type == UrdfJointType::Prismatic ? JointType::Prismatic : JointType::Revolute;
}

Vec3 jointAxis(const UrdfModel& u, const UrdfJoint& j) {
  const Vec3 a = j.axis;
  if (!a.allFinite() || !(a.norm() > 1e-12)) u.fail(jointElement(j.name), "a non-zero finite <axis>");
  return a.normalized();
}

/// Position limits [lower, upper]: +-infinity for continuous joints.
std::pair<double, double> positionLimits(const UrdfModel& u, const UrdfJoint& j) {
  if (j.type == UrdfJointType::Continuous)
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  if (!j.limits) u.fail(jointElement(j.name), "a <limit> element");
  const auto [lower, upper] = *j.limits;
  if (!(lower <= upper))
    u.fail(jointElement(j.name), "<limit> lower <= upper (got " + formatNumber(lower) + " > " + formatNumber(upper) + ")");
  return {lower, upper};
}

SE3 jointMotion(JointType type, const Vec3& axis, double value) {
  SE3 X;
  if (type == JointType::Revolute)
    X.R = Eigen::AngleAxisd(value, axis).toRotationMatrix();
  else
    X.p = value * axis;
  return X;
}

// ---------------------------------------------------------------------------------------------
// The kinematic tree: URDF links merged into moving bodies.

/// Where a URDF link ended up: the body it belongs to and its frame in that body's frame.
struct LinkFrame {
  int body = 0;
  SE3 inBody;
};

struct Tree {
  std::vector<BodySpec> bodies;                 ///< depth-first, children in URDF file order
  std::vector<double> lower, upper;             ///< position limits per joint (bodies 1..)
  std::map<std::string, LinkFrame> links;       ///< every URDF link
};

class TreeBuilder {
 public:
  TreeBuilder(const UrdfModel& urdf, const std::vector<LockedJoint>& locked) : urdf_(urdf), locked_(locked) {}

  /// The links in depth-first pre-order from the base, the child joints of a link in file order
  /// (an explicit stack: the depth of the tree does not reach the call stack).
  Tree build(int base) {
    BodySpec root;
    root.name = urdf_.links[base].name;
    tree_.bodies.push_back(std::move(root));
    struct Visit {
      int link;
      int body;   // the body the link belongs to; the parent body when `joint` makes a new one
      SE3 X;      // the link's frame in that body's frame; the joint placement for a new body
      int joint;  // a moving joint whose child starts a new body, or -1
    };
    std::vector<Visit> stack = {{base, 0, SE3::Identity(), -1}};
    std::vector<Visit> children;
    while (!stack.empty()) {
      Visit v = stack.back();
      stack.pop_back();
      const UrdfLink& link = urdf_.links[v.link];
      if (v.joint >= 0) {  // bodies are numbered in the order they are visited: depth-first pre-order
        const UrdfJoint& joint = urdf_.joints[v.joint];
        const auto [lower, upper] = positionLimits(urdf_, joint);
        BodySpec b;
        b.name = link.name;
        b.parent = v.body;
        b.jointName = joint.name;
        b.jointType = treeJointType(urdf_, joint);
        b.axis = jointAxis(urdf_, joint);
        b.placement = v.X;
        tree_.bodies.push_back(std::move(b));
        tree_.lower.push_back(lower);
        tree_.upper.push_back(upper);
        v.body = static_cast<int>(tree_.bodies.size()) - 1;
        v.X = SE3::Identity();
      }
      tree_.links[link.name] = {v.body, v.X};
      tree_.bodies[v.body].inertia = tree_.bodies[v.body].inertia.merged(linkInertia(urdf_, link).transformed(v.X));
      children.clear();
      for (const int k : link.childJoints) {
        const UrdfJoint& joint = urdf_.joints[k];
        const SE3 origin = v.X * jointOrigin(urdf_, joint);
        if (joint.type == UrdfJointType::Fixed) {
          children.push_back({joint.child, v.body, origin, -1});
          continue;
        }
        const JointType type = treeJointType(urdf_, joint);
        const Vec3 axis = jointAxis(urdf_, joint);
        if (const LockedJoint* lock = findLocked(joint.name)) {
          children.push_back({joint.child, v.body, origin * jointMotion(type, axis, lock->value), -1});
          continue;
        }
        if (joint.mimic) urdf_.fail(jointElement(joint.name), "an independent joint (mimic joints are not supported; lock it)");
        children.push_back({joint.child, v.body, origin, k});
      }
      for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(*c);  // visited in file order
    }
    double totalMass = 0.0;
    for (const BodySpec& b : tree_.bodies) totalMass += std::max(b.inertia.mass, 0.0);
    for (const BodySpec& b : tree_.bodies) checkBody(urdf_, b, totalMass);
    return std::move(tree_);
  }

 private:
  const LockedJoint* findLocked(const std::string& name) const {
    for (const LockedJoint& l : locked_)
      if (l.name == name) return &l;
    return nullptr;
  }

  const UrdfModel& urdf_;
  const std::vector<LockedJoint>& locked_;
  Tree tree_;
};

// ---------------------------------------------------------------------------------------------
// The robot YAML sections.

int baseLink(const YamlReader& yaml, const UrdfModel& u, const std::string& name) {
  const int link = u.linkIndex(name);
  if (link < 0) yaml.fail("base", "a link of the URDF '" + u.file + "' (no link named '" + name + "')");
  if (link != u.root)
    yaml.fail("base", "the root link of the URDF '" + u.file + "', '" + u.links[u.root].name + "' ('" + name +
                          "' hangs from joint '" + u.joints[u.links[link].parentJoint].name + "')");
  return link;
}

std::vector<LockedJoint> lockedJoints(const YamlReader& yaml, const UrdfModel& u, const YAML::Node& node) {
  std::vector<LockedJoint> locked;
  if (!node.IsDefined()) return locked;
  for (const auto& [name, value] : yaml.entries(node, "locked_joints")) {
    const std::string key = joinKey("locked_joints", name);
    const int index = u.jointIndex(name);
    if (index < 0) yaml.fail(key, "a joint of the URDF '" + u.file + "' (no joint named '" + name + "')");
    const UrdfJoint& j = u.joints[index];
    if (!isMovingType(j.type))
      yaml.fail(key, std::string("a revolute, continuous or prismatic joint to lock (got a ") + toString(j.type) + " joint)");
    const double q = yaml.number(value, key);
    if (j.type != UrdfJointType::Continuous && j.limits && !(q >= j.limits->first && q <= j.limits->second))
      yaml.fail(key, "a value within the joint limits [" + formatNumber(j.limits->first) + ", " +
                         formatNumber(j.limits->second) + "] (got " + formatNumber(q) + ")");
    locked.push_back({name, q});
  }
  return locked;
}

bool isLocked(const std::vector<LockedJoint>& locked, const std::string& name) {
  return std::any_of(locked.begin(), locked.end(), [&](const LockedJoint& l) { return l.name == name; });
}

/// The tree joint names (bodies 1..) in v order.
std::vector<std::string> jointNames(const Tree& tree) {
  std::vector<std::string> names;
  for (std::size_t i = 1; i < tree.bodies.size(); ++i) names.push_back(tree.bodies[i].jointName);
  return names;
}

/// Index of `name` among the tree joints; otherwise fails with why `name` is not one.
int treeJoint(const YamlReader& yaml, const UrdfModel& u, const std::vector<std::string>& joints,
              const std::vector<LockedJoint>& locked, const std::string& key, const std::string& name) {
  const auto it = std::find(joints.begin(), joints.end(), name);
  if (it != joints.end()) return static_cast<int>(it - joints.begin());
  if (isLocked(locked, name)) yaml.fail(key, "a moving joint ('" + name + "' is locked in locked_joints)");
  if (u.jointIndex(name) >= 0) yaml.fail(key, "a moving joint ('" + name + "' is a fixed joint)");
  yaml.fail(key, "a moving joint of the URDF '" + u.file + "' (unknown joint '" + name + "')");
}

/// Appends the contact points listed under `section` ("feet" or "contacts") to `out`.
void contactPoints(const YamlReader& yaml, const UrdfModel& u, const Tree& tree, const YAML::Node& node, const char* section,
                   std::vector<ContactPoint>& out) {
  if (!node.IsSequence() || node.size() == 0)
    yaml.fail(section, "a non-empty list of contact points" + YamlReader::found(node));
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string key = indexKey(section, i);
    const YAML::Node entry = node[i];
    yaml.checkKeys(entry, key, {"name", "link", "radius", "offset"});
    ContactPoint f;
    f.name = yaml.name(yaml.required(entry, key, "name"), joinKey(key, "name"));
    if (std::any_of(out.begin(), out.end(), [&](const ContactPoint& o) { return o.name == f.name; }))
      yaml.fail(joinKey(key, "name"), "a unique contact point name ('" + f.name + "' is used twice)");
    const std::string link = yaml.string(yaml.required(entry, key, "link"), joinKey(key, "link"));
    const auto frame = tree.links.find(link);
    if (frame == tree.links.end())
      yaml.fail(joinKey(key, "link"), "a link of the URDF '" + u.file + "' (no link named '" + link + "')");
    f.radius = yaml.number(yaml.required(entry, key, "radius"), joinKey(key, "radius"));
    if (!(f.radius >= 0.0)) yaml.fail(joinKey(key, "radius"), "a radius >= 0 [m] (got " + formatNumber(f.radius) + ")");
    const YAML::Node offset = entry["offset"];
    const Vec3 local = offset.IsDefined() ? Vec3(yaml.numbers(offset, joinKey(key, "offset"), 3)) : Vec3::Zero();
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(local[i]) <= kMaxRobotLength))
        yaml.fail(indexKey(joinKey(key, "offset"), i),
                  "at most " + formatNumber(kMaxRobotLength) + " m (got " + formatNumber(local[i]) + ")");
    f.body = frame->second.body;
    f.offset = frame->second.inBody.apply(local);
    out.push_back(std::move(f));
  }
}

/// effort_limit / velocity_limit: one positive number, or a mapping joint -> positive number.
Eigen::VectorXd perJointLimit(const YamlReader& yaml, const UrdfModel& u, const std::vector<std::string>& joints,
                              const std::vector<LockedJoint>& locked, const YAML::Node& node, const std::string& key) {
  const int n = static_cast<int>(joints.size());
  if (node.IsScalar()) return Eigen::VectorXd::Constant(n, yaml.positive(node, key));
  if (!node.IsMap()) yaml.fail(key, "a positive number, or a mapping joint -> positive number" + YamlReader::found(node));
  Eigen::VectorXd limit = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  for (const auto& [name, value] : yaml.entries(node, key)) {
    const std::string k = joinKey(key, name);
    const double x = yaml.positive(value, k);
    if (isLocked(locked, name)) continue;  // allowed, unused
    limit[treeJoint(yaml, u, joints, locked, k, name)] = x;
  }
  for (int j = 0; j < n; ++j)
    if (std::isnan(limit[j])) yaml.fail(joinKey(key, joints[j]), "a value for every moving joint, or one number for all (missing)");
  return limit;
}

Eigen::VectorXd nominal(const YamlReader& yaml, const UrdfModel& u, const Tree& tree, const std::vector<std::string>& joints,
                        const std::vector<LockedJoint>& locked, const YAML::Node& node) {
  const std::string key = "nominal";
  yaml.checkKeys(node, key, {"base_position", "base_orientation", "joints"});
  const int nu = static_cast<int>(joints.size());
  Eigen::VectorXd q(7 + nu);
  q.head<3>() = yaml.numbers(yaml.required(node, key, "base_position"), joinKey(key, "base_position"), 3);
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(q[i]) <= kMaxRobotLength))
      yaml.fail(indexKey(joinKey(key, "base_position"), i),
                "at most " + formatNumber(kMaxRobotLength) + " m (got " + formatNumber(q[i]) + ")");
  const YAML::Node orientation = node["base_orientation"];
  if (orientation.IsDefined()) {
    const std::string k = joinKey(key, "base_orientation");
    const Eigen::Vector4d quat = yaml.numbers(orientation, k, 4);
    if (std::abs(quat.norm() - 1.0) > 1e-6)
      yaml.fail(k, "a unit quaternion x y z w (got norm " + formatNumber(quat.norm()) + ")");
    q.segment<4>(3) = quat.normalized();
  } else {
    q.segment<4>(3) << 0.0, 0.0, 0.0, 1.0;
  }
  const std::string jkey = joinKey(key, "joints");
  const YAML::Node values = yaml.required(node, key, "joints");
  q.tail(nu).setConstant(std::numeric_limits<double>::quiet_NaN());
  for (const auto& [name, value] : yaml.entries(values, jkey)) {
    const std::string k = joinKey(jkey, name);
    const int j = treeJoint(yaml, u, joints, locked, k, name);
    const double x = yaml.number(value, k);
    if (!(x >= tree.lower[j] && x <= tree.upper[j]))
      yaml.fail(k, "a value within the joint limits [" + formatNumber(tree.lower[j]) + ", " + formatNumber(tree.upper[j]) + "] (got " +
                       formatNumber(x) + ")");
    q[7 + j] = x;
  }
  for (int j = 0; j < nu; ++j)
    if (std::isnan(q[7 + j])) yaml.fail(joinKey(jkey, joints[j]), "a value for every moving, non-locked joint (missing)");
  return q;
}

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

Model loadRobot(const std::string& yamlPath) {
  const YamlReader yaml(yamlPath);
  const YAML::Node root = loadYamlFile(yamlPath, "robot YAML file");
  yaml.checkKeys(root, "",
                 {"name", "urdf", "base", "feet", "contacts", "nominal", "effort_limit", "velocity_limit", "locked_joints"});
  ModelSpec spec;
  spec.name = yaml.name(yaml.required(root, "", "name"), "name");
  const UrdfModel u = loadUrdf(yaml, yaml.string(yaml.required(root, "", "urdf"), "urdf"));
  const int base = baseLink(yaml, u, yaml.string(yaml.required(root, "", "base"), "base"));
  spec.locked = lockedJoints(yaml, u, root["locked_joints"]);

  Tree tree = TreeBuilder(u, spec.locked).build(base);
  const std::vector<std::string> joints = jointNames(tree);
  if (joints.empty()) {  // nothing to control: every joint fixed, or locked
    if (!spec.locked.empty())
      yaml.fail("locked_joints", "at least one moving joint left unlocked (all " + std::to_string(spec.locked.size()) +
                                     " moving joints of the URDF are locked)");
    u.fail("", "at least one revolute, continuous or prismatic joint (every joint is fixed: the robot has nothing to move)");
  }
  if (!root["feet"] && !root["contacts"]) yaml.fail("feet", "a list of contact points (feet and/or contacts)");
  if (root["feet"]) contactPoints(yaml, u, tree, root["feet"], "feet", spec.contacts);
  if (root["contacts"]) contactPoints(yaml, u, tree, root["contacts"], "contacts", spec.contacts);
  spec.qNominal = nominal(yaml, u, tree, joints, spec.locked, yaml.required(root, "", "nominal"));
  spec.effortLimit = perJointLimit(yaml, u, joints, spec.locked, yaml.required(root, "", "effort_limit"), "effort_limit");
  spec.velocityLimit =
      perJointLimit(yaml, u, joints, spec.locked, yaml.required(root, "", "velocity_limit"), "velocity_limit");
  spec.positionLower = toVector(tree.lower);
  spec.positionUpper = toVector(tree.upper);
  spec.bodies = std::move(tree.bodies);
  const std::size_t feet = root["feet"] ? root["feet"].size() : 0;
  std::optional<Model> model;
  try {
    model = Model::build(std::move(spec));
  } catch (const std::invalid_argument& e) {
    throw InputError(yamlPath, "", std::string("a valid model (") + e.what() + ")");
  }
  // Contact radii against the robot's size (its reach, at least its standing height).
  const double size = std::max(model->reach(), model->qNominal()[2]), limit = kMaxContactRadiusInRobotSizes * size;
  for (int c = 0; c < model->ncontacts(); ++c)
    if (!(model->contact(c).radius <= limit)) {
      const std::size_t i = static_cast<std::size_t>(c);
      const std::string key = i < feet ? indexKey("feet", i) : indexKey("contacts", i - feet);
      yaml.fail(joinKey(key, "radius"), "a radius of at most " + formatNumber(limit) + " m (" +
                                            formatNumber(kMaxContactRadiusInRobotSizes) + " times the robot's size " +
                                            formatNumber(size) + " m; got " + formatNumber(model->contact(c).radius) + ")");
    }
  return std::move(*model);
}

}  // namespace glissade
