// loadRobot on bad input: every case throws glissade::InputError whose message names the file,
// the YAML key or URDF element, and what was expected. One fixture per case in tests/model/data,
// and URDF documents written by the tests.
#include <cctype>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "glissade/io/input_error.hpp"
#include "glissade/model/robot_loader.hpp"

namespace glissade {
namespace {

const std::string kData = std::string(GLISSADE_SOURCE_DIR) + "/tests/model/data/";

struct BadInput {
  const char* yaml;      ///< file given to loadRobot (relative to tests/model/data)
  const char* file;      ///< file the error must name
  const char* key;       ///< InputError::key(): YAML key or URDF element
  const char* expected;  ///< part of InputError::expected()
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.yaml; }

class BadRobotInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadRobotInput, ThrowsInputErrorNamingFileKeyAndExpectation) {
  const BadInput& c = GetParam();
  try {
    loadRobot(kData + c.yaml);
    FAIL() << "no exception for " << c.yaml;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), kData + c.file) << what;
    EXPECT_EQ(e.key(), c.key) << what;
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << what;
    EXPECT_NE(what.find(c.file), std::string::npos) << what;
    EXPECT_NE(what.find(c.key), std::string::npos) << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << what;
  }
}

// clang-format off
const BadInput kYamlCases[] = {
  {"does_not_exist.yaml", "does_not_exist.yaml", "", "a readable robot YAML file"},
  {"bad_syntax.yaml", "bad_syntax.yaml", "", "valid YAML (line "},
  {"bad_not_mapping.yaml", "bad_not_mapping.yaml", "", "a YAML mapping"},
  {"bad_missing_urdf_file.yaml", "bad_missing_urdf_file.yaml", "urdf", "a readable URDF file"},
  {"bad_missing_key.yaml", "bad_missing_key.yaml", "base", "required key (missing)"},
  {"bad_radius_type.yaml", "bad_radius_type.yaml", "feet[0].radius", "a finite number (got 'big'"},
  {"bad_offset_size.yaml", "bad_offset_size.yaml", "feet[1].offset", "a list of 3 numbers (got a list of 2 entries"},
  {"bad_unknown_key.yaml", "bad_unknown_key.yaml", "mass", "(unknown key)"},
  {"bad_unknown_foot_key.yaml", "bad_unknown_foot_key.yaml", "feet[0].radius_m", "(unknown key)"},
  {"bad_unknown_nominal_key.yaml", "bad_unknown_nominal_key.yaml", "nominal.base_pos", "(unknown key)"},
  {"bad_duplicate_key.yaml", "bad_duplicate_key.yaml", "name", "(duplicate key)"},
  {"bad_foot_link.yaml", "bad_foot_link.yaml", "feet[0].link", "no link named 'claw'"},
  {"bad_duplicate_foot.yaml", "bad_duplicate_foot.yaml", "feet[1].name", "'toe' is used twice"},
  {"bad_no_feet.yaml", "bad_no_feet.yaml", "feet", "a non-empty list of contact points (got an empty list"},
  {"bad_negative_radius.yaml", "bad_negative_radius.yaml", "feet[0].radius", "a radius >= 0 [m] (got -0.01)"},
  {"bad_base_unknown.yaml", "bad_base_unknown.yaml", "base", "no link named 'torso'"},
  {"bad_base_not_root.yaml", "bad_base_not_root.yaml", "base", "the root link of the URDF"},
  {"bad_locked_unknown.yaml", "bad_locked_unknown.yaml", "locked_joints.elbow", "no joint named 'elbow'"},
  {"bad_locked_fixed.yaml", "bad_locked_fixed.yaml", "locked_joints.base_to_mount", "(got a fixed joint)"},
  {"bad_locked_range.yaml", "bad_locked_range.yaml", "locked_joints.slide", "within the joint limits [0, 0.05]"},
  {"bad_nominal_missing.yaml", "bad_nominal_missing.yaml", "nominal.joints.knee", "(missing)"},
  {"bad_nominal_unknown.yaml", "bad_nominal_unknown.yaml", "nominal.joints.elbow", "unknown joint 'elbow'"},
  {"bad_nominal_locked.yaml", "bad_nominal_locked.yaml", "nominal.joints.knee", "'knee' is locked"},
  {"bad_nominal_fixed.yaml", "bad_nominal_fixed.yaml", "nominal.joints.base_to_mount", "is a fixed joint"},
  {"bad_nominal_range.yaml", "bad_nominal_range.yaml", "nominal.joints.hip", "within the joint limits [-1, 1]"},
  {"bad_orientation.yaml", "bad_orientation.yaml", "nominal.base_orientation", "a unit quaternion"},
  {"bad_effort_zero.yaml", "bad_effort_zero.yaml", "effort_limit", "a positive number (got 0)"},
  {"bad_velocity_negative.yaml", "bad_velocity_negative.yaml", "velocity_limit.knee", "a positive number (got -1)"},
  {"bad_limit_missing.yaml", "bad_limit_missing.yaml", "effort_limit.slide", "(missing)"},
  {"bad_limit_unknown.yaml", "bad_limit_unknown.yaml", "effort_limit.elbow", "unknown joint 'elbow'"},
  {"bad_limit_type.yaml", "bad_limit_type.yaml", "velocity_limit", "a positive number, or a mapping"},
};

