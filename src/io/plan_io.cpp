#include "glissade/io/plan_io.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/json_reader.hpp"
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
  json planes = json::array();
  for (const GroundPlane& p : c.ground->geometry().planes)
    planes.push_back({{"point", {p.point.x(), p.point.y(), p.point.z()}}, {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}}});
  j["ground"] = {{"type", c.ground->type()}, {"planes", planes}};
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
       normals = json::array(), gaps = json::array(), modes = json::array();
  for (int n = 0; n < N; ++n) {
    u.push_back(vec(plan.u[n]));
    control.push_back(vec(plan.control[n]));
    forces.push_back(columns(plan.contactForces[n]));
    velocities.push_back(columns(plan.contactVelocities[n]));
    normals.push_back(columns(plan.contactNormals[n]));
    gaps.push_back(vec(plan.gaps[n]));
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
  j["contact"] = modes;
  return j.dump();
}

void writePlanJson(const std::string& path, const Model& model, const Plan& plan, const PlanInfo& info) {
  writeFileAtomically(path, planToJson(model, plan, info));
}

namespace {

std::vector<Eigen::VectorXd> vectors(const json& j, const std::string& file, const char* key, std::size_t count) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != count)
    throw InputError(file, key, "an array of " + std::to_string(count) + " vectors");
  std::vector<Eigen::VectorXd> out;
  for (std::size_t n = 0; n < count; ++n) {
    const json& row = j[key][n];
    if (!row.is_array()) throw InputError(file, std::string(key) + "[" + std::to_string(n) + "]", "an array of numbers");
    Eigen::VectorXd v(row.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!row[i].is_number()) throw InputError(file, std::string(key) + "[" + std::to_string(n) + "]", "numbers only");
      v[i] = row[i].get<double>();
    }
    out.push_back(v);
  }
  return out;
}

std::vector<Matrix3X> points(const json& j, const std::string& file, const char* key, std::size_t count) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != count)
    throw InputError(file, key, "an array of " + std::to_string(count) + " lists of 3-vectors");
  std::vector<Matrix3X> out;
  for (std::size_t n = 0; n < count; ++n) {
    const json& row = j[key][n];
    Matrix3X m(3, row.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!row[i].is_array() || row[i].size() != 3)
        throw InputError(file, std::string(key) + "[" + std::to_string(n) + "]", "3-vectors");
      for (int c = 0; c < 3; ++c) m(c, i) = row[i][c].get<double>();
    }
    out.push_back(m);
  }
  return out;
}

// The flat ground of height `height` (a JSON number).
std::shared_ptr<const Ground> groundOf(const std::string& file, const json& height) {
  if (!height.is_number() || !std::isfinite(height.get<double>())) throw InputError(file, "ground", "a finite ground height");
  return std::make_shared<const FlatGround>(height.get<double>());
}

// The ground of a plan from its type and geometry (the types this version can rebuild).
std::shared_ptr<const Ground> groundFromJson(const std::string& file, const json& g) {
  const std::string type = g.at("type").get<std::string>();
  if (type != "flat") throw InputError(file, "ground.type", "a ground this version can rebuild: flat (got '" + type + "')");
  const json& planes = g.at("planes");
  if (!planes.is_array() || planes.size() != 1) throw InputError(file, "ground.planes", "one plane for flat ground");
  return groundOf(file, planes.at(0).at("point").at(2));
}

}  // namespace

LoadedPlan readPlanJson(const std::string& path) {
  const json j = readJsonFile(path, "plan file");
  const std::string format = j.is_object() ? j.value("format", "") : "";
  if (format != "glissade-plan-2" && format != "glissade-plan-1")
    throw InputError(path, "format", "a glissade plan (format glissade-plan-2, or glissade-plan-1 of earlier versions)");
  const bool first = format == "glissade-plan-1";  // feet instead of contacts, flat ground only
  LoadedPlan out;
  try {
    out.info.scenario = j.at("scenario").get<std::string>();
    out.info.robotFile = j.at("robot").at("file").get<std::string>();
    Plan& p = out.plan;
    p.dt = j.at("dt").get<double>();
    p.contact.mu = j.at("mu").get<double>();
    if (j.contains("contact_model")) {  // absent in plans written before it was recorded: defaults
      const json& c = j.at("contact_model");
      p.contact.c1 = c.at("c1").get<double>();
      p.contact.c2 = c.at("c2").get<double>();
      p.contact.c3 = c.at("c3").get<double>();
      p.contact.driftCompensation = c.at("drift_compensation").get<bool>();
      if (first) p.contact.ground = groundOf(path, c.at("ground_height"));
      const std::optional<FrictionModel> friction = frictionModelFromString(c.at("friction").get<std::string>());
      if (!friction) throw InputError(path, "contact_model.friction", "relaxed or coulomb");
      p.contact.friction = *friction;
    }
    if (!first) p.contact.ground = groundFromJson(path, j.at("ground"));
    if (const char* bad = invalidContactOption(p.contact))
      throw InputError(path, "contact_model", std::string("valid contact options (") + bad + ")");
    const std::size_t N = j.at("knots").get<std::size_t>();
    if (!(p.dt > 0.0) || N == 0) throw InputError(path, "dt", "a positive time step and at least one knot");
    p.q = vectors(j, path, "q", N + 1);
    p.v = vectors(j, path, "v", N + 1);
    p.u = vectors(j, path, "u", N);
    p.control = vectors(j, path, "control", N);
    p.contactPositions = points(j, path, first ? "foot_positions" : "contact_positions", N + 1);
    p.contactForces = points(j, path, first ? "foot_forces" : "contact_forces", N);
    p.contactVelocities = points(j, path, first ? "foot_velocities" : "contact_velocities", N);
    if (first) {
      Matrix3X up = Matrix3X::Zero(3, p.contactForces[0].cols());
      up.row(2).setOnes();
      p.contactNormals.assign(N, up);
    } else
      p.contactNormals = points(j, path, "contact_normals", N);
    p.gaps = vectors(j, path, "gaps", N);
    for (std::size_t n = 0; n < N; ++n) {
      std::vector<ContactMode> modes;
      for (const json& m : j.at("contact").at(n)) {
        const std::string s = m.get<std::string>();
        modes.push_back(s == "open" ? ContactMode::Open : s == "slip" ? ContactMode::Slip : ContactMode::Stick);
      }
      p.modes.push_back(modes);
    }
    p.status.assign(N, StepStatus::Ok);
  } catch (const json::exception& e) {
    throw InputError(path, "", std::string("a complete glissade plan (") + e.what() + ")");
  }
  return out;
}

}  // namespace glissade
