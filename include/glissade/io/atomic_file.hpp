#pragma once
// Output files are written atomically: the content goes to a temporary file in the same
// directory, which is then renamed over the target, so a crash never leaves a half-written file.
#include <string>

namespace glissade {

/// Writes `content` to `path` atomically, creating missing parent directories. Throws
/// std::runtime_error naming the path and the system's reason when the file cannot be written
/// (the temporary file is removed).
void writeFileAtomically(const std::string& path, const std::string& content);

/// writeFileAtomically for a command's output file: throws InputError naming the path (bad --out).
void writeOutputFile(const std::string& path, const std::string& content);

/// Empty if `path` can be a command's output directory (not empty; absent or a directory);
/// otherwise what is expected, for the message naming the flag or argument (--out).
std::string outputDirectoryProblem(const std::string& path);

}  // namespace glissade