const BadInput kUrdfCases[] = {
  {"bad_xml.yaml", "bad_xml.urdf", "", "well-formed XML (line "},
  {"bad_urdf_semantics.yaml", "bad_urdf_semantics.urdf", "joint 'j'", "a child link that exists (no link named 'nowhere')"},
  {"bad_joint_type.yaml", "bad_joint_type.urdf", "joint 'j'", "a URDF joint type: revolute, continuous, prismatic, fixed, floating or planar (got 'ball')"},
  {"bad_floating.yaml", "bad_floating.urdf", "joint 'j'", "(got floating; only the base is floating)"},
  {"bad_planar.yaml", "bad_planar.urdf", "joint 'j'", "(got planar"},
  {"bad_negative_mass.yaml", "bad_negative_mass.urdf", "link 'arm'", "mass >= 0 (got -0.5 kg)"},
  {"bad_massless.yaml", "bad_massless.urdf", "link 'arm'", "a positive mass for the moving body"},
  {"bad_inertia_singular.yaml", "bad_inertia_singular.urdf", "link 'arm'", "a positive definite rotational inertia"},
  {"bad_inertia_indefinite.yaml", "bad_inertia_indefinite.urdf", "link 'arm'", "a positive semi-definite <inertia>"},
  {"bad_zero_axis.yaml", "bad_zero_axis.urdf", "joint 'j'", "a non-zero finite <axis>"},
  {"bad_limits_order.yaml", "bad_limits_order.urdf", "joint 'j'", "lower <= upper"},
  {"bad_mimic.yaml", "bad_mimic.urdf", "joint 'j2'", "mimic joints are not supported"},
};
// clang-format on

std::string caseName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = info.param.yaml;
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Yaml, BadRobotInput, ::testing::ValuesIn(kYamlCases), caseName);
INSTANTIATE_TEST_SUITE_P(Urdf, BadRobotInput, ::testing::ValuesIn(kUrdfCases), caseName);

// URDF graphs that are not a tree hanging from one root, and documents the reader refuses, made
// from the arm of the fixtures (tests/model/data/bad_xml.yaml's robot, a base and an arm).
struct BadUrdf {
  const char* name;
  std::string body;      ///< everything inside <robot>
  const char* element;   ///< InputError::key()
  const char* expected;  ///< part of InputError::expected()
};

std::string link(const std::string& name) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
         "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";
}
std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
}

class BadUrdfGraph : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(BadUrdfGraph, IsRejectedNamingTheElement) {
  const BadUrdf& c = GetParam();
  const std::string dir = ::testing::TempDir();
  const std::string urdf = dir + c.name + ".urdf", yaml = dir + c.name + ".yaml";
  std::ofstream(urdf) << "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" << c.body << "</robot>\n";
  std::ofstream(yaml) << "name: arm\nurdf: " << urdf << "\nbase: base\nfeet:\n  - {name: tip, link: arm, radius: 0.01}\n"
                      << "nominal: {base_position: [0, 0, 1], joints: {j: 0.0}}\neffort_limit: 1\nvelocity_limit: 1\n";
  try {
    loadRobot(yaml);
    FAIL() << "no exception for " << c.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), urdf) << e.what();
    EXPECT_EQ(e.key(), c.element) << e.what();
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

