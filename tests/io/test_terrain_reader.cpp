// The scenario's terrain section and its heightfield files (io/terrain_reader.hpp): every kind
// of primitive reads into the geometry it describes (normals normalized, inclines, full sizes to
// half extents, degrees to radians, the file's first row at the far edge, PNG values onto the
// height range); plans record the terrain and read it back; bad sections and bad files are
// InputErrors naming the file and the key or line.
#include <gtest/gtest.h>

#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "glissade/contact/terrain.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/terrain_reader.hpp"

#include "command_runner.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;
const fs::path kDir = glissade::testing::scratchDirectory("glissade_terrain_reader_test");

// A greyscale PNG of `rows` x `cols` samples (8 or 16 bits), or an RGB one when `colour`.
void writePng(const fs::path& file, int rows, int cols, const std::vector<unsigned>& values, int bits, bool colour = false) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, cols, rows, bits, colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const int channels = colour ? 3 : 1, bytes = bits / 8;
  std::vector<png_byte> row(static_cast<std::size_t>(cols) * channels * bytes);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < channels; ++k) {
        const unsigned v = values[r * cols + c];
        png_byte* p = &row[(static_cast<std::size_t>(c) * channels + k) * bytes];
        if (bytes == 2) {
          p[0] = static_cast<png_byte>(v >> 8);
          p[1] = static_cast<png_byte>(v & 0xff);
        } else {
          p[0] = static_cast<png_byte>(v);
        }
      }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

// A hopper scenario (robot size L = leg length of models/hopper) with `terrain` (YAML) appended.
std::string writeScenario(const std::string& name, const std::string& terrain) {
  fs::create_directories(kDir);
  const fs::path file = kDir / (name + ".yaml");
  std::ofstream(file) << "robot: " << GLISSADE_SOURCE_DIR << "/models/hopper/hopper.yaml\nhorizon: 0.05\n"
                      << "costs: {input: 1e-3}\nsolver: {max_iterations: 1, threads: 1}\n" << terrain;
  return file.string();
}

GroundGeometry terrainOf(const Scenario& s) {
  EXPECT_EQ(s.stepper.contact.ground->type(), "terrain");
  return s.stepper.contact.ground->geometry();
}

