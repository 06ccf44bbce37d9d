#pragma once
// The CPU features a build needs, and the check that a CPU has them.
//
// The vector instructions of a build are chosen at configure time (CMakeLists.txt,
// docs/install.md): AVX2 and FMA by default on x86-64 where the compiler and the build machine
// have them, none beyond SSE2 with GLISSADE_PORTABLE, everything the build machine has with
// GLISSADE_NATIVE. Every program or shared library linked with the core runs checkCpuFeatures()
// at start-up, before the other static initializers (a constructor of priority 101, in a file
// compiled without AVX): on a CPU that lacks a feature the build needs it prints one line naming
// the missing features and how to build for that CPU, and exits with status 1, instead of dying
// of an illegal-instruction signal at the first vector instruction.
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace glissade {

/// The features this build's code was compiled for, by their names in the compilers'
/// __builtin_cpu_supports ("avx", "avx2", "fma", "avx512f"); empty for an SSE2 build.
std::span<const std::string_view> requiredCpuFeatures();

/// Whether the CPU running this program has `feature` (one of the names above; false otherwise).
bool cpuHasFeature(std::string_view feature);

/// The message for a CPU whose features `has` reports, when it lacks some of `required`; empty
/// when it has them all.
std::string missingCpuFeaturesMessage(std::span<const std::string_view> required,
                                      const std::function<bool(std::string_view)>& has);

}  // namespace glissade