const BadUrdf kGraphCases[] = {
  {"two_parents", link("base") + link("arm") + link("other") + joint("j", "base", "arm") + joint("k", "other", "arm"),
   "link 'arm'", "a link with one parent joint (joints 'j' and 'k' both have it as child)"},
  {"two_roots", link("base") + link("arm") + link("loose") + joint("j", "base", "arm"), "",
   "one root (links 'base' and 'loose' have no parent joint)"},
  {"detached_cycle", link("base") + link("arm") + link("a") + link("b") + joint("j", "base", "arm") + joint("k", "a", "b") +
   joint("l", "b", "a"), "link 'a'", "hangs from the root link 'base'"},
  {"cycle_everywhere", link("base") + link("arm") + joint("j", "base", "arm") + joint("k", "arm", "base"), "",
   "every link has a parent joint"},
  {"self_joint", link("base") + link("arm") + joint("j", "base", "base"), "joint 'j'", "two different links"},
  {"duplicate_link", link("base") + link("arm") + link("arm") + joint("j", "base", "arm"), "link 'arm'", "a unique link name"},
  {"duplicate_joint", link("base") + link("arm") + link("c") + joint("j", "base", "arm") + joint("j", "arm", "c"), "joint 'j'",
   "a unique joint name"},
  {"bad_number", link("base") + "<link name=\"arm\"><inertial><mass value=\"1,5\"/><inertia ixx=\"1\" ixy=\"0\" "
   "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" + joint("j", "base", "arm"), "link 'arm'",
   "a number in value=\"1,5\" of <mass> (line"},
  {"bad_vector", link("base") + link("arm") + "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child "
   "link=\"arm\"/><axis xyz=\"0 1\"/><limit lower=\"-1\" upper=\"1\"/></joint>", "joint 'j'", "three numbers in xyz=\"0 1\""},
  {"no_parent_element", link("base") + link("arm") + "<joint name=\"j\" type=\"fixed\"><child link=\"arm\"/></joint>",
   "joint 'j'", "a <parent link=...>"},
  {"unclosed", link("base") + "<link name=\"arm\">", "", "well-formed XML (line"},
  {"mismatched", link("base") + "<link name=\"arm\"></joint>", "", "expected </link> (got </joint>)"},
  {"duplicate_attribute", link("base") + "<link name=\"arm\" name=\"b\"/>", "", "attribute 'name' once"},
  {"unknown_entity", link("base") + "<link name=\"a&nbsp;\"/>", "", "a known entity"},
};

INSTANTIATE_TEST_SUITE_P(Urdf, BadUrdfGraph, ::testing::ValuesIn(kGraphCases),
                         [](const ::testing::TestParamInfo<BadUrdf>& info) { return std::string(info.param.name); });

// Depth and size the input controls never reach the call stack: a chain of 20000 links loads
// (its joints locked: the model is one body), and elements nested 300 deep are refused cleanly.
TEST(UrdfReader, LongChainsAndDeepNesting) {
  const std::string dir = ::testing::TempDir();
  std::string body = link("base") + link("arm") + joint("j", "base", "arm");
  std::string locked;
  for (int i = 0; i < 20000; ++i) {
    std::ostringstream element;  // (streamed: GCC 12 warns falsely on long chains of string +)
    element << "<link name=\"c" << i << "\"/><joint name=\"f" << i << "\" type=\"fixed\"><parent link=\"";
    if (i == 0) element << "arm";
    else element << "c" << i - 1;
    element << "\"/><child link=\"c" << i << "\"/><origin xyz=\"0 0 -0.0001\"/></joint>\n";
    body += element.str();
  }
  const std::string urdf = dir + "chain.urdf", yaml = dir + "chain.yaml";
  std::ofstream(urdf) << "<robot name=\"chain\">" << body << "</robot>";
  std::ofstream(yaml) << "name: chain\nurdf: " << urdf << "\nbase: base\nfeet:\n  - {name: tip, link: c19999, radius: 0.01}\n"
                      << "nominal: {base_position: [0, 0, 3], joints: {j: 0.0}}\neffort_limit: 1\nvelocity_limit: 1\n";
  const Model m = loadRobot(yaml);
  EXPECT_EQ(m.nbodies(), 2);
  EXPECT_NEAR(m.contact(0).offset.z(), -2.0, 1e-9);
  std::string deep = link("base");
  for (int i = 0; i < 300; ++i) deep += "<x>";
  for (int i = 0; i < 300; ++i) deep += "</x>";
  std::ofstream(urdf) << "<robot name=\"chain\">" << deep << "</robot>";
  try {
    loadRobot(yaml);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("nested at most 256 deep"), std::string::npos) << e.what();
  }
}

