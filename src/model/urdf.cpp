#include "urdf.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

#include <Eigen/Geometry>

#include "glissade/io/input_error.hpp"
#include "xml.hpp"

namespace glissade::detail {

namespace {

/// The number in `text` (C locale, an optional leading '+'), or nothing.
std::optional<double> toNumber(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t' || text.front() == '\n' || text.front() == '\r'))
    text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\n' || text.back() == '\r'))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double x = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return x;
}

class UrdfReader {
 public:
  UrdfReader(UrdfModel& model) : m_(model) {}

  void read(const XmlElement& robot) {
    for (const XmlElement& e : robot.children)
      if (e.name == "link") link(e);
    for (const XmlElement& e : robot.children)
      if (e.name == "joint") joint(e);
    tree();
  }

 private:
  std::string at(const XmlElement& e) const { return " (line " + std::to_string(e.line) + ")"; }

  const std::string& attribute(const XmlElement& e, const char* name, const std::string& element) const {
    const std::string* value = e.attribute(name);
    if (!value) m_.fail(element, "a " + std::string(name) + " attribute on <" + e.name + ">" + at(e));
    return *value;
  }
  const XmlElement* child(const XmlElement& e, const char* name, const std::string& element) const {
    const XmlElement* found = nullptr;
    for (const XmlElement& c : e.children)
      if (c.name == name) {
        if (found) m_.fail(element, "one <" + std::string(name) + "> in <" + e.name + ">" + at(c));
        found = &c;
      }
    return found;
  }
  double number(const XmlElement& e, const char* name, const std::string& element, std::optional<double> fallback) const {
    const std::string* value = e.attribute(name);
    if (!value) {
      if (fallback) return *fallback;
      m_.fail(element, "a " + std::string(name) + " attribute on <" + e.name + ">" + at(e));
    }
    const std::optional<double> x = toNumber(*value);
    if (!x) m_.fail(element, "a number in " + std::string(name) + "=\"" + *value + "\" of <" + e.name + ">" + at(e));
    return *x;
  }
  Vec3 vector(const XmlElement& e, const char* name, const std::string& element, const Vec3& fallback) const {
    const std::string* value = e.attribute(name);
    if (!value) return fallback;
    Vec3 v;
    int count = 0;
    std::size_t pos = 0;
    const std::string& s = *value;
    while (pos < s.size()) {
      while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
      if (pos == s.size()) break;
      std::size_t end = pos;
      while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
      const std::optional<double> x = toNumber(std::string_view(s).substr(pos, end - pos));
      if (!x || count == 3) m_.fail(element, "three numbers in " + std::string(name) + "=\"" + s + "\" of <" + e.name + ">" + at(e));
      v[count++] = *x;
      pos = end;
    }
    if (count != 3) m_.fail(element, "three numbers in " + std::string(name) + "=\"" + s + "\" of <" + e.name + ">" + at(e));
    return v;
  }
  UrdfPose pose(const XmlElement* e, const std::string& element) const {
    UrdfPose p;
    if (!e) return p;
    p.xyz = vector(*e, "xyz", element, Vec3::Zero());
    p.rpy = vector(*e, "rpy", element, Vec3::Zero());
    return p;
  }

  void link(const XmlElement& e) {
    UrdfLink l;
    l.name = attribute(e, "name", "");
    const std::string element = linkElement(l.name);
    if (index_.count(l.name)) m_.fail(element, "a unique link name (a second <link name=\"" + l.name + "\">" + at(e) + ")");
    if (const XmlElement* in = child(e, "inertial", element)) {
      UrdfInertial i;
      i.origin = pose(child(*in, "origin", element), element);
      const XmlElement* mass = child(*in, "mass", element);
      if (!mass) m_.fail(element, "a <mass> in <inertial>" + at(*in));
      i.mass = number(*mass, "value", element, std::nullopt);
      const XmlElement* inertia = child(*in, "inertia", element);
      if (!inertia) m_.fail(element, "an <inertia> in <inertial>" + at(*in));
      for (const auto& [name, value] : {std::pair{"ixx", &i.ixx}, std::pair{"ixy", &i.ixy}, std::pair{"ixz", &i.ixz},
                                        std::pair{"iyy", &i.iyy}, std::pair{"iyz", &i.iyz}, std::pair{"izz", &i.izz}})
        *value = number(*inertia, name, element, std::nullopt);
      l.inertial = i;
    }
    index_[l.name] = static_cast<int>(m_.links.size());
    m_.links.push_back(std::move(l));
  }

