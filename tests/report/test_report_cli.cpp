// `glissade report` and the report step of `glissade optimize`, run as the built binary: where the
// page goes, that it is self-contained and carries the data, and the messages for bad input.
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "report_fixture.hpp"

namespace glissade::testing {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeJson(const fs::path& file, const json& j) { std::ofstream(file) << j.dump(); }

/// The data the page carries (the JSON inside <script id="glissade-data">).
json pageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"glissade-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) throw std::runtime_error("no page data");
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

class ReportCli : public ReportTest {};

TEST_F(ReportCli, WritesOneSelfContainedPageNextToThePlanAndPrintsItsPath) {
  const fs::path dir = optimize("short_step", {"--no-report"});
  ASSERT_FALSE(fs::exists(dir / "report.html")) << "--no-report wrote a report";
  const CommandRun run = glissade({"report", dir.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(run.output, (dir / "report.html").string() + "\n");
  const std::string html = readText(dir / "report.html");
  EXPECT_LT(html.size(), 3u << 20) << "a 0.3 s plan should make a small page";
  // Nothing is loaded from elsewhere: no external scripts, styles, images or frames.
  for (const char* external : {"<script src", "<link", "<img", "<iframe", "@import", "url(http"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  // The page's packages are inlined, with their licenses.
  const json web = readJsonFile(fs::path(GLISSADE_SOURCE_DIR) / "src/report/web/package.json");
  for (const auto& [name, version] : web.at("dependencies").items())
    EXPECT_NE(html.find(name + " " + version.get<std::string>() + "\n"), std::string::npos) << name;
  const json data = pageData(html);
  const json plan = readJsonFile(dir / "plan.json");
  EXPECT_EQ(data.at("format"), "glissade-report-data-2");
  EXPECT_EQ(data.at("plan").at("knots"), plan.at("knots"));
  EXPECT_EQ(data.at("plan").at("contact"), plan.at("contact"));
  EXPECT_EQ(data.at("plan").at("robot").at("effort_limits").size(), plan.at("robot").at("joints").size());
  EXPECT_NEAR(data.at("plan").at("contact_positions")[7][2][0].get<double>(), plan.at("contact_positions")[7][2][0].get<double>(), 1e-6);
  EXPECT_EQ(data.at("summary").at("history").at("normalized_cost").size(),
            readJsonFile(dir / "summary.json").at("history").size());
  EXPECT_TRUE(data.at("executed").empty());
  // The ground's lists: the plan's planes; boxes, heightfields and patches empty on flat ground.
  const json& ground = data.at("plan").at("ground");
  EXPECT_EQ(ground.at("planes").size(), plan.at("ground").at("planes").size());
  for (const char* list : {"boxes", "heightfields", "patches"}) EXPECT_EQ(ground.at(list), json::array()) << list;
}

TEST_F(ReportCli, OptimizeWritesTheReportByDefault) {
  const fs::path dir = optimize("short_step");
  EXPECT_TRUE(fs::exists(dir / "report.html"));
}

TEST_F(ReportCli, OutChoosesTheFile) {
  const fs::path dir = optimize("short_step", {"--no-report"});
  const fs::path file = dir_ / "elsewhere" / "page.html";
  const CommandRun run = glissade({"report", dir.string(), "--out", file.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(run.output, file.string() + "\n");
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST_F(ReportCli, CarriesTheExecutedTrajectoriesWhenPresent) {
  const fs::path dir = optimize("short_step", {"--no-report"});
  const CommandRun track = glissade({"track", (dir / "plan.json").string(), "--out", dir.string(), "--quiet"});
  ASSERT_EQ(track.exitCode, 0) << track.output;
  ASSERT_TRUE(fs::exists(dir / "trajectory.json"));
  ASSERT_EQ(glissade({"report", dir.string()}).exitCode, 0);
  json data = pageData(readText(dir / "report.html"));
  ASSERT_EQ(data.at("executed").size(), 1u);
  EXPECT_EQ(data.at("executed")[0].at("name"), "tracking");
  EXPECT_EQ(data.at("executed")[0].at("file"), "trajectory.json");
  EXPECT_EQ(data.at("executed")[0].at("knots"), readJsonFile(dir / "trajectory.json").at("knots"));

  // mpc.json has the same layout; the tracked trajectory stands in for one here.
  fs::copy_file(dir / "trajectory.json", dir / "mpc.json");
  ASSERT_EQ(glissade({"report", dir.string()}).exitCode, 0);
  data = pageData(readText(dir / "report.html"));
  ASSERT_EQ(data.at("executed").size(), 2u);
  EXPECT_EQ(data.at("executed")[1].at("name"), "MPC");
  EXPECT_EQ(data.at("executed")[1].at("file"), "mpc.json");
}

TEST_F(ReportCli, BadInputExitsWithTwoNamingTheFileAndTheKey) {
  const fs::path source = optimize("short_step", {"--no-report"});
  ASSERT_EQ(glissade({"track", (source / "plan.json").string(), "--out", source.string(), "--quiet"}).exitCode, 0);
  struct Case {
    std::string name;
    std::function<void(const fs::path&)> spoil;
    std::string message;  ///< expected in the output
  };
  const auto edit = [](const char* file, std::function<void(json&)> change) {
    return [file, change](const fs::path& dir) {
      json j = readJsonFile(dir / file);
      change(j);
      writeJson(dir / file, j);
    };
  };
  const std::vector<Case> cases = {
      {"no plan", [](const fs::path& dir) { fs::remove(dir / "plan.json"); }, "plan.json: a file (it is missing"},
      {"plan not JSON", [](const fs::path& dir) { std::ofstream(dir / "plan.json") << "{\"format\": "; }, "plan.json: valid JSON"},
      {"not a plan", edit("plan.json", [](json& j) { j["format"] = "something else"; }), "plan.json: format: a glissade plan"},
      {"missing key", edit("plan.json", [](json& j) { j.erase("body_positions"); }), "plan.json: body_positions: an array of 31 x 13 x 3 numbers (missing)"},
      {"short row", edit("plan.json", [](json& j) { j["contact_forces"][3].erase(1); }), "plan.json: contact_forces[3]: an array of 30 x 4 x 3 numbers"},
      {"bad mode", edit("plan.json", [](json& j) { j["contact"][0][1] = "skid"; }), "plan.json: contact[0][1]: an array of 30 x 4 of \"open\", \"stick\" or \"slip\""},
      {"bad parent", edit("plan.json", [](json& j) { j["robot"]["bodies"][2]["parent"] = 5; }), "plan.json: robot.bodies[2].parent: an integer in [0, 1]"},
      {"no effort limits", edit("plan.json", [](json& j) { j["robot"].erase("effort_limits"); }), "plan.json: robot.effort_limits"},
      {"summary not JSON", [](const fs::path& dir) { std::ofstream(dir / "summary.json") << "["; }, "summary.json: valid JSON"},
      {"summary history", edit("summary.json", [](json& j) { j["history"][0].erase("normalized_cost"); }), "summary.json: history[0].normalized_cost: a number (missing)"},
      {"summary status", edit("summary.json", [](json& j) { j["status"] = 3; }), "summary.json: status: a string"},
      {"other robot", edit("trajectory.json", [](json& j) { j["robot"]["contacts"].erase(0); }), "trajectory.json: robot.contacts: the plan's robot (4 contacts)"},
      {"trajectory shape", edit("trajectory.json", [](json& j) { j["q"][0].erase(0); }), "trajectory.json: q[0]: an array of"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = dir_ / c.name;
    fs::copy(source, dir);
    c.spoil(dir);
    const CommandRun run = glissade({"report", dir.string()});
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "report.html"));
  }
  const CommandRun missing = glissade({"report", (dir_ / "nowhere").string()});
  EXPECT_EQ(missing.exitCode, 2) << missing.output;
  EXPECT_NE(missing.output.find("nowhere: a result directory"), std::string::npos) << missing.output;
  // A page that cannot be written is a failure of the work: exit 1 naming the path and the reason.
  const fs::path blocked = dir_ / "blocked";
  fs::create_directories(blocked / "report.html" / "in_the_way");
  fs::copy(source / "plan.json", blocked / "plan.json");
  const CommandRun unwritable = glissade({"report", blocked.string()});
  EXPECT_EQ(unwritable.exitCode, 1) << unwritable.output;
  EXPECT_NE(unwritable.output.find("error: cannot write '" + (blocked / "report.html").string() + "'"), std::string::npos)
      << unwritable.output;
}

}  // namespace

}  // namespace glissade::testing
