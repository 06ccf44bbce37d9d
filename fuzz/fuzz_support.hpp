#pragma once
// What the fuzz targets share. The readers take paths, so each target writes its input to a file in
// a directory of its own: fuzz-work-<target>-<pid> under the current directory (run_fuzzer.cmake
// runs the targets in the build tree), made fresh at the first input and removed at exit. Fixed
// files a reader needs next to the input (a robot, a plan) are copied there from the source tree,
// which is only read.
//
// Bad input must end in glissade::InputError; the targets catch that and nothing else, so any other
// exception, a crash, a sanitizer report, a leak or a timeout is a finding. With
// GLISSADE_FUZZ_VERBOSE=1 in the environment the InputError messages are printed (for looking at
// what a seed reaches).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include "glissade/io/input_error.hpp"

namespace glissade::fuzz {

namespace fs = std::filesystem;

/// The target's fresh work directory (made once per process, removed at exit).
inline const fs::path& workDirectory(const char* target) {
  // Never destroyed, so that the exit handler can still use it.
  static const fs::path* dir = [&] {
    const auto* d = new fs::path(fs::current_path() / ("fuzz-work-" + std::string(target) + "-" + std::to_string(getpid())));
    fs::remove_all(*d);
    fs::create_directories(*d);
    return d;
  }();
  static const int removeAtExit = std::atexit([] {
    std::error_code ec;
    fs::remove_all(*dir, ec);
  });
  (void)removeAtExit;
  return *dir;
}

/// Copies files of the source tree (paths relative to it) into `dir`, keeping their names.
inline void copyFromSource(const fs::path& dir, std::initializer_list<const char*> files) {
  for (const char* file : files) fs::copy_file(fs::path(GLISSADE_SOURCE_DIR) / file, dir / fs::path(file).filename());
}

/// Writes the fuzzer's bytes to `file`; a failure here is the harness's, so it aborts.
inline std::string writeInput(const fs::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file.string();
}

/// Runs `read`; an InputError is the expected outcome of bad input, anything else escapes.
template <class Read>
void expectInputErrorOnly(Read&& read) {
  static const bool verbose = std::getenv("GLISSADE_FUZZ_VERBOSE") != nullptr;
  try {
    read();
    if (verbose) std::fprintf(stderr, "accepted\n");
  } catch (const InputError& e) {
    if (verbose) std::fprintf(stderr, "InputError: %s\n", e.what());
  }
}

}  // namespace glissade::fuzz

namespace fz = glissade::fuzz;