  void joint(const XmlElement& e) {
    UrdfJoint j;
    j.name = attribute(e, "name", "");
    const std::string element = jointElement(j.name);
    if (jointIndex_.count(j.name)) m_.fail(element, "a unique joint name (a second <joint name=\"" + j.name + "\">" + at(e) + ")");
    const std::string& type = attribute(e, "type", element);
    const std::pair<const char*, UrdfJointType> types[] = {
        {"revolute", UrdfJointType::Revolute}, {"continuous", UrdfJointType::Continuous},
        {"prismatic", UrdfJointType::Prismatic}, {"fixed", UrdfJointType::Fixed},
        {"floating", UrdfJointType::Floating}, {"planar", UrdfJointType::Planar}};
    bool known = false;
    for (const auto& [name, value] : types)
      if (type == name) {
        j.type = value;
        known = true;
      }
    if (!known)
      m_.fail(element, "a URDF joint type: revolute, continuous, prismatic, fixed, floating or planar (got '" + type + "')");
    for (const auto& [tag, index] : {std::pair{"parent", &j.parent}, std::pair{"child", &j.child}}) {
      const XmlElement* c = child(e, tag, element);
      if (!c) m_.fail(element, "a <" + std::string(tag) + " link=...>" + at(e));
      const std::string& name = attribute(*c, "link", element);
      const auto it = index_.find(name);
      if (it == index_.end()) m_.fail(element, "a " + std::string(tag) + " link that exists (no link named '" + name + "')");
      *index = it->second;
    }
    if (j.parent == j.child) m_.fail(element, "a joint between two different links");
    j.origin = pose(child(e, "origin", element), element);
    if (const XmlElement* axis = child(e, "axis", element)) j.axis = vector(*axis, "xyz", element, Vec3::UnitX());
    if (const XmlElement* limit = child(e, "limit", element))
      j.limits = std::pair{number(*limit, "lower", element, 0.0), number(*limit, "upper", element, 0.0)};
    j.mimic = child(e, "mimic", element) != nullptr;
    jointIndex_[j.name] = static_cast<int>(m_.joints.size());
    m_.joints.push_back(std::move(j));
  }

  /// Parents and children, the root, and that every link hangs from it.
  void tree() {
    if (m_.links.empty()) m_.fail("", "at least one <link>");
    for (int k = 0; k < static_cast<int>(m_.joints.size()); ++k) {
      const UrdfJoint& j = m_.joints[k];
      UrdfLink& child = m_.links[j.child];
      if (child.parentJoint >= 0)
        m_.fail(linkElement(child.name), "a link with one parent joint (joints '" + m_.joints[child.parentJoint].name +
                                             "' and '" + j.name + "' both have it as child)");
      child.parentJoint = k;
      m_.links[j.parent].childJoints.push_back(k);
    }
    std::vector<int> roots;
    for (int i = 0; i < static_cast<int>(m_.links.size()); ++i)
      if (m_.links[i].parentJoint < 0) roots.push_back(i);
    if (roots.empty()) m_.fail("", "a tree of links (every link has a parent joint: the joints form a cycle)");
    if (roots.size() > 1)
      m_.fail("", "a tree of links with one root (links '" + m_.links[roots[0]].name + "' and '" + m_.links[roots[1]].name +
                      "' have no parent joint)");
    m_.root = roots[0];
    // Every link reachable from the root (an explicit stack: no recursion).
    std::vector<char> reached(m_.links.size(), 0);
    std::vector<int> stack = {m_.root};
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      reached[i] = 1;
      for (const int k : m_.links[i].childJoints) stack.push_back(m_.joints[k].child);
    }
    for (std::size_t i = 0; i < m_.links.size(); ++i)
      if (!reached[i])
        m_.fail(linkElement(m_.links[i].name), "a link that hangs from the root link '" + m_.links[m_.root].name +
                                                   "' (its joints form a cycle detached from the tree)");
  }

  UrdfModel& m_;
  std::map<std::string, int> index_, jointIndex_;
};

}  // namespace

SE3 UrdfPose::transform() const {
  // The unit quaternion of R = Rz(yaw) Ry(pitch) Rx(roll), from the half angles.
  const double phi = rpy.x() / 2.0, the = rpy.y() / 2.0, psi = rpy.z() / 2.0;
  double x = std::sin(phi) * std::cos(the) * std::cos(psi) - std::cos(phi) * std::sin(the) * std::sin(psi);
  double y = std::cos(phi) * std::sin(the) * std::cos(psi) + std::sin(phi) * std::cos(the) * std::sin(psi);
  double z = std::cos(phi) * std::cos(the) * std::sin(psi) - std::sin(phi) * std::sin(the) * std::cos(psi);
  double w = std::cos(phi) * std::cos(the) * std::cos(psi) + std::sin(phi) * std::sin(the) * std::sin(psi);
  const double s = std::sqrt(x * x + y * y + z * z + w * w);
  x /= s;
  y /= s;
  z /= s;
  w /= s;
  return {Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix(), xyz};
}

const char* toString(UrdfJointType type) {
  switch (type) {
    case UrdfJointType::Revolute: return "revolute";
    case UrdfJointType::Continuous: return "continuous";
    case UrdfJointType::Prismatic: return "prismatic";
    case UrdfJointType::Fixed: return "fixed";
    case UrdfJointType::Floating: return "floating";
    case UrdfJointType::Planar: return "planar";
  }
  return "unknown";
}

int UrdfModel::linkIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(links.size()); ++i)
    if (links[i].name == name) return i;
  return -1;
}

int UrdfModel::jointIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

void UrdfModel::fail(const std::string& element, const std::string& expected) const {
  throw InputError(file, element, expected);
}

std::string linkElement(const std::string& name) { return "link '" + name + "'"; }
std::string jointElement(const std::string& name) { return "joint '" + name + "'"; }

UrdfModel parseUrdf(const std::string& text, const std::string& file) {
  UrdfModel m;
  m.file = file;
  XmlElement root;
  try {
    root = parseXml(text);
  } catch (const XmlError& e) {
    m.fail("", "well-formed XML (line " + std::to_string(e.line) + ", column " + std::to_string(e.column) + ": " +
                   e.reason + ")");
  }
  if (root.name != "robot") m.fail("", "a <robot> root element (got <" + root.name + ">)");
  UrdfReader(m).read(root);
  return m;
}

}  // namespace glissade::detail
