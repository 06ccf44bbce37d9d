#include "glissade/io/plan_io.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "glissade/contact/terrain.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/json_reader.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/terrain_reader.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/data.hpp"

namespace glissade {

namespace {

using json = nlohmann::json;

json vec(const Eigen::VectorXd& v) { return json(std::vector<double>(v.data(), v.data() + v.size())); }
json columns(const Matrix3X& m) {
  json out = json::array();
  for (int i = 0; i < m.cols(); ++i) out.push_back({m(0, i), m(1, i), m(2, i)});
  return out;
}

json triple(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
json pair(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

// The ground as plan files record it: its type and geometry (contact/ground.hpp); the lists
// other than planes only when not empty (a flat ground's record is unchanged).
json groundJson(const Ground& ground) {
  const GroundGeometry g = ground.geometry();
  json out = {{"type", ground.type()}};
  json planes = json::array();
  for (const GroundPlane& p : g.planes) planes.push_back({{"point", triple(p.point)}, {"normal", triple(p.normal)}});
  out["planes"] = planes;
  if (!g.boxes.empty()) {
    json boxes = json::array();
    for (const GroundBox& b : g.boxes)
      boxes.push_back({{"centre", triple(b.centre)}, {"half_extents", triple(b.halfExtents)}, {"yaw", b.yaw}});
    out["boxes"] = boxes;
  }
  if (!g.heightfields.empty()) {
    json fields = json::array();
    for (const GroundHeightfield& f : g.heightfields)
      fields.push_back({{"origin", pair(f.origin)},
                        {"size", {f.sizeX, f.sizeY}},
                        {"rows", f.rows},
                        {"cols", f.cols},
                        {"heights", f.heights},
                        {"base", f.base}});
    out["heightfields"] = fields;
  }
  if (!g.patches.empty()) {
    json patches = json::array();
    for (const FrictionPatch& p : g.patches) patches.push_back({{"min", pair(p.min)}, {"max", pair(p.max)}, {"mu", p.mu}});
    out["patches"] = patches;
  }
  return out;
}

}  // namespace

std::string planToJson(const Model& model, const Plan& plan, const PlanInfo& info) {
  const int N = plan.knots();
  json j;
  j["format"] = "glissade-plan-2";
  j["scenario"] = info.scenario;
  json robot;
  robot["name"] = model.name();
  robot["file"] = info.robotFile;
  robot["mass"] = model.totalMass();
  robot["joints"] = model.jointNames();
  robot["effort_limits"] = vec(model.effortLimit());
  json contacts = json::array();
  for (const ContactPoint& c : model.contacts())
    contacts.push_back({{"name", c.name}, {"radius", c.radius}, {"body", c.body}});
  robot["contacts"] = contacts;
  json bodies = json::array();
  for (const BodySpec& b : model.bodies()) bodies.push_back({{"name", b.name}, {"parent", b.parent}});
  robot["bodies"] = bodies;
  j["robot"] = robot;
  j["dt"] = plan.dt;
  j["mu"] = plan.contact.mu;
  const ContactOptions& c = plan.contact;
  j["contact_model"] = {{"c1", c.c1},
                        {"c2", c.c2},
                        {"c3", c.c3},
                        {"drift_compensation", c.driftCompensation},
                        {"friction", toString(c.friction)}};
  j["ground"] = groundJson(*c.ground);
  j["knots"] = N;
  json time = json::array(), q = json::array(), v = json::array(), bodyPos = json::array(), contactPos = json::array(),
       comPos = json::array();
  Data data = model.createData();
  for (int n = 0; n <= N; ++n) {
    time.push_back(n * plan.dt);
    q.push_back(vec(plan.q[n]));
    v.push_back(vec(plan.v[n]));
    forwardKinematics(model, data, plan.q[n]);
    json bp = json::array();
    for (const SE3& X : data.oMi) bp.push_back({X.p.x(), X.p.y(), X.p.z()});
    bodyPos.push_back(bp);
    Vec3 com = Vec3::Zero();
    for (int b = 0; b < model.nbodies(); ++b) com += model.body(b).inertia.mass * data.oMi[b].apply(model.body(b).inertia.com);
    com /= model.totalMass();
    comPos.push_back({com.x(), com.y(), com.z()});
    contactPos.push_back(columns(plan.contactPositions[n]));
  }
  j["time"] = time;
  j["q"] = q;
  j["v"] = v;
  j["body_positions"] = bodyPos;
  j["contact_positions"] = contactPos;
  j["com_positions"] = comPos;
  json u = json::array(), control = json::array(), forces = json::array(), velocities = json::array(),
       normals = json::array(), gaps = json::array(), friction = json::array(), modes = json::array();
  for (int n = 0; n < N; ++n) {
    u.push_back(vec(plan.u[n]));
    control.push_back(vec(plan.control[n]));
    forces.push_back(columns(plan.contactForces[n]));
    velocities.push_back(columns(plan.contactVelocities[n]));
    normals.push_back(columns(plan.contactNormals[n]));
    gaps.push_back(vec(plan.gaps[n]));
    friction.push_back(vec(plan.friction[n]));
    json m = json::array();
    for (ContactMode mode : plan.modes[n]) m.push_back(toString(mode));
    modes.push_back(m);
  }
  j["u"] = u;
  j["control"] = control;
  j["contact_forces"] = forces;
  j["contact_velocities"] = velocities;
  j["contact_normals"] = normals;
  j["gaps"] = gaps;
  j["friction"] = friction;
  j["contact"] = modes;
  if (!plan.feedback.empty()) {
    json feedback = json::array();
    for (const Eigen::MatrixXd& K : plan.feedback) {
      json rows = json::array();
      for (Eigen::Index i = 0; i < K.rows(); ++i) rows.push_back(vec(K.row(i).transpose()));
      feedback.push_back(rows);
    }
    j["feedback"] = feedback;
  }
  return j.dump();
}

namespace {

/// Checked access to plan.json: every failure is an InputError naming the file, the key (dotted,
/// with indices: "contact_forces[3]") and what was expected. Numbers are finite and at most
/// kMaxInputMagnitude in magnitude, like every number of an input.
class PlanReader {
 public:
  explicit PlanReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const { throw InputError(file_, key, expected); }

  const json& member(const json& object, const std::string& key, const char* name, const std::string& expected) const {
    if (!object.is_object() || !object.contains(name)) fail(key, expected + " (missing)");
    return object.at(name);
  }
  std::string string(const json& object, const std::string& key, const char* name) const {
    const json& v = member(object, key, name, "a string");
    if (!v.is_string()) fail(key, "a string");
    return v.get<std::string>();
  }
  bool boolean(const json& object, const std::string& key, const char* name) const {
    const json& v = member(object, key, name, "true or false");
    if (!v.is_boolean()) fail(key, "true or false");
    return v.get<bool>();
  }
  static bool finite(const json& v) {
    return v.is_number() && std::isfinite(v.get<double>()) && std::abs(v.get<double>()) <= kMaxInputMagnitude;
  }
  double number(const json& v, const std::string& key) const {
    if (!finite(v)) fail(key, "a finite number of magnitude at most " + formatNumber(kMaxInputMagnitude));
    return v.get<double>();
  }
  double inRange(const json& object, const std::string& key, const char* name, double lo, double hi) const {
    const std::string expected = "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]";
    const double x = number(member(object, key, name, expected), key);
    if (!(x >= lo && x <= hi)) fail(key, expected + " (got " + formatNumber(x) + ")");
    return x;
  }
  /// One row of `width` finite numbers at `k` (a row of the array `key`).
  Eigen::VectorXd numbers(const json& row, const std::string& k, long width, const char* key) const {
    if (!row.is_array() || static_cast<long>(row.size()) != width)
      fail(k, "an array of " + std::to_string(width) + " numbers (as every row of " + key + ")");
    Eigen::VectorXd v(row.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!finite(row[i]))
        fail(k, "finite numbers of magnitude at most " + formatNumber(kMaxInputMagnitude) + " (entry " + std::to_string(i) + ")");
      v[static_cast<Eigen::Index>(i)] = row[i].get<double>();
    }
    return v;
  }
  /// `j[key]`: an array of `count` rows, each of `width` numbers.
  std::vector<Eigen::VectorXd> rows(const json& j, const char* key, std::size_t count, long width) const {
    const json& a = member(j, key, key, "an array of " + std::to_string(count) + " rows");
    if (!a.is_array() || a.size() != count) fail(key, "an array of " + std::to_string(count) + " rows (knots + 1 or knots)");
    std::vector<Eigen::VectorXd> out;
    out.reserve(count);
    for (std::size_t n = 0; n < count; ++n) out.push_back(numbers(a[n], indexKey(key, n), width, key));
    return out;
  }
  /// `j[key]` when present: an array of `count` matrices, each an array of `height` rows of `width`
  /// numbers; none when absent.
  std::vector<Eigen::MatrixXd> matrices(const json& j, const char* key, std::size_t count, long height, long width) const {
    std::vector<Eigen::MatrixXd> out;
    if (!j.contains(key)) return out;
    const std::string shape = std::to_string(height) + " rows of " + std::to_string(width) + " numbers";
    const json& a = j.at(key);
    if (!a.is_array() || a.size() != count) fail(key, "an array of " + std::to_string(count) + " matrices of " + shape);
    out.reserve(count);
    for (std::size_t n = 0; n < count; ++n) {
      const std::string k = indexKey(key, n);
      if (!a[n].is_array() || static_cast<long>(a[n].size()) != height) fail(k, "a matrix of " + shape);
      Eigen::MatrixXd m(height, width);
      for (long i = 0; i < height; ++i)
        m.row(i) = numbers(a[n][static_cast<std::size_t>(i)], indexKey(k, static_cast<std::size_t>(i)), width, key).transpose();
      out.push_back(std::move(m));
    }
    return out;
  }
  /// `j[key]`: an array of `count` rows, each a list of `contacts` 3-vectors of numbers.
  std::vector<Matrix3X> points(const json& j, const char* key, std::size_t count, long contacts) const {
    const json& a = member(j, key, key, "an array of " + std::to_string(count) + " rows");
    if (!a.is_array() || a.size() != count) fail(key, "an array of " + std::to_string(count) + " rows of 3-vectors");
    std::vector<Matrix3X> out;
    out.reserve(count);
    for (std::size_t n = 0; n < count; ++n) {
      const json& row = a[n];
      const std::string k = indexKey(key, n);
      const std::string expected = std::to_string(contacts) + " 3-vectors of finite numbers (one per contact point)";
      if (!row.is_array() || static_cast<long>(row.size()) != contacts) fail(k, expected);
      Matrix3X m(3, row.size());
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (!row[i].is_array() || row[i].size() != 3) fail(k, expected);
        for (int c = 0; c < 3; ++c) m(c, static_cast<Eigen::Index>(i)) = number(row[i][c], indexKey(k, i));
      }
      out.push_back(std::move(m));
    }
    return out;
  }

 private:
  std::string file_;
};

// The flat ground of height `height` (a JSON number).
std::shared_ptr<const Ground> groundOf(const PlanReader& r, const json& height, const std::string& key) {
  return std::make_shared<const FlatGround>(r.number(height, key));
}

// The ground of a plan from its type and geometry (the types this version can rebuild: flat, terrain).
std::shared_ptr<const Ground> groundFromJson(const PlanReader& r, const json& j) {
  const json& g = r.member(j, "ground", "ground", "the ground {type, planes}");
  const std::string type = r.string(g, "ground.type", "type");
  if (type != "flat" && type != "terrain")
    r.fail("ground.type", "a ground this version can rebuild: flat or terrain (got '" + type + "')");
  const json& planes = r.member(g, "ground.planes", "planes", "an array of planes");
  if (type == "flat") {
    if (!planes.is_array() || planes.size() != 1) r.fail("ground.planes", "one plane for flat ground");
    const json& point = r.member(planes[0], "ground.planes[0].point", "point", "a point [x, y, z]");
    if (!point.is_array() || point.size() != 3) r.fail("ground.planes[0].point", "a point [x, y, z]");
    return groundOf(r, point[2], "ground.planes[0].point[2]");
  }
  auto list = [&](const char* name) -> const json& {
    static const json none = json::array();
    if (!g.contains(name)) return none;
    const json& a = g.at(name);
    if (!a.is_array()) r.fail(std::string("ground.") + name, "an array");
    return a;
  };
  auto vector = [&](const json& object, const std::string& key, const char* name, long n) {
    return r.numbers(r.member(object, key, name, "an array of " + std::to_string(n) + " numbers"), key, n, name);
  };
  GroundGeometry geometry;
  if (!planes.is_array()) r.fail("ground.planes", "an array of planes");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::string k = indexKey("ground.planes", i);
    geometry.planes.push_back({vector(planes[i], k + ".point", "point", 3), vector(planes[i], k + ".normal", "normal", 3)});
  }
  const json& boxes = list("boxes");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::string k = indexKey("ground.boxes", i);
    geometry.boxes.push_back({vector(boxes[i], k + ".centre", "centre", 3), vector(boxes[i], k + ".half_extents", "half_extents", 3),
                              r.number(r.member(boxes[i], k + ".yaw", "yaw", "a number"), k + ".yaw")});
  }
  const json& fields = list("heightfields");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string k = indexKey("ground.heightfields", i);
    const json& f = fields[i];
    GroundHeightfield field;
    field.origin = vector(f, k + ".origin", "origin", 2);
    const Eigen::VectorXd size = vector(f, k + ".size", "size", 2);
    field.sizeX = size[0];
    field.sizeY = size[1];
    auto count = [&](const char* name) {
      const json& v = r.member(f, k + "." + name, name, "an integer >= 2");
      if (!v.is_number_integer() || v.get<long long>() < 2 || v.get<long long>() > kMaxHeightfieldSamples)
        r.fail(k + "." + name, "an integer in [2, " + std::to_string(kMaxHeightfieldSamples) + "]");
      return static_cast<int>(v.get<long long>());
    };
    field.rows = count("rows");
    field.cols = count("cols");
    if (static_cast<long long>(field.rows) * field.cols > kMaxHeightfieldSamples)
      r.fail(k, "at most " + std::to_string(kMaxHeightfieldSamples) + " samples");
    const Eigen::VectorXd heights = vector(f, k + ".heights", "heights", static_cast<long>(field.rows) * field.cols);
    field.heights.assign(heights.data(), heights.data() + heights.size());
    field.base = r.number(r.member(f, k + ".base", "base", "a number"), k + ".base");
    geometry.heightfields.push_back(std::move(field));
  }
  const json& patches = list("patches");
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const std::string k = indexKey("ground.patches", i);
    geometry.patches.push_back({vector(patches[i], k + ".min", "min", 2), vector(patches[i], k + ".max", "max", 2),
                                r.inRange(patches[i], k + ".mu", "mu", kMinFriction, kMaxFriction)});
  }
  try {
    return std::make_shared<const Terrain>(std::move(geometry));
  } catch (const std::invalid_argument& e) {
    r.fail("ground", std::string("a valid terrain (") + e.what() + ")");
  }
}

}  // namespace

