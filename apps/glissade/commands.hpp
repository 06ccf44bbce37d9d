#pragma once
// Each glissade subcommand lives in its own file: `add<Name>(app)` declares the subcommand and
// its options on `app` and returns the function that runs it once parsed (returns the exit code:
// 0 success, 1 the work itself failed, 2 bad input).
#include <functional>

#include <CLI/CLI.hpp>

#include "glissade/io/atomic_file.hpp"

namespace glissade::cli {

using Runner = std::function<int()>;

struct Command {
  CLI::App* subcommand;
  Runner run;
};

/// The check of every --out DIR (io/atomic_file.hpp): not empty, absent or a directory.
inline CLI::Validator outputDirectory() {
  return CLI::Validator([](std::string& path) { return outputDirectoryProblem(path); }, "DIR");
}

}  // namespace glissade::cli
