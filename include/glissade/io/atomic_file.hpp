#pragma once
// Output files are written atomically: the content goes to a temporary file in the same
// directory, which is then renamed over the target, so a crash never leaves a half-written file.
// A command's several files are committed together by io/result_files.hpp.
#include <stdexcept>
#include <string>

namespace glissade {

/// A file could not be written: the message names the path that failed and the operating
/// system's reason. Not bad input: the CLI turns it into exit code 1 (the work failed).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically, creating missing parent directories. Throws
/// WriteError naming the path and the system's reason when the file cannot be written (the
/// temporary file is removed, a previous file at `path` is left as it was).
void writeFileAtomically(const std::string& path, const std::string& content);

/// Writes `content` to the file `path`, replacing it (not atomically: the building block of the
/// atomic writes). Throws WriteError naming `shownPath` (default `path`) and the system's reason.
void writeWholeFile(const std::string& path, const std::string& content, const std::string& shownPath = {});

/// A hidden file name beside `target`, unique per process and thread: "DIR/.NAME.TAG.PID.THREAD".
std::string hiddenSibling(const std::string& target, const std::string& tag);

/// Empty if `path` can be a command's output directory (not empty; absent or a directory);
/// otherwise what is expected, for the message naming the flag or argument (--out).
std::string outputDirectoryProblem(const std::string& path);

}  // namespace glissade
