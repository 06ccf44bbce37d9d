// Atomic output files: whole content or the old file, the real path and the system's reason on
// failure, no temporary file left behind, concurrent writers of one path never mixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("glissade_atomic_file_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheWholeContentAndNothingElse) {
  writeFileAtomically((dir_ / "sub" / "a.json").string(), "{\"a\": 1}\n");
  EXPECT_EQ(read(dir_ / "sub" / "a.json"), "{\"a\": 1}\n");
  writeFileAtomically((dir_ / "sub" / "a.json").string(), "2");
  EXPECT_EQ(read(dir_ / "sub" / "a.json"), "2");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "sub"), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, AFailedReplaceNamesTheTargetAndTheReason) {
  fs::create_directories(dir_ / "taken" / "inside");  // a non-empty directory where the file should go
  try {
    writeFileAtomically((dir_ / "taken").string(), "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot write '" + (dir_ / "taken").string() + "': "), std::string::npos) << what;
    EXPECT_EQ(what.find("Success"), std::string::npos) << what;  // the rename's reason, not the clean-up's
    EXPECT_EQ(what.find(".tmp."), std::string::npos) << what;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});  // no temporary file left
}

TEST_F(AtomicFile, AnUncreatableFileNamesItsPathAsBadOutput) {
  std::ofstream(dir_ / "plain") << "a file, not a directory";
  try {
    writeOutputFile((dir_ / "plain" / "plan.json").string(), "x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "plain" / "plan.json").string());
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, ConcurrentWritersOfOnePathNeverMix) {
  const fs::path target = dir_ / "shared.txt";
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k) writeFileAtomically(target.string(), std::string(10000, static_cast<char>('a' + t)));
    });
  for (std::thread& t : threads) t.join();
  const std::string content = read(target);
  ASSERT_EQ(content.size(), 10000u);
  EXPECT_EQ(content, std::string(10000, content[0]));
  EXPECT_EQ(entries(), std::vector<std::string>{"shared.txt"});
}

TEST_F(AtomicFile, OutputDirectoriesAreNonEmptyPathsOfDirectories) {
  std::ofstream(dir_ / "plain") << "x";
  EXPECT_NE(outputDirectoryProblem(""), "");
  EXPECT_NE(outputDirectoryProblem((dir_ / "plain").string()).find("exists and is not a directory"), std::string::npos);
  EXPECT_EQ(outputDirectoryProblem(dir_.string()), "");
  EXPECT_EQ(outputDirectoryProblem((dir_ / "new").string()), "");
}

}  // namespace
}  // namespace glissade
