#include "glissade/report/report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/json_reader.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/xml_escape.hpp"
#include "page_template.hpp"

// The page data, embedded as JSON (format glissade-report-data-2; every number rounded to six
// significant digits):
//   plan      {scenario, robot {name, mass, joints, bodies[{name, parent}], contacts[{name, radius, body}],
//              effort_limits}, dt, mu, knots, time, q, body_positions, contact_positions, com_positions,
//              contact_forces, contact_normals, contact_velocities, contact, u,
//              friction[N][nc] (each contact's Coulomb coefficient; null in plans without it),
//              ground {type, planes[{point, normal}], boxes[{centre, half_extents, yaw}],
//                      heightfields[{origin, size, rows, cols, heights, base}],
//                      patches[{min, max, mu}]}}                               (from plan.json;
//              boxes, heightfields and patches are [] when the plan has none)
//   summary   null, or {status, converged, iterations, initial_cost, final_cost, wall_time,
//              mean_iteration_rate, threads (those present), metrics, history {iteration[],
//              normalized_cost[]}}                                             (from summary.json)
//   executed  [{name, file, dt, knots, time, q, body_positions, contact_positions, contact_forces,
//              contact_normals, and for an MPC run mpc {update_period, time[], compute_ms[],
//              base_twist[][6] (or null), commanded_twist[] (6 numbers or null each; or null)}}]
//              from trajectory.json and mpc.json, when present

namespace glissade {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

/// The "format" string of a JSON object ("" when it has none, or it is not a string).
std::string formatOf(const json& j) {
  const auto it = j.is_object() ? j.find("format") : j.end();
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// The files the page shows (report/report.hpp).
const std::vector<std::string> kInputs = {"plan.json", "summary.json", "trajectory.json", "mpc.json"};

/// A JSON file of the result; nothing when an optional one is absent.
std::optional<json> readJson(const ResultFiles& files, const std::string& name, bool required) {
  const std::string* text = files.find(name);
  if (!text) {
    if (!required) return std::nullopt;
    throw InputError(files.path(name), "", "a file (it is missing: glissade optimize writes it)");
  }
  return parseJson(files.path(name), *text);
}

/// Checked access to one file's JSON: every failure is an InputError naming the file and the key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const { throw InputError(file_, key, expected); }

  const json& member(const json& object, const std::string& key, const std::string& expected) const {
    const std::size_t dot = key.rfind('.');
    const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
    if (!object.is_object() || !object.contains(name)) fail(key, expected + " (missing)");
    return object[name];
  }

  double positive(const json& object, const std::string& key) const {
    const json& v = member(object, key, "a positive number");
    if (!v.is_number() || !(v.get<double>() > 0.0)) fail(key, "a positive number");
    return v.get<double>();
  }

  double number(const json& object, const std::string& key) const {
    const json& v = member(object, key, "a number");
    if (!v.is_number()) fail(key, "a number");
    return v.get<double>();
  }

  double nonNegative(const json& object, const std::string& key) const {
    const json& v = member(object, key, "a number >= 0");
    if (!v.is_number() || !(v.get<double>() >= 0.0)) fail(key, "a number >= 0");
    return v.get<double>();
  }

  long integer(const json& object, const std::string& key, long lower, long upper) const {
    const std::string expected = "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
    const json& v = member(object, key, expected);
    if (!v.is_number_integer() || v.get<long>() < lower || v.get<long>() > upper) fail(key, expected);
    return v.get<long>();
  }

  const json& string(const json& object, const std::string& key) const {
    const json& v = member(object, key, "a string");
    if (!v.is_string()) fail(key, "a string");
    return v;
  }

  /// A nested array of the given shape whose elements pass `leaf` (described by `expected`).
  const json& array(const json& object, const std::string& key, const std::vector<std::size_t>& shape,
                    const std::function<bool(const json&)>& leaf, const std::string& expected) const {
    std::string description = "an array";
    for (std::size_t d = 0; d < shape.size(); ++d)
      description += (d == 0 ? " of " : " x ") + std::to_string(shape[d]);
    description += " " + expected;
    const json& v = member(object, key, description);
    check(v, key, shape, 0, leaf, description);
    return v;
  }

  const json& numbers(const json& object, const std::string& key, const std::vector<std::size_t>& shape) const {
    return array(object, key, shape, [](const json& x) { return x.is_number(); }, "numbers");
  }

 private:
  void check(const json& v, const std::string& key, const std::vector<std::size_t>& shape, std::size_t depth,
             const std::function<bool(const json&)>& leaf, const std::string& description) const {
    if (depth == shape.size()) {
      if (!leaf(v)) fail(key, description);
      return;
    }
    if (!v.is_array() || v.size() != shape[depth]) fail(key, description);
    for (std::size_t i = 0; i < v.size(); ++i) check(v[i], indexKey(key, i), shape, depth + 1, leaf, description);
  }

  std::string file_;
};

struct RobotSize {
  std::size_t bodies = 0, contacts = 0, joints = 0;
};

json pageRobot(const Reader& r, const json& plan, RobotSize& size) {
  const json& robot = r.member(plan, "robot", "the robot description");
  json out;
  out["name"] = r.string(robot, "robot.name");
  out["mass"] = r.positive(robot, "robot.mass");
  const json& joints = r.member(robot, "robot.joints", "an array of joint names");
  size.joints = joints.is_array() ? joints.size() : 0;
  out["joints"] = r.array(robot, "robot.joints", {size.joints}, [](const json& x) { return x.is_string(); }, "names");
  const json& bodies = r.member(robot, "robot.bodies", "an array of bodies");
  if (!bodies.is_array() || bodies.empty()) r.fail("robot.bodies", "a non-empty array of bodies");
  size.bodies = bodies.size();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string key = indexKey("robot.bodies", i);
    const long parent = i == 0 ? r.integer(bodies[i], key + ".parent", -1, -1)
                               : r.integer(bodies[i], key + ".parent", 0, static_cast<long>(i) - 1);
    out["bodies"].push_back({{"name", r.string(bodies[i], key + ".name")}, {"parent", parent}});
  }
  const json& contacts = r.member(robot, "robot.contacts", "an array of contact points");
  if (!contacts.is_array() || contacts.empty()) r.fail("robot.contacts", "a non-empty array of contact points");
  size.contacts = contacts.size();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string key = indexKey("robot.contacts", i);
    out["contacts"].push_back({{"name", r.string(contacts[i], key + ".name")},
                               {"radius", r.nonNegative(contacts[i], key + ".radius")},
                               {"body", r.integer(contacts[i], key + ".body", 0, static_cast<long>(size.bodies) - 1)}});
  }
  out["effort_limits"] = r.array(robot, "robot.effort_limits", {size.joints},
                                 [](const json& x) { return x.is_number() && x.get<double>() > 0.0; }, "positive numbers");
  return out;
}

