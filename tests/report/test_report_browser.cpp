// The report page in real headless Chromium (Debian's chromium, driven by check_page.mjs with
// playwright-core): the 3D view draws, every plot has data, the time slider moves the drawn robot,
// the page logs no error and loads nothing, slipping feet are drawn slipping exactly at the steps
// where the plan says they slip, and the terrain (boxes, heightfields, friction patches) is drawn.
// Skipped, with a message, where Chromium is not installed.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "report_fixture.hpp"

namespace glissade::testing {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kChromium = "/usr/bin/chromium";

void expectNear3(const json& drawn, const json& planned, const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(drawn[c].get<double>(), planned[c].get<double>(), 1e-5) << what << " [" << c << "]";
}

class ReportPage : public ReportTest {
 protected:
  void SetUp() override {
    ReportTest::SetUp();
    if (::access(kChromium, X_OK) != 0)
      GTEST_SKIP() << "Chromium is not installed (" << kChromium
                   << "; Debian package chromium, see scripts/install-deps.sh): the report's browser tests cannot run";
  }

  /// glissade report DIR, then the page measured in Chromium (check_page.mjs); the screenshot is
  /// kept in the build tree.
  json measure(const fs::path& dir) {
    const CommandRun report = glissade({"report", dir.string()});
    EXPECT_EQ(report.exitCode, 0) << report.output;
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path shots = fs::path(GLISSADE_REPORT_SCREENSHOTS) / test->name();
    const CommandRun run = runCommand(GLISSADE_NODE, {GLISSADE_CHECK_PAGE, GLISSADE_NODE_MODULES, kChromium,
                                                      (dir / "report.html").string(), shots.string()});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    // The measurements are the last line (node or Chromium may print before it).
    const std::string output = run.output.substr(0, run.output.find_last_not_of('\n') + 1);
    const std::size_t last = output.rfind('\n');
    json result;
    try {
      result = json::parse(last == std::string::npos ? output : output.substr(last + 1));
    } catch (const json::parse_error&) {
      ADD_FAILURE() << "check_page.mjs printed no measurements:\n" << run.output;
      return json::object();
    }
    std::cout << "screenshot: " << (shots / "report.png").string() << "\n";
    EXPECT_TRUE(result.at("errors").empty()) << "the page logged errors:\n" << result.at("errors").dump(2);
    EXPECT_TRUE(result.at("requests").empty()) << "the page loaded:\n" << result.at("requests").dump(2);
    return result;
  }
};

TEST_F(ReportPage, DrawsTheMotionEveryPlotAndTheGhostAndTheSliderMovesTheRobot) {
  const fs::path dir = optimize("short_step", {"--no-report"});
  const CommandRun track = glissade({"track", (dir / "plan.json").string(), "--out", dir.string(), "--quiet"});
  ASSERT_EQ(track.exitCode, 0) << track.output;
  const json plan = readJsonFile(dir / "plan.json");
  const json executed = readJsonFile(dir / "trajectory.json");
  const json r = measure(dir);
  ASSERT_TRUE(r.contains("plots")) << r.dump();

  // Not blank: a uniform canvas has no luminance deviation.
  EXPECT_GT(r.at("canvas").at("width").get<int>(), 200);
  EXPECT_GT(r.at("canvas").at("deviation").get<double>(), 8.0) << r.at("canvas");

  std::set<std::string> expected = {"contact-heights", "cost", "slip-speed", "com-cop"};
  for (const json& f : plan.at("robot").at("contacts")) {
    expected.insert("normal-force-" + f.at("name").get<std::string>());
    expected.insert("torques-" + f.at("name").get<std::string>());
  }
  std::set<std::string> shown;
  for (const json& p : r.at("plots")) {
    const std::string id = p.at("id");
    shown.insert(id);
    int dataPoints = 0;
    for (const json& s : p.at("series"))
      if (!s.at("reference").get<bool>()) dataPoints = std::max(dataPoints, s.at("points").get<int>());
    EXPECT_GE(dataPoints, 2) << id << ": no data series";
    EXPECT_GT(p.at("coloured").get<int>(), 40) << id << ": no data drawn on the canvas";
    if (id.rfind("normal-force-", 0) == 0) {
      ASSERT_EQ(p.at("series").size(), 2u) << id;
      EXPECT_EQ(p.at("series")[1].at("label"), "tracking") << id;
      EXPECT_GE(p.at("series")[1].at("points").get<int>(), 2) << id << ": executed force not plotted";
    }
  }
  EXPECT_EQ(shown, expected);

  // Home and End on the slider: the drawn feet are the plan's at the first and the last state, the
  // ghost's are the tracked trajectory's, and the picture changed where the robot moved.
  const json& slider = r.at("slider");
  const std::size_t N = plan.at("knots");
  EXPECT_EQ(slider.at("start").at("state"), 0);
  EXPECT_EQ(slider.at("end").at("state"), N);
  for (std::size_t f = 0; f < plan.at("robot").at("contacts").size(); ++f) {
    expectNear3(slider.at("start").at("pose").at("robot").at("contacts")[f], plan.at("contact_positions")[0][f], "foot at state 0");
    expectNear3(slider.at("end").at("pose").at("robot").at("contacts")[f], plan.at("contact_positions")[N][f], "foot at state N");
    ASSERT_EQ(slider.at("end").at("pose").at("ghosts").size(), 1u);
    expectNear3(slider.at("end").at("pose").at("ghosts")[0].at("contacts")[f],
                executed.at("contact_positions")[executed.at("knots").get<std::size_t>()][f], "ghost foot at the end");
  }
  const json& base0 = slider.at("start").at("pose").at("robot").at("base").at("position");
  const json& baseN = slider.at("end").at("pose").at("robot").at("base").at("position");
  EXPECT_GT(std::hypot(baseN[0].get<double>() - base0[0].get<double>(), baseN[1].get<double>() - base0[1].get<double>()), 0.01)
      << "the drawn base did not move";
  EXPECT_GT(slider.at("changed").get<double>(), 0.002) << "the 3D view did not change with the slider";
}

// An MPC run outlasts its first plan (plan.json, 0.5 s): the timeline spans the run; after the plan's
// end the robot holds its last state and the ghost goes on to the run's end.
TEST_F(ReportPage, TimelineOfAnMpcRunSpansTheWholeRun) {
  const fs::path dir = dir_ / "mpc";
  const CommandRun mpc = glissade({"mpc", std::string(GLISSADE_SOURCE_DIR) + "/scenarios/push_recovery.yaml", "--duration", "0.8",
                                   "--out", dir.string(), "--no-report", "--quiet"});
  ASSERT_EQ(mpc.exitCode, 0) << mpc.output;
  const json plan = readJsonFile(dir / "plan.json");
  const json executed = readJsonFile(dir / "mpc.json");
  const std::size_t N = plan.at("knots"), M = executed.at("knots");
  const double planEnd = plan.at("time")[N].get<double>(), runEnd = executed.at("time")[M].get<double>();
  ASSERT_NEAR(runEnd, 0.8, 1e-9);
  ASSERT_LT(planEnd, runEnd - 0.1);
  const json r = measure(dir);
  ASSERT_TRUE(r.contains("slider")) << r.dump();
  const json& end = r.at("slider").at("end");
  EXPECT_NEAR(end.at("time").get<double>(), runEnd, 1e-9);
  EXPECT_EQ(end.at("state").get<std::size_t>(), N + static_cast<std::size_t>(std::lround((runEnd - planEnd) / plan.at("dt").get<double>())));
  for (std::size_t f = 0; f < plan.at("robot").at("contacts").size(); ++f) {
    expectNear3(end.at("pose").at("robot").at("contacts")[f], plan.at("contact_positions")[N][f], "robot foot held at the plan's end");
    expectNear3(end.at("pose").at("ghosts")[0].at("contacts")[f], executed.at("contact_positions")[M][f], "ghost foot at the run's end");
  }
  // Every frame beyond the plan shows the plan's last step.
  const json& steps = r.at("steps");
  ASSERT_EQ(steps.size(), end.at("state").get<std::size_t>() + 1);
  const std::string firstFoot = plan.at("robot").at("contacts")[0].at("name");
  for (std::size_t k = N; k < steps.size(); ++k) EXPECT_EQ(steps[k].at("contacts").at(firstFoot).at("step"), N - 1) << "frame " << k;
}

// An MPC run's own plots: commanded vs executed base velocity, the contact timeline and the
// compute time per update, from mpc.json (1.2 s of mpc_walk.yaml: standing until 0.4 s, then
// walking with the feet lifting).
TEST_F(ReportPage, MpcRunShowsTheCommandedVelocityTheGaitAndTheComputeTime) {
  const fs::path dir = dir_ / "mpc_walk";
  const CommandRun mpc = glissade({"mpc", std::string(GLISSADE_SOURCE_DIR) + "/scenarios/mpc_walk.yaml", "--duration",
                                   "1.2", "--out", dir.string(), "--no-report", "--quiet"});
  ASSERT_EQ(mpc.exitCode, 0) << mpc.output;
  const json executed = readJsonFile(dir / "mpc.json");
  const int M = executed.at("knots");
  const json r = measure(dir);
  ASSERT_TRUE(r.contains("plots")) << r.dump();
  std::map<std::string, json> plots;
  for (const json& p : r.at("plots")) plots[p.at("id")] = p;
  for (const char* id : {"mpc-base-velocity", "mpc-contact-timeline", "mpc-compute"}) {
    ASSERT_TRUE(plots.count(id)) << id << " missing";
    EXPECT_GT(plots[id].at("coloured").get<int>(), 40) << id << ": no data drawn on the canvas";
  }
  // forward, forward commanded, lateral, lateral commanded, yaw rate, yaw rate commanded: every
  // update measured, a command in every update (stand, then walk).
  const json& velocity = plots["mpc-base-velocity"].at("series");
  ASSERT_EQ(velocity.size(), 6u);
  for (const json& s : velocity) EXPECT_EQ(s.at("points").get<int>(), M) << s.at("label");
  // One bar per foot: loaded while standing, gaps once the trot starts.
  const json& timeline = plots["mpc-contact-timeline"].at("series");
  ASSERT_EQ(timeline.size(), 4u);
  for (const json& s : timeline) {
    EXPECT_GT(s.at("points").get<int>(), M / 3) << s.at("label");
    EXPECT_LT(s.at("points").get<int>(), M) << s.at("label") << ": never lifted";
  }
  EXPECT_EQ(plots["mpc-compute"].at("series")[0].at("points").get<int>(), M);
}

TEST_F(ReportPage, ShowsSlippingFeetSlippingWhenTheySlip) {
  const fs::path dir = optimize("lateral_slide", {"--no-report"});
  const json plan = readJsonFile(dir / "plan.json");
  const std::size_t N = plan.at("knots");
  const json& feet = plan.at("robot").at("contacts");
  const json& contact = plan.at("contact");

  // The scenario must still make a foot slip at some steps and not at others.
  bool mixed = false;
  for (std::size_t f = 0; f < feet.size(); ++f) {
    std::set<std::string> modes;
    for (std::size_t n = 0; n < N; ++n) modes.insert(contact[n][f].get<std::string>());
    mixed = mixed || (modes.count("slip") && modes.size() > 1);
  }
  ASSERT_TRUE(mixed) << "lateral_slide no longer has a foot that both slips and does not: " << contact.dump();

  const json r = measure(dir);
  ASSERT_TRUE(r.contains("steps")) << r.dump();
  const json& colors = r.at("modeColors");
  ASSERT_EQ(r.at("steps").size(), N + 1);
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const std::string name = feet[f].at("name");
    SCOPED_TRACE(name);
    json column = json::array();
    for (std::size_t n = 0; n < N; ++n) column.push_back(contact[n][f]);
    EXPECT_EQ(r.at("contactModes").at(name), column) << "the page derives other contact modes";
    // What is drawn at every state: the step that ended there, in its mode's colour.
    for (std::size_t k = 0; k <= N; ++k) {
      const json& step = r.at("steps")[k];
      const json& drawn = step.at("contacts").at(name);
      const std::size_t n = k == 0 ? 0 : k - 1;
      const std::string mode = contact[n][f];
      ASSERT_EQ(step.at("state"), k);
      EXPECT_EQ(drawn.at("step"), n) << "state " << k;
      EXPECT_EQ(drawn.at("mode"), mode) << "state " << k;
      EXPECT_EQ(drawn.at("arrowColor"), colors.at(mode)) << "state " << k;
      EXPECT_EQ(drawn.at("coneColor"), colors.at(mode)) << "state " << k;
      EXPECT_EQ(drawn.at("coneVisible").get<bool>(), mode != "open") << "state " << k;
      // The cone opens along the ground normal of the step.
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(drawn.at("coneAxis")[i].get<double>(), plan.at("contact_normals")[n][f][i].get<double>(), 1e-6)
            << "state " << k;
      // ... with the slope of the contact's friction coefficient over that step.
      EXPECT_NEAR(drawn.at("coneSlope").get<double>(), plan.at("friction")[n][f].get<double>(), 1e-6) << "state " << k;
    }
    // The slip-speed plot: |v_t| of the contact point (flat ground: |v_xy|) while loaded, nothing while open.
    const json& series = r.at("slipSpeeds")[f];
    ASSERT_EQ(series.at("label"), name);
    for (std::size_t n = 0; n < N; ++n) {
      const json& v = plan.at("contact_velocities")[n][f];
      const json& plotted = series.at("values")[n];
      if (contact[n][f] == "open") {
        EXPECT_TRUE(plotted.is_null()) << "step " << n;
      } else {
        const double speed = std::hypot(v[0].get<double>(), v[1].get<double>());
        ASSERT_TRUE(plotted.is_number()) << "step " << n;
        EXPECT_NEAR(plotted.get<double>(), speed, 1e-5 * speed + 1e-9) << "step " << n;
      }
    }
  }
}

