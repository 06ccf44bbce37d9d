// Atomic output files: whole content or the old file, the real path and the system's reason on
// failure, no temporary file left behind, concurrent writers of one path never mixed; a result
// directory's files committed together or not at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/result_files.hpp"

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
  } catch (const WriteError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot write '" + (dir_ / "taken").string() + "': "), std::string::npos) << what;
    EXPECT_EQ(what.find("Success"), std::string::npos) << what;  // the rename's reason, not the clean-up's
    EXPECT_EQ(what.find(".new."), std::string::npos) << what;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});  // no temporary file left
}

TEST_F(AtomicFile, AnUncreatableFileIsAWriteErrorNamingItsPathAndTheReason) {
  std::ofstream(dir_ / "plain") << "a file, not a directory";
  try {
    writeFileAtomically((dir_ / "plain" / "plan.json").string(), "x");
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + (dir_ / "plain").string() + "'"), std::string::npos) << e.what();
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

// The directory before and after a failed commit: every file name with its content.
std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string content = "<directory>";
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      content = s.str();
    }
    files.emplace_back(e.path().filename().string(), content);
  }
  std::sort(files.begin(), files.end());
  return files;
}

class ResultDirectory : public AtomicFile {
 protected:
  void SetUp() override {
    AtomicFile::SetUp();
    ResultFiles old(dir_.string());
    old.set("plan.json", "old plan");
    old.set("summary.json", "old summary");
    old.set("report.html", "old report");
    commitResultFiles(old);
    std::ofstream(dir_ / "notes.txt") << "the user's own file";
  }
};

TEST_F(ResultDirectory, ACommitReplacesEveryFileAndRemovesTheStaleOnes) {
  ResultFiles fresh(dir_.string());
  fresh.set("plan.json", "new plan");
  fresh.set("summary.json", "new summary");
  commitResultFiles(fresh, resultDirectoryFiles());  // this run writes no report: the old one goes
  using Files = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(snapshot(dir_), (Files{{"notes.txt", "the user's own file"}, {"plan.json", "new plan"}, {"summary.json", "new summary"}}));
}

TEST_F(ResultDirectory, ACommitThatFailsLeavesThePreviousFilesWhole) {
  const auto before = [&] {
    fs::create_directories(dir_ / "mpc.json" / "inside");  // a directory in the way of one file
    return snapshot(dir_);
  }();
  ResultFiles fresh(dir_.string());
  fresh.set("plan.json", "new plan");
  fresh.set("summary.json", "new summary");
  fresh.set("mpc.json", "new mpc");
  try {
    commitResultFiles(fresh, resultDirectoryFiles());
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + (dir_ / "mpc.json").string() + "'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(dir_), before);  // the old files, and no temporary or kept file left
}

TEST_F(ResultDirectory, AFileThatCannotBeWrittenLeavesThePreviousFilesWhole) {
  const auto before = snapshot(dir_);
  ResultFiles fresh(dir_.string());
  fresh.set("plan.json", "new plan");
  fresh.set(std::string(240, 'x') + ".json", "its temporary name is too long");
  try {
    commitResultFiles(fresh, resultDirectoryFiles());
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("File name too long"), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(dir_), before);
}

TEST_F(ResultDirectory, ADirectoryThatCannotBeCreatedIsAWriteError) {
  ResultFiles fresh((dir_ / "notes.txt" / "out").string());
  fresh.set("plan.json", "new plan");
  EXPECT_THROW(commitResultFiles(fresh), WriteError);
  EXPECT_EQ(snapshot(dir_).size(), 4u);
}

TEST_F(ResultDirectory, ReadsBackTheFilesThatExist) {
  const ResultFiles files = readResultFiles(dir_.string(), {"plan.json", "mpc.json", "summary.json"});
  ASSERT_NE(files.find("plan.json"), nullptr);
  EXPECT_EQ(*files.find("plan.json"), "old plan");
  EXPECT_EQ(*files.find("summary.json"), "old summary");
  EXPECT_EQ(files.find("mpc.json"), nullptr);
  EXPECT_EQ(files.path("plan.json"), (dir_ / "plan.json").string());
  fs::create_directories(dir_ / "trajectory.json");
  EXPECT_THROW(readResultFiles(dir_.string(), {"trajectory.json"}), InputError);
}

}  // namespace
}  // namespace glissade
