#include "glissade/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>
#include <unistd.h>

namespace glissade {

namespace fs = std::filesystem;

std::string hiddenSibling(const std::string& target, const std::string& tag) {
  const fs::path path(target);
  return (path.parent_path() / ("." + path.filename().string() + "." + tag + "." + std::to_string(::getpid()) + "." +
                                std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()))))
      .string();
}

void writeWholeFile(const std::string& path, const std::string& content, const std::string& shownPath) {
  const std::string& shown = shownPath.empty() ? path : shownPath;
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw WriteError("cannot write '" + shown + "': " + (errno != 0 ? std::strerror(errno) : "cannot create the file"));
  out << content;
  out.flush();
  const int error = errno;
  if (!out) throw WriteError("cannot write '" + shown + "': " + (error != 0 ? std::strerror(error) : "the write failed"));
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw WriteError("cannot create the directory '" + target.parent_path().string() + "': " + ec.message());
  }
  const std::string temporary = hiddenSibling(path, "new");
  try {
    writeWholeFile(temporary, content, path);
  } catch (const WriteError&) {
    fs::remove(temporary, ec);
    throw;
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    const std::string reason = ec.message();  // before the clean-up can overwrite it
    fs::remove(temporary, ec);
    throw WriteError("cannot write '" + path + "': " + reason);
  }
}

std::string outputDirectoryProblem(const std::string& path) {
  if (path.empty()) return "an output directory (the path is empty)";
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    return "an output directory ('" + path + "' exists and is not a directory)";
  return "";
}

}  // namespace glissade