// Robots that parse but are absurd (robot_loader.hpp limits), made from models/hopper: one edit
// of its URDF or of its robot YAML each.
struct AbsurdRobot {
  const char* name;
  std::vector<std::pair<std::string, std::string>> urdf;  ///< replacements in hopper.urdf
  std::vector<std::pair<std::string, std::string>> yaml;  ///< replacements in hopper.yaml
  bool inUrdf;           ///< the error names the URDF (else the robot YAML)
  const char* key;       ///< InputError::key()
  const char* expected;  ///< part of InputError::expected()
};

std::ostream& operator<<(std::ostream& os, const AbsurdRobot& r) { return os << r.name; }

std::string readSource(const std::string& rel) {
  std::ifstream in(std::string(GLISSADE_SOURCE_DIR) + "/" + rel);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("not in the hopper files: " + from);
    text.replace(at, from.size(), to);
  }
  return text;
}

class AbsurdHopper : public ::testing::TestWithParam<AbsurdRobot> {};

TEST_P(AbsurdHopper, IsRefusedNamingFileAndKey) {
  const AbsurdRobot& c = GetParam();
  const std::string dir = ::testing::TempDir(), urdf = dir + c.name + ".urdf", yaml = dir + c.name + ".yaml";
  std::ofstream(urdf) << replaced(readSource("models/hopper/hopper.urdf"), c.urdf);
  std::ofstream(yaml) << replaced(replaced(readSource("models/hopper/hopper.yaml"), {{"urdf: hopper.urdf", "urdf: " + urdf}}), c.yaml);
  try {
    loadRobot(yaml);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), c.inUrdf ? urdf : yaml) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

