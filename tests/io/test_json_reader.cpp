// The JSON reader of the boundary: nesting is bounded before parsing, and every failure is an
// InputError naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.hpp"
#include "glissade/io/json_reader.hpp"
#include "glissade/io/plan_io.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;

std::string nested(int depth, const std::string& inner = "1") { return std::string(depth, '[') + inner + std::string(depth, ']'); }

void expectRefused(const std::string& text, const std::string& expected) {
  try {
    parseJson("in.json", text);
    FAIL() << "accepted: " << text.substr(0, 80);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "in.json");
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(JsonReader, NestingUpToTheLimitParses) {
  nlohmann::json j = parseJson("in.json", nested(kMaxJsonDepth));
  for (int d = 0; d < kMaxJsonDepth; ++d) j = j.at(0);
  EXPECT_EQ(j, 1);
  EXPECT_EQ(parseJson("in.json", R"({"a": {"b": [1, 2, {"c": null}]}})")["a"]["b"][2]["c"], nullptr);
}

TEST(JsonReader, DeeperNestingIsRefusedWithItsLine) {
  expectRefused(nested(kMaxJsonDepth + 1), "nested at most 64 deep (deeper at line 1)");
  expectRefused(nested(100000), "nested at most 64");
  expectRefused("{\"a\":\n" + nested(200, "{}"), "deeper at line 2");
}

TEST(JsonReader, BracketsInStringsDoNotCount) {
  const std::string brackets(1000, '[');
  EXPECT_EQ(parseJson("in.json", "{\"s\": \"" + brackets + "\"}")["s"], brackets);
  EXPECT_EQ(parseJson("in.json", R"(["a\"[[[", "\\"])")[1], "\\");  // escaped quote and backslash
}

TEST(JsonReader, InvalidJsonAndUnreadableFilesNameTheFile) {
  expectRefused("{\"a\": ", "valid JSON");
  expectRefused("[1, 2", "valid JSON");
  try {
    readJsonFile("no/such/file.json", "plan file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "no/such/file.json");
    EXPECT_NE(std::string(e.what()).find("a readable plan file"), std::string::npos) << e.what();
  }
}

TEST(JsonReader, NumbersPastTheLargestDoubleAreRefusedWithTheirLine) {
  expectRefused("[1,\n2,\n-1e400]", "valid JSON with finite numbers");
  expectRefused("[1,\n2,\n-1e400]", "line 3");
  expectRefused("{\"a\": \"1e999 in a string\",\n \"b\": 1e999}", "line 2");
  EXPECT_EQ(parseJson("in.json", "[\"1e400\", 1e300]")[1], 1e300);
}

TEST(JsonReader, ADeeplyNestedPlanFileIsBadInput) {
  const fs::path file = fs::temp_directory_path() / "glissade_json_reader_test_plan.json";
  std::ofstream(file) << "{\"format\": \"glissade-plan-2\", \"q\": " << nested(100000) << "}";
  try {
    readPlanJson(file.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find("nested at most"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glissade