/// The part of the plan.json layout that the page draws for every trajectory, planned or executed.
json pageTrajectory(const Reader& r, const json& j, const RobotSize& size) {
  json out;
  out["dt"] = r.positive(j, "dt");
  const std::size_t N = static_cast<std::size_t>(r.integer(j, "knots", 1, 10'000'000));
  out["knots"] = N;
  out["time"] = r.numbers(j, "time", {N + 1});
  out["q"] = r.numbers(j, "q", {N + 1, 7 + size.joints});
  out["body_positions"] = r.numbers(j, "body_positions", {N + 1, size.bodies, 3});
  out["contact_positions"] = r.numbers(j, "contact_positions", {N + 1, size.contacts, 3});
  out["contact_forces"] = r.numbers(j, "contact_forces", {N, size.contacts, 3});
  out["contact_normals"] = r.numbers(j, "contact_normals", {N, size.contacts, 3});
  return out;
}

/// The plan's ground: its type and every primitive and friction patch (the lists after planes are
/// absent in plans from before terrain, and read as empty).
json pageGround(const Reader& r, const json& j) {
  const json& ground = r.member(j, "ground", "the ground {type, planes, boxes, heightfields, patches}");
  json out;
  out["type"] = r.string(ground, "ground.type");
  // Element i of the list `name` (an array; absent: empty unless required) read by `read`.
  const auto list = [&](const std::string& name, const std::string& expected, bool required,
                        const std::function<json(const json&, const std::string&)>& read) {
    const std::string key = "ground." + name;
    out[name] = json::array();
    if (!required && !ground.contains(name)) return;
    const json& items = r.member(ground, key, "an array of " + expected);
    if (!items.is_array()) r.fail(key, "an array of " + expected);
    for (std::size_t i = 0; i < items.size(); ++i) out[name].push_back(read(items[i], indexKey(key, i)));
  };
  const auto positive = [](const json& x) { return x.is_number() && x.get<double>() > 0.0; };
  list("planes", "planes", true, [&](const json& p, const std::string& key) {
    return json{{"point", r.numbers(p, key + ".point", {3})}, {"normal", r.numbers(p, key + ".normal", {3})}};
  });
  list("boxes", "boxes", false, [&](const json& b, const std::string& key) {
    return json{{"centre", r.numbers(b, key + ".centre", {3})},
                {"half_extents", r.array(b, key + ".half_extents", {3}, positive, "positive numbers")},
                {"yaw", r.number(b, key + ".yaw")}};
  });
  list("heightfields", "heightfields", false, [&](const json& f, const std::string& key) {
    const long rows = r.integer(f, key + ".rows", 2, 100'000), cols = r.integer(f, key + ".cols", 2, 100'000);
    const json& heights = r.numbers(f, key + ".heights", {static_cast<std::size_t>(rows * cols)});
    const double base = r.number(f, key + ".base");
    if (!std::all_of(heights.begin(), heights.end(), [&](const json& h) { return h.get<double>() > base; }))
      r.fail(key + ".base", "a number below every height");
    return json{{"origin", r.numbers(f, key + ".origin", {2})},
                {"size", r.array(f, key + ".size", {2}, positive, "positive numbers")},
                {"rows", rows}, {"cols", cols}, {"heights", heights}, {"base", base}};
  });
  list("patches", "friction patches", false, [&](const json& p, const std::string& key) {
    const json& min = r.numbers(p, key + ".min", {2});
    const json& max = r.numbers(p, key + ".max", {2});
    if (max[0].get<double>() < min[0].get<double>() || max[1].get<double>() < min[1].get<double>())
      r.fail(key + ".max", "2 numbers >= min");
    return json{{"min", min}, {"max", max}, {"mu", r.positive(p, key + ".mu")}};
  });
  return out;
}

