#include "glissade/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "glissade/io/input_error.hpp"

namespace glissade {

void writeFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  // Unique per process and thread: concurrent writers of one path never share a temporary file.
  const fs::path temporary = target.string() + ".tmp." + std::to_string(::getpid()) + "." +
                             std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  const auto fail = [&](const std::string& reason) {
    fs::remove(temporary, ec);
    throw std::runtime_error("cannot write '" + target.string() + "': " + reason);
  };
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail(errno != 0 ? std::strerror(errno) : "cannot create the file");
    out << content;
    out.flush();
    if (!out) {
      const int error = errno;
      out.close();
      fail(error != 0 ? std::strerror(error) : "the write failed");
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) fail(ec.message());  // the rename's reason, before the clean-up can overwrite it
}

std::string outputDirectoryProblem(const std::string& path) {
  if (path.empty()) return "an output directory (the path is empty)";
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    return "an output directory ('" + path + "' exists and is not a directory)";
  return "";
}

void writeOutputFile(const std::string& path, const std::string& content) {
  try {
    writeFileAtomically(path, content);
  } catch (const std::runtime_error& e) {
    throw InputError(path, "", std::string("a writable file path (") + e.what() + ")");
  }
}

}  // namespace glissade