// clang-format off
const AbsurdRobot kAbsurdRobots[] = {
  {"every_joint_locked", {}, {{"joints: {HAA: 0.0, HFE: 0.5, KFE: -1.0}", "joints: {}\nlocked_joints: {HAA: 0, HFE: 0.5, KFE: -1}"}},
   false, "locked_joints", "at least one moving joint left unlocked (all 3 moving joints of the URDF are locked)"},
  {"every_joint_fixed", {{"name=\"HAA\" type=\"revolute\"", "name=\"HAA\" type=\"fixed\""},
                         {"name=\"HFE\" type=\"revolute\"", "name=\"HFE\" type=\"fixed\""},
                         {"name=\"KFE\" type=\"revolute\"", "name=\"KFE\" type=\"fixed\""}},
   {{"joints: {HAA: 0.0, HFE: 0.5, KFE: -1.0}", "joints: {}"}}, true, "", "at least one revolute, continuous or prismatic joint"},
  {"foot_radius_1e300", {}, {{"radius: 0.02", "radius: 1e300"}}, false, "feet[0].radius", "magnitude at most 1e+15"},
  {"foot_radius_100m", {}, {{"radius: 0.02", "radius: 100"}}, false, "feet[0].radius",
   "a radius of at most 4.8 m (10 times the robot's size 0.48 m; got 100)"},
  {"knee_radius_100m", {}, {{"velocity_limit: 20", "velocity_limit: 20\ncontacts: [{name: knee, link: shank, radius: 100}]"}},
   false, "contacts[0].radius", "a radius of at most"},
  {"foot_offset_1e3", {}, {{"radius: 0.02}", "radius: 0.02, offset: [0, 0, -1000]}"}}, false, "feet[0].offset[2]", "at most 100 m"},
  {"nominal_base_far", {}, {{"base_position: [0, 0, 0.451033024756]", "base_position: [0, 0, 1e4]"}}, false,
   "nominal.base_position[2]", "at most 100 m"},
  {"name_too_long", {}, {{"name: hopper", "name: " + std::string(300, 'h')}}, false, "name", "a name of 1 to 256 bytes"},
  {"foot_name_control_character", {}, {{"name: foot", "name: \"fo\\tot\""}}, false, "feet[0].name", "without control characters"},
  {"link_mass_1e308", {{"<mass value=\"0.4\"/>", "<mass value=\"1e308\"/>"}}, {}, true, "link 'thigh'",
   "an <inertial> mass of at most 1e+06 kg"},
  {"inertia_1e308", {{"ixx=\"0.00137333\"", "ixx=\"1e308\""}}, {}, true, "link 'thigh'", "<inertia> entries of at most 1e+10"},
  {"joint_origin_far", {{"<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/>\n    <axis", "<origin xyz=\"0 0 -1e308\" rpy=\"0 0 0\"/>\n    <axis"}},
   {}, true, "joint 'KFE'", "<origin xyz> entries of at most 100 m"},
  {"inertial_origin_far", {{"<origin xyz=\"0 0 -0.08\"", "<origin xyz=\"1e300 0 -0.08\""}}, {}, true, "link 'thigh'",
   "an <inertial> with <origin xyz> entries of at most 100 m"},
  {"body_mass_negligible", {{"<mass value=\"0.15\"/>", "<mass value=\"1e-300\"/>"}}, {}, true, "link 'shank'",
   "a mass of at least 1e-09 of the robot's"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Limits, AbsurdHopper, ::testing::ValuesIn(kAbsurdRobots),
                         [](const ::testing::TestParamInfo<AbsurdRobot>& info) { return std::string(info.param.name); });

// The reach is the longest chain of placements, prismatic travel and contact offsets: 1 m down
// to the slider, up to 0.5 m of travel, a contact 0.5 m off the slider's origin.
TEST(RobotReach, AddsPlacementsTravelAndOffsets) {
  const std::string dir = ::testing::TempDir(), urdf = dir + "reach.urdf", yaml = dir + "reach.yaml";
  std::ofstream(urdf) << "<robot name=\"reach\">" << link("base") << link("arm")
                      << "<joint name=\"j\" type=\"prismatic\"><parent link=\"base\"/><child link=\"arm\"/>"
                      << "<origin xyz=\"0 0 -1\"/><axis xyz=\"0 0 1\"/><limit lower=\"0\" upper=\"0.5\"/></joint></robot>";
  std::ofstream(yaml) << "name: reach\nurdf: " << urdf << "\nbase: base\n"
                      << "feet: [{name: tip, link: arm, radius: 0.01, offset: [0.3, 0.4, 0]}]\n"
                      << "nominal: {base_position: [0, 0, 1.5], joints: {j: 0.0}}\neffort_limit: 1\nvelocity_limit: 1\n";
  EXPECT_NEAR(loadRobot(yaml).reach(), 2.0, 1e-12);
  EXPECT_NEAR(loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/hopper/hopper.yaml").reach(), 0.48, 1e-12);
}

TEST(BadRobotInputFile, DirectoryIsNotAReadableFile) {
  try {
    loadRobot(kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData);
    EXPECT_NE(e.expected().find("a readable robot YAML file"), std::string::npos) << e.what();
  }
}

TEST(BadRobotInputFile, NothingIsReturnedOnError) {
  Model m = loadRobot(kData + "leg.yaml");
  EXPECT_THROW(m = loadRobot(kData + "bad_nominal_missing.yaml"), InputError);
  EXPECT_EQ(m.name(), "leg");
  EXPECT_EQ(m.nv(), 10);
}

}  // namespace
}  // namespace glissade
