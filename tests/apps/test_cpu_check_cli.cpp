// The start-up check of the CPU (model/cpu_features.hpp) on the built command: run under QEMU's
// user-mode emulator with a CPU model that lacks the build's vector instructions, it prints one
// line naming them and the portable build and exits with status 1 (not SIGILL); with a CPU model
// that has them it runs. Skipped where the build needs nothing beyond SSE2 or where qemu-x86_64
// (Debian's qemu-user, which scripts/install-deps.sh installs) is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string_view>

#include "command_runner.hpp"
#include "glissade/model/cpu_features.hpp"

namespace glissade {
namespace {

using testing::runCommand;

constexpr const char* kQemu = "/usr/bin/qemu-x86_64";

TEST(CpuCheck, TheCommandOnACpuWithoutTheBuildsInstructionsExitsWithAMessage) {
  if (requiredCpuFeatures().empty()) GTEST_SKIP() << "this build needs no CPU feature beyond SSE2";
  if (!std::filesystem::exists(kQemu)) GTEST_SKIP() << kQemu << " is not installed (Debian package qemu-user)";
  // Nehalem: SSE4.2, no AVX.
  const auto old = runCommand(kQemu, {"-cpu", "Nehalem", GLISSADE_CLI, "--help"});
  EXPECT_EQ(old.exitCode, 1) << old.output;
  EXPECT_NE(old.output.find("error: this glissade build uses CPU instructions this CPU does not have (avx"),
            std::string::npos)
      << old.output;
  EXPECT_NE(old.output.find("-DGLISSADE_PORTABLE=ON"), std::string::npos) << old.output;
  EXPECT_EQ(old.output.find("Usage"), std::string::npos) << "the command ran: " << old.output;

  // Haswell has AVX, AVX2 and FMA: enough unless the build needs more (-march=native on AVX-512).
  const auto r = requiredCpuFeatures();
  const bool haswellSuffices = std::all_of(r.begin(), r.end(), [](std::string_view f) {
    return f == "avx" || f == "avx2" || f == "fma";
  });
  if (!haswellSuffices) return;
  const auto modern = runCommand(kQemu, {"-cpu", "Haswell", GLISSADE_CLI, "--help"});
  EXPECT_EQ(modern.exitCode, 0) << modern.output;
  EXPECT_NE(modern.output.find("Usage"), std::string::npos) << modern.output;
}

}  // namespace
}  // namespace glissade