LoadedPlan readPlanJson(const std::string& path) {
  const json j = readJsonFile(path, "plan file");
  const std::string format = j.is_object() && j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
  if (format != "glissade-plan-2" && format != "glissade-plan-1")
    throw InputError(path, "format", "a glissade plan (format glissade-plan-2, or glissade-plan-1 of earlier versions)");
  const bool first = format == "glissade-plan-1";  // feet instead of contacts, flat ground only
  PlanReader r(path);
  LoadedPlan out;
  out.info.scenario = r.string(j, "scenario", "scenario");
  out.info.robotFile = r.string(r.member(j, "robot", "robot", "the robot {name, file, ...}"), "robot.file", "file");
  Plan& p = out.plan;
  // The ranges of a scenario's dt and mu (io/scenario.cpp).
  p.dt = r.inRange(j, "dt", "dt", 1e-5, 1.0);
  p.contact.mu = r.inRange(j, "mu", "mu", kMinFriction, kMaxFriction);
  if (j.contains("contact_model")) {  // absent in plans written before it was recorded: defaults
    const json& c = j.at("contact_model");
    p.contact.c1 = r.inRange(c, "contact_model.c1", "c1", -kMaxContactExponent, kMaxContactExponent);
    p.contact.c2 = r.number(r.member(c, "contact_model.c2", "c2", "a number"), "contact_model.c2");
    p.contact.c3 = r.number(r.member(c, "contact_model.c3", "c3", "a number"), "contact_model.c3");
    p.contact.driftCompensation = r.boolean(c, "contact_model.drift_compensation", "drift_compensation");
    if (first) {
      const std::string key = "contact_model.ground_height";
      p.contact.ground = groundOf(r, r.member(c, key, "ground_height", "a number"), key);
    }
    const std::optional<FrictionModel> friction = frictionModelFromString(r.string(c, "contact_model.friction", "friction"));
    if (!friction) r.fail("contact_model.friction", "relaxed or coulomb");
    p.contact.friction = *friction;
  }
  if (!first) p.contact.ground = groundFromJson(r, j);
  if (const char* bad = invalidContactOption(p.contact))
    r.fail("contact_model", std::string("valid contact options (") + bad + ")");
  const json& knots = r.member(j, "knots", "knots", "the number of steps");
  if (!knots.is_number_integer() || knots.get<long long>() < 1 || knots.get<long long>() > kMaxKnots)
    r.fail("knots", "an integer in [1, " + std::to_string(kMaxKnots) + "]");
  const std::size_t N = knots.get<std::size_t>();
  // Row widths, from the first rows: q has nq = 7 + nu entries, v nq - 1, u and control nu;
  // every contact row nc.
  const json& q = r.member(j, "q", "q", "an array of configurations");
  if (!q.is_array() || q.empty() || !q[0].is_array() || q[0].size() < 8)
    r.fail("q[0]", "a configuration of at least 8 numbers (base position, quaternion, joints)");
  const long nq = static_cast<long>(q[0].size());
  p.q = r.rows(j, "q", N + 1, nq);
  const long nv = nq - 1, nu = nq - 7;
  p.v = r.rows(j, "v", N + 1, nv);
  p.u = r.rows(j, "u", N, nu);
  p.control = r.rows(j, "control", N, nu);
  const char* positions = first ? "foot_positions" : "contact_positions";
  const json& rows = r.member(j, positions, positions, "an array of rows of 3-vectors");
  const long nc = rows.is_array() && !rows.empty() && rows[0].is_array() ? static_cast<long>(rows[0].size()) : 0;
  if (nc < 1) r.fail(indexKey(positions, 0), "at least one 3-vector (one per contact point)");
  p.contactPositions = r.points(j, positions, N + 1, nc);
  p.contactForces = r.points(j, first ? "foot_forces" : "contact_forces", N, nc);
  p.contactVelocities = r.points(j, first ? "foot_velocities" : "contact_velocities", N, nc);
  if (first) {
    Matrix3X up = Matrix3X::Zero(3, nc);
    up.row(2).setOnes();
    p.contactNormals.assign(N, up);
  } else {
    p.contactNormals = r.points(j, "contact_normals", N, nc);
  }
  p.gaps = r.rows(j, "gaps", N, nc);
  // Plans written before `friction` was recorded: the plan's mu, which is what every contact had
  // unless the ground has friction patches (then the coefficients cannot be told from the file).
  if (j.contains("friction")) {
    p.friction = r.rows(j, "friction", N, nc);
    for (std::size_t n = 0; n < N; ++n)
      if (!(p.friction[n].array() >= kMinFriction).all() || !(p.friction[n].array() <= kMaxFriction).all())
        r.fail(indexKey("friction", n), "friction coefficients in [" + formatNumber(kMinFriction) + ", " +
                                            formatNumber(kMaxFriction) + "] (the range of a scenario's mu)");
  } else if (!p.contact.ground->geometry().patches.empty()) {
    r.fail("friction", "each contact's friction coefficient per step (missing; a plan on a ground with friction "
                       "patches records them)");
  } else {
    p.friction.assign(N, Eigen::VectorXd::Constant(nc, p.contact.mu));
  }
  const json& modes = r.member(j, "contact", "contact", "an array of contact modes per step");
  if (!modes.is_array() || modes.size() != N) r.fail("contact", "an array of " + std::to_string(N) + " rows of contact modes");
  for (std::size_t n = 0; n < N; ++n) {
    const std::string k = indexKey("contact", n);
    const std::string expected = std::to_string(nc) + " of \"open\", \"stick\" or \"slip\"";
    if (!modes[n].is_array() || static_cast<long>(modes[n].size()) != nc) r.fail(k, expected);
    std::vector<ContactMode> row;
    for (const json& m : modes[n]) {
      if (m == "open") row.push_back(ContactMode::Open);
      else if (m == "stick") row.push_back(ContactMode::Stick);
      else if (m == "slip") row.push_back(ContactMode::Slip);
      else r.fail(k, expected);
    }
    p.modes.push_back(std::move(row));
  }
  p.status.assign(N, StepStatus::Ok);
  p.feedback = r.matrices(j, "feedback", N, nu, 2 * nv);
  return out;
}

}  // namespace glissade