json pagePlan(const std::string& file, const json& j, RobotSize& size) {
  const Reader r(file);
  if (!j.is_object()) r.fail("", "a glissade plan (a JSON object)");
  if (formatOf(j) != "glissade-plan-2") r.fail("format", "a glissade plan (format glissade-plan-2)");
  json robot = pageRobot(r, j, size);
  json out = pageTrajectory(r, j, size);
  const std::size_t N = out["knots"].get<std::size_t>();
  out["scenario"] = r.string(j, "scenario");
  out["robot"] = std::move(robot);
  out["mu"] = r.positive(j, "mu");
  out["com_positions"] = r.numbers(j, "com_positions", {N + 1, 3});
  out["contact_velocities"] = r.numbers(j, "contact_velocities", {N, size.contacts, 3});
  out["contact"] = r.array(j, "contact", {N, size.contacts},
                           [](const json& x) { return x == "open" || x == "stick" || x == "slip"; }, "of \"open\", \"stick\" or \"slip\"");
  out["u"] = r.numbers(j, "u", {N, size.joints});
  // Absent in plans from before it was recorded: every contact had the plan's mu.
  out["friction"] = j.contains("friction")
                        ? r.array(j, "friction", {N, size.contacts},
                                  [](const json& x) { return x.is_number() && x.get<double>() > 0.0; }, "positive numbers")
                        : json(nullptr);
  out["ground"] = pageGround(r, j);
  return out;
}

json pageExecuted(const std::string& file, const json& j, const RobotSize& size, const std::string& name) {
  const Reader r(file);
  if (!j.is_object()) r.fail("", "a trajectory in the plan.json layout (a JSON object)");
  if (formatOf(j) != "glissade-plan-2") r.fail("format", "a trajectory in the plan.json layout (format glissade-plan-2)");
  const json& robot = r.member(j, "robot", "the robot description");
  const auto sameCount = [&](const char* key, std::size_t count) {
    const std::string k = std::string("robot.") + key;
    const json& v = r.member(robot, k, "an array");
    if (!v.is_array() || v.size() != count) r.fail(k, "the plan's robot (" + std::to_string(count) + " " + key + ")");
  };
  sameCount("bodies", size.bodies);
  sameCount("contacts", size.contacts);
  sameCount("joints", size.joints);
  json out = pageTrajectory(r, j, size);
  out["name"] = name;
  out["file"] = fs::path(file).filename().string();
  if (j.contains("mpc")) {
    // The per-update arrays of glissade mpc; the twists are absent in files of earlier versions.
    const json& m = j["mpc"];
    if (!m.is_object()) r.fail("mpc", "the per-update arrays of glissade mpc (an object)");
    const std::size_t M = out["knots"].get<std::size_t>();
    json page;
    page["update_period"] = r.positive(m, "mpc.update_period");
    page["time"] = r.numbers(m, "mpc.time", {M});
    page["compute_ms"] = r.numbers(m, "mpc.compute_ms", {M});
    page["base_twist"] = m.contains("base_twist") ? r.numbers(m, "mpc.base_twist", {M, 6}) : json();
    page["commanded_twist"] =
        m.contains("commanded_twist")
            ? r.array(m, "mpc.commanded_twist", {M},
                      [](const json& c) {
                        return c.is_null() || (c.is_array() && c.size() == 6 &&
                                               std::all_of(c.begin(), c.end(), [](const json& x) { return x.is_number(); }));
                      },
                      "of 6 numbers or null")
            : json();
    out["mpc"] = std::move(page);
  }
  return out;
}