// The terrain is drawn: a yawed box, a heightfield as a mesh of its samples and friction patches
// in the colour of their mu, named by the legend; each contact's friction cone has its own mu. The plan is a short_step plan whose ground gets
// these primitives added (the page draws the ground as given; the motion need not touch it).
TEST_F(ReportPage, DrawsTheTerrainBoxesHeightfieldAndFrictionPatches) {
  const fs::path dir = optimize("short_step", {"--no-report"});
  json plan = readJsonFile(dir / "plan.json");
  json& ground = plan.at("ground");
  ground["type"] = "terrain";
  ground["boxes"] = json::array({{{"centre", {0.6, 0.3, 0.05}}, {"half_extents", {0.2, 0.1, 0.05}}, {"yaw", 0.4}}});
  json heights = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) heights.push_back(0.02 * r + 0.01 * (c % 2));
  ground["heightfields"] = json::array({{{"origin", {-0.8, -0.6}}, {"size", {0.4, 0.3}}, {"rows", 4}, {"cols", 5},
                                          {"heights", heights}, {"base", -0.2}}});
  ground["patches"] = json::array({{{"min", {-0.3, -0.4}}, {"max", {0.1, -0.2}}, {"mu", 0.2}},
                                   {{"min", {0.2, -0.4}}, {"max", {0.4, -0.1}}, {"mu", 1.1}}});
  // The first contact on the slippery patch's mu at every step: its cones open at that slope,
  // the others' at the scenario's mu.
  for (json& row : plan.at("friction")) row[0] = 0.2;
  std::ofstream(dir / "plan.json") << plan.dump();
  const json r = measure(dir);
  ASSERT_TRUE(r.contains("ground")) << r.dump();
  const json& contacts = plan.at("robot").at("contacts");
  ASSERT_TRUE(r.contains("steps")) << r.dump();
  for (const json& step : r.at("steps"))
    for (std::size_t f = 0; f < contacts.size(); ++f) {
      const json& cone = step.at("contacts").at(contacts[f].at("name").get<std::string>());
      EXPECT_NEAR(cone.at("coneSlope").get<double>(), f == 0 ? 0.2 : plan.at("mu").get<double>(), 1e-6)
          << "state " << step.at("state") << ", contact " << f;
    }
  const json& drawn = r.at("ground");

  ASSERT_EQ(drawn.at("boxes").size(), 1u) << drawn.dump();
  expectNear3(drawn.at("boxes")[0].at("centre"), json{0.6, 0.3, 0.05}, "box centre");
  expectNear3(drawn.at("boxes")[0].at("size"), json{0.4, 0.2, 0.1}, "box size");
  EXPECT_NEAR(drawn.at("boxes")[0].at("yaw").get<double>(), 0.4, 1e-6);

  ASSERT_EQ(drawn.at("heightfields").size(), 1u) << drawn.dump();
  const json& field = drawn.at("heightfields")[0];
  EXPECT_EQ(field.at("vertices"), 20);
  EXPECT_EQ(field.at("triangles"), 2 * 3 * 4);
  EXPECT_NEAR(field.at("zRange")[0].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(field.at("zRange")[1].get<double>(), 0.07, 1e-6);

  ASSERT_EQ(drawn.at("patches").size(), 2u) << drawn.dump();
  std::set<std::string> colours;
  for (int i = 0; i < 2; ++i) {
    const json& patch = drawn.at("patches")[i];
    const json& given = ground.at("patches")[i];
    for (int k = 0; k < 2; ++k) {
      const double min = given.at("min")[k].get<double>(), max = given.at("max")[k].get<double>();
      EXPECT_NEAR(patch.at("centre")[k].get<double>(), (min + max) / 2, 1e-6) << "patch " << i;
      EXPECT_NEAR(patch.at("size")[k].get<double>(), max - min, 1e-6) << "patch " << i;
    }
    EXPECT_EQ(patch.at("mu"), given.at("mu")) << "patch " << i;
    colours.insert(patch.at("color").get<std::string>());
  }
  EXPECT_EQ(colours.size(), 2u) << "patches of different mu in one colour";
  // The legend: the scenario's mu, then each patch's.
  const json& legend = drawn.at("legend");
  ASSERT_EQ(legend.size(), 3u) << legend.dump();
  EXPECT_NE(legend[0].get<std::string>().find("scenario"), std::string::npos) << legend.dump();
  EXPECT_EQ(legend[1], "mu = 0.2");
  EXPECT_EQ(legend[2], "mu = 1.1");
}

}  // namespace

}  // namespace glissade::testing