TEST(TerrainReader, EveryPrimitiveReadsIntoItsGeometry) {
  fs::create_directories(kDir);
  std::ofstream(kDir / "bumps.csv") << "# three rows, north first\n0.0, 0.1, 0.2\n\n0.3 0.4\t0.5\n0.6,0.7,0.8\n";
  writePng(kDir / "bumps16.png", 2, 3, {0, 65535, 32768, 1, 2, 3}, 16);
  writePng(kDir / "bumps8.png", 2, 2, {0, 255, 51, 102}, 8);
  const Scenario s = loadScenario(writeScenario("every", R"(terrain:
  planes:
    - {point: [0, 0, 0], normal: [0, 0, 2]}
    - {point: [1, 0, 0], incline: 20, uphill: 90}
  boxes:
    - {centre: [0.5, 0, 0.05], size: [0.4, 1.0, 0.1], yaw: 30}
  heightfields:
    - {file: bumps.csv, origin: [-1, -2], size: [0.4, 0.6], base: -1}
    - {file: bumps16.png, origin: [2, 0], size: [1, 1], height_range: [-0.1, 0.1]}
    - {file: bumps8.png, origin: [4, 0], size: [1, 1], height_range: [0, 0.5]}
  patches:
    - {min: [0.2, -1], max: [0.6, 1], mu: 0.1}
)"));
  const GroundGeometry g = terrainOf(s);
  ASSERT_EQ(g.planes.size(), 2u);
  EXPECT_EQ(g.planes[0].normal, Vec3::UnitZ());
  const double a = 20.0 * M_PI / 180.0;
  EXPECT_LT((g.planes[1].normal - Vec3(0.0, -std::sin(a), std::cos(a))).norm(), 1e-15);
  ASSERT_EQ(g.boxes.size(), 1u);
  EXPECT_EQ(g.boxes[0].halfExtents, Vec3(0.2, 0.5, 0.05));
  EXPECT_NEAR(g.boxes[0].yaw, M_PI / 6.0, 1e-15);
  ASSERT_EQ(g.heightfields.size(), 3u);
  const GroundHeightfield& csv = g.heightfields[0];
  EXPECT_EQ(csv.rows, 3);
  EXPECT_EQ(csv.cols, 3);
  // The file's first line is the far edge: grid row 0 (y = origin_y) is the file's last line.
  EXPECT_EQ(csv.heights, (std::vector<double>{0.6, 0.7, 0.8, 0.3, 0.4, 0.5, 0.0, 0.1, 0.2}));
  EXPECT_EQ(csv.base, -1.0);
  EXPECT_EQ(csv.origin, Eigen::Vector2d(-1.0, -2.0));
  const GroundHeightfield& png16 = g.heightfields[1];
  ASSERT_EQ(png16.heights.size(), 6u);
  EXPECT_NEAR(png16.heights[3], -0.1, 1e-15);  // file row 0 -> grid row 1
  EXPECT_NEAR(png16.heights[4], 0.1, 1e-15);
  EXPECT_NEAR(png16.heights[5], -0.1 + 0.2 * 32768.0 / 65535.0, 1e-15);
  EXPECT_NEAR(png16.heights[0], -0.1 + 0.2 / 65535.0, 1e-15);
  // Default base: one robot size below the lowest sample.
  EXPECT_NEAR(png16.base, -0.1 - robotSize(*s.model), 1e-12);
  const GroundHeightfield& png8 = g.heightfields[2];
  EXPECT_NEAR(png8.heights[2], 0.0, 1e-15);
  EXPECT_NEAR(png8.heights[3], 0.5, 1e-15);
  EXPECT_NEAR(png8.heights[0], 0.1, 1e-15);
  ASSERT_EQ(g.patches.size(), 1u);
  EXPECT_EQ(g.patches[0].mu, 0.1);
}

TEST(TerrainReader, PlansRecordTheTerrainAndReadItBack) {
  fs::create_directories(kDir);
  std::ofstream(kDir / "round.csv") << "0 0.01 0\n0.02 0 0.03\n";
  const Scenario s = loadScenario(writeScenario("round", R"(terrain:
  planes: [{point: [0, 0, 0], incline: 5}]
  boxes: [{centre: [0.5, 0, 0.05], size: [0.4, 1.0, 0.1], yaw: 10}]
  heightfields: [{file: round.csv, origin: [-1, -1], size: [0.5, 0.2]}]
  patches: [{min: [0.2, -1], max: [0.6, 1], mu: 0.2}]
)"));
  const OptimizationOutcome o = optimizeScenario(s);
  const fs::path file = kDir / "terrain_plan.json";
  std::ofstream(file) << planToJson(*s.model, o.plan, {s.name, s.robotFile});
  const LoadedPlan back = readPlanJson(file.string());
  ASSERT_EQ(back.plan.contact.ground->type(), "terrain");
  const GroundGeometry a = s.stepper.contact.ground->geometry(), b = back.plan.contact.ground->geometry();
  ASSERT_EQ(b.planes.size(), 1u);
  EXPECT_EQ(a.planes[0].normal, b.planes[0].normal);
  ASSERT_EQ(b.boxes.size(), 1u);
  EXPECT_EQ(a.boxes[0].yaw, b.boxes[0].yaw);
  EXPECT_EQ(a.boxes[0].halfExtents, b.boxes[0].halfExtents);
  ASSERT_EQ(b.heightfields.size(), 1u);
  EXPECT_EQ(a.heightfields[0].heights, b.heightfields[0].heights);
  EXPECT_EQ(a.heightfields[0].base, b.heightfields[0].base);
  EXPECT_EQ(b.heightfields[0].rows, 2);
  ASSERT_EQ(b.patches.size(), 1u);
  EXPECT_EQ(b.patches[0].mu, 0.2);
  EXPECT_EQ(a.patches[0].max, b.patches[0].max);
}

struct Refused {
  const char* name;
  const char* terrain;   ///< the scenario's lines after the robot, horizon and costs
  const char* key;       ///< InputError::key(), "" for a file's own error
  const char* expected;  ///< part of InputError::expected()
  const char* file = nullptr;  ///< the file named, if not the scenario (relative to the test directory)
};

std::ostream& operator<<(std::ostream& os, const Refused& r) { return os << r.name; }

class BadTerrain : public ::testing::TestWithParam<Refused> {};

TEST_P(BadTerrain, IsRefusedNamingFileAndKey) {
  const Refused& c = GetParam();
  fs::create_directories(kDir);
  std::ofstream(kDir / "ragged.csv") << "0 0 0\n0 0\n";
  std::ofstream(kDir / "word.csv") << "0 0\n0 zero\n";
  std::ofstream(kDir / "single.csv") << "0 0 0\n";
  std::ofstream(kDir / "infinite.csv") << "0 0\n0 inf\n";
  std::ofstream(kDir / "good.csv") << "0 0\n0 0.1\n";
  std::ofstream(kDir / "fake.png") << "not an image";
  writePng(kDir / "rgb.png", 2, 2, {0, 1, 2, 3}, 8, true);
  writePng(kDir / "grey.png", 2, 2, {0, 1, 2, 3}, 8);
  if (!fs::exists(kDir / "huge.png")) writePng(kDir / "huge.png", 1001, 1000, std::vector<unsigned>(1001 * 1000, 7), 8);
  {  // a valid PNG cut in the middle of its image data
    writePng(kDir / "whole.png", 64, 64, std::vector<unsigned>(64 * 64, 9000), 16);
    std::ifstream in(kDir / "whole.png", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(kDir / "truncated.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const std::string file = writeScenario(c.name, c.terrain);
  try {
    loadScenario(file);
    FAIL() << "accepted: " << c.terrain;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), c.file ? (kDir / c.file).lexically_normal().string() : file) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

// clang-format off
const Refused kRefused[] = {
  {"empty", "terrain: {}\n", "terrain", "at least one plane, box or heightfield"},
  {"unknown_key", "terrain: {stairs: []}\n", "terrain.stairs", ""},
  {"not_a_list", "terrain: {planes: {point: [0, 0, 0]}}\n", "terrain.planes", "a list"},
  {"zero_normal", "terrain: {planes: [{point: [0, 0, 0], normal: [0, 0, 0]}]}\n", "terrain.planes[0].normal", "a non-zero vector"},
  {"normal_and_incline", "terrain: {planes: [{point: [0, 0, 0], normal: [0, 0, 1], incline: 10}]}\n", "terrain.planes[0]", "not both"},
  {"steep_incline", "terrain: {planes: [{point: [0, 0, 0], incline: 85}]}\n", "terrain.planes[0].incline", "[0, 80]"},
  {"plane_far", "terrain: {planes: [{point: [0, 0, 1e9]}]}\n", "terrain.planes[0].point[2]", "m in magnitude"},
  {"no_point", "terrain: {planes: [{normal: [0, 0, 1]}]}\n", "terrain.planes[0].point", ""},
  {"flat_box", "terrain: {boxes: [{centre: [0, 0, 0], size: [1, 1, 0]}]}\n", "terrain.boxes[0].size[2]", "a size > 0 m"},
  {"box_nan", "terrain: {boxes: [{centre: [0, .nan, 0], size: [1, 1, 1]}]}\n", "terrain.boxes[0].centre[1]", "finite"},
  {"missing_file", "terrain: {heightfields: [{file: none.csv, origin: [0, 0], size: [1, 1]}]}\n", "", "that exists", "none.csv"},
  {"ragged_rows", "terrain: {heightfields: [{file: ragged.csv, origin: [0, 0], size: [1, 1]}]}\n", "line 2", "rows of equal length", "ragged.csv"},
  {"word", "terrain: {heightfields: [{file: word.csv, origin: [0, 0], size: [1, 1]}]}\n", "line 2", "numbers separated", "word.csv"},
  {"infinite", "terrain: {heightfields: [{file: infinite.csv, origin: [0, 0], size: [1, 1]}]}\n", "line 2", "finite heights", "infinite.csv"},
  {"one_row", "terrain: {heightfields: [{file: single.csv, origin: [0, 0], size: [1, 1]}]}\n", "", "at least 2 x 2", "single.csv"},
  {"range_for_text", "terrain: {heightfields: [{file: good.csv, origin: [0, 0], size: [1, 1], height_range: [0, 1]}]}\n",
   "terrain.heightfields[0].height_range", "no height range for a text heightfield"},
  {"png_without_range", "terrain: {heightfields: [{file: grey.png, origin: [0, 0], size: [1, 1]}]}\n",
   "terrain.heightfields[0].height_range", ""},
  {"empty_range", "terrain: {heightfields: [{file: grey.png, origin: [0, 0], size: [1, 1], height_range: [1, 1]}]}\n",
   "terrain.heightfields[0].height_range", "lo < hi"},
  {"colour_png", "terrain: {heightfields: [{file: rgb.png, origin: [0, 0], size: [1, 1], height_range: [0, 1]}]}\n", "",
   "greyscale PNG", "rgb.png"},
  {"not_a_png", "terrain: {heightfields: [{file: fake.png, origin: [0, 0], size: [1, 1], height_range: [0, 1]}]}\n", "",
   "PNG signature", "fake.png"},
  {"truncated_png", "terrain: {heightfields: [{file: truncated.png, origin: [0, 0], size: [1, 1], height_range: [0, 1]}]}\n",
   "", "a readable PNG heightfield", "truncated.png"},
  {"too_many_samples", "terrain: {heightfields: [{file: huge.png, origin: [0, 0], size: [1, 1], height_range: [0, 1]}]}\n",
   "", "at most 1000000 samples", "huge.png"},
  {"base_above", "terrain: {heightfields: [{file: good.csv, origin: [0, 0], size: [1, 1], base: 0.05}]}\n",
   "terrain.heightfields[0].base", "below the lowest sample"},
  {"zero_size", "terrain: {heightfields: [{file: good.csv, origin: [0, 0], size: [0, 1]}]}\n", "terrain.heightfields[0].size[0]", "> 0"},
  {"patch_inverted", "terrain: {planes: [{point: [0, 0, 0], incline: 0}], patches: [{min: [1, 0], max: [0, 1], mu: 0.1}]}\n",
   "terrain.patches[0].max", "at or beyond min"},
  {"patch_mu", "terrain: {planes: [{point: [0, 0, 0], incline: 0}], patches: [{min: [0, 0], max: [1, 1], mu: 0}]}\n",
   "terrain.patches[0].mu", "[0.001, 10]"},
  {"with_ground_height", "contact: {ground_height: 0.1}\nterrain: {planes: [{point: [0, 0, 0], incline: 0}]}\n", "terrain", "not both"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Terrain, BadTerrain, ::testing::ValuesIn(kRefused),
                         [](const ::testing::TestParamInfo<Refused>& info) { return std::string(info.param.name); });

// A corrupted terrain in a plan names its key.
TEST(TerrainReader, CorruptedPlanTerrainNamesTheKey) {
  const Scenario s = loadScenario(writeScenario("plan_source", "terrain: {boxes: [{centre: [0.5, 0, 0.05], size: [0.4, 1, 0.1]}]}\n"));
  const OptimizationOutcome o = optimizeScenario(s);
  std::string json = planToJson(*s.model, o.plan, {s.name, s.robotFile});
  const std::string from = "\"half_extents\":[0.2,0.5,0.05]";
  const std::size_t at = json.find(from);
  ASSERT_NE(at, std::string::npos) << json.substr(0, 2000);
  json.replace(at, from.size(), "\"half_extents\":[0.2,0.5]");
  const fs::path file = kDir / "corrupted_terrain.json";
  std::ofstream(file) << json;
  try {
    readPlanJson(file.string());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ground.boxes[0].half_extents") << e.what();
  }
}

}  // namespace
}  // namespace glissade