json pageSummary(const std::string& file, const json& j) {
  const Reader r(file);
  if (!j.is_object()) r.fail("", "an optimization summary (a JSON object)");
  json out = json::object();
  const auto copy = [&](const char* key, bool (json::*is)() const noexcept, const char* expected) {
    if (!j.contains(key)) return;
    if (!(j[key].*is)()) r.fail(key, expected);
    out[key] = j[key];
  };
  copy("status", &json::is_string, "a string");
  copy("converged", &json::is_boolean, "true or false");
  for (const char* key : {"iterations", "initial_cost", "final_cost", "wall_time", "mean_iteration_rate", "threads"})
    copy(key, &json::is_number, "a number");
  copy("metrics", &json::is_object, "an object of task metrics");
  const json& history = r.member(j, "history", "an array of iterations");
  if (!history.is_array()) r.fail("history", "an array of iterations");
  json iteration = json::array(), cost = json::array();
  for (std::size_t i = 0; i < history.size(); ++i) {
    const std::string key = indexKey("history", i);
    iteration.push_back(r.integer(history[i], key + ".iteration", 0, 100'000'000));
    const json& c = r.member(history[i], key + ".normalized_cost", "a number");
    if (!c.is_number()) r.fail(key + ".normalized_cost", "a number");
    cost.push_back(c);
  }
  out["history"] = {{"iteration", iteration}, {"normalized_cost", cost}};
  return out;
}

/// Rounds every floating-point number to six significant digits (the page needs no more; it keeps
/// a 4 s plan well under a megabyte).
void roundNumbers(json& j) {
  if (j.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", j.get<double>());
    j = std::strtod(text, nullptr);
  } else if (j.is_structured()) {
    for (json& child : j) roundNumbers(child);
  }
}

/// The page of a failed run (summary.json with "failure", no plan): what failed, in words.
std::string failurePage(const std::string& file, const json& summary) {
  const Reader r(file);
  const auto text = [&](const char* key) {
    const json& value = r.member(summary, key, "a string");
    if (!value.is_string()) r.fail(key, "a string");
    return escapeXml(value.get<std::string>());
  };
  const std::string scenario = text("scenario"), robot = text("robot"), status = text("status");
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>glissade: " + scenario +
         " failed</title><style>body{font:16px/1.5 system-ui,sans-serif;max-width:50em;margin:2em auto;padding:0 1em}"
         "h1{font-size:1.4em}.failure{border-left:4px solid #c33;padding:.5em 1em;background:#fdf2f2}</style></head>"
         "<body><h1>" + scenario + " (" + robot + "): " + status + "</h1><p class=\"failure\">" + text("failure") +
         "</p><p>No plan was written. summary.json holds the same text and, under <code>divergence</code>, where "
         "the rollout left the robot's physical states.</p></body></html>\n";
}

}  // namespace

std::string reportHtml(const ResultFiles& files) {
  if (!files.find("plan.json"))
    if (const std::optional<json> summary = readJson(files, "summary.json", false);
        summary && summary->is_object() && summary->contains("failure"))
      return failurePage(files.path("summary.json"), *summary);
  json data;
  data["format"] = "glissade-report-data-2";
  RobotSize size;
  data["plan"] = pagePlan(files.path("plan.json"), *readJson(files, "plan.json", true), size);
  const std::optional<json> summary = readJson(files, "summary.json", false);
  // An MPC summary (glissade mpc) has no optimization header or cost history to show.
  const bool optimizationSummary =
      summary && formatOf(*summary) != "glissade-mpc-summary-1";
  data["summary"] = optimizationSummary ? pageSummary(files.path("summary.json"), *summary) : json(nullptr);
  data["executed"] = json::array();
  for (const auto& [name, label] : {std::pair{"trajectory.json", "tracking"}, std::pair{"mpc.json", "MPC"}})
    if (const std::optional<json> executed = readJson(files, name, false))
      data["executed"].push_back(pageExecuted(files.path(name), *executed, size, label));
  roundNumbers(data);

  // Inside <script type="application/json"> nothing may read as a tag: '<' only occurs in strings,
  // where \u003c is the same character.
  std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) escaped += c == '<' ? std::string("\\u003c") : std::string(1, c);

  const std::string_view page = report_page::kTemplate;
  const std::size_t at = page.find(report_page::kDataPlaceholder);
  std::string html;
  html.reserve(page.size() + escaped.size());
  html.append(page.substr(0, at)).append(escaped).append(page.substr(at + report_page::kDataPlaceholder.size()));
  return html;
}

std::string reportHtml(const std::string& directory) {
  if (!fs::is_directory(directory)) throw InputError(directory, "", "a result directory (of glissade optimize)");
  return reportHtml(readResultFiles(directory, kInputs));
}

std::string writeReport(const std::string& directory, const std::string& file) {
  const std::string path = file.empty() ? (fs::path(directory) / "report.html").string() : file;
  writeFileAtomically(path, reportHtml(directory));
  return path;
}

}  // namespace glissade
