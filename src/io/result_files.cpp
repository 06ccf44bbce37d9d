#include "glissade/io/result_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"

namespace glissade {

namespace fs = std::filesystem;

std::string ResultFiles::path(const std::string& name) const { return (fs::path(directory_) / name).string(); }

void ResultFiles::set(const std::string& name, std::string content) { files_[name] = std::move(content); }

const std::string* ResultFiles::find(const std::string& name) const {
  const auto it = files_.find(name);
  return it == files_.end() ? nullptr : &it->second;
}

std::vector<std::string> resultDirectoryFiles() { return {kResultDirectoryFiles.begin(), kResultDirectoryFiles.end()}; }

ResultFiles readResultFiles(const std::string& directory, const std::vector<std::string>& names) {
  ResultFiles files(directory);
  for (const std::string& name : names) {
    const std::string path = files.path(name);
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) continue;
    if (!fs::is_regular_file(status)) throw InputError(path, "", "a file (this is not a regular file)");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(path, "", "a readable file");
    files.set(name, text.str());
  }
  return files;
}

namespace {

// One target of a commit and what was done to it so far (for the undo).
struct Replacement {
  std::string target, fresh, old;  // fresh: the new content's temporary ("" for a stale file)
  bool existed = false, kept = false, placed = false;
};

std::string reason(const std::error_code& ec) { return ec.message(); }

// Keeps the existing `target` as `old` (hard link, or a copy where links are not supported).
std::error_code keep(const std::string& target, const std::string& old) {
  std::error_code ec;
  fs::create_hard_link(target, old, ec);
  if (ec) {
    ec.clear();
    fs::copy_file(target, old, fs::copy_options::overwrite_existing, ec);
  }
  return ec;
}

// Undoes a failed commit: old files back in place, new targets without a predecessor removed,
// temporaries and kept copies deleted. Best effort: each step's error is ignored.
void undo(std::vector<Replacement>& steps) {
  std::error_code ignored;
  for (Replacement& r : steps) {
    if (r.kept && (r.placed || !fs::exists(r.target, ignored))) fs::rename(r.old, r.target, ignored);
    else if (r.placed && !r.existed) fs::remove(r.target, ignored);
    if (!r.fresh.empty()) fs::remove(r.fresh, ignored);
    if (r.kept) fs::remove(r.old, ignored);
  }
}

}  // namespace

void commitResultFiles(const ResultFiles& files, const std::vector<std::string>& replaced) {
  const fs::path dir(files.directory());
  std::error_code ec;
  if (!dir.empty()) {
    fs::create_directories(dir, ec);
    if (ec) throw WriteError("cannot create the directory '" + dir.string() + "': " + reason(ec));
  }
  std::vector<Replacement> steps;
  for (const auto& [name, content] : files.files()) steps.push_back({files.path(name), "", "", false, false, false});
  for (const std::string& name : replaced)
    if (!files.find(name)) steps.push_back({files.path(name), "", "", false, false, false});

  const auto fail = [&](const std::string& message) {
    undo(steps);
    throw WriteError(message);
  };
  // 2. Every new content in a temporary file first: nothing is replaced before all are written.
  std::size_t i = 0;
  for (const auto& [name, content] : files.files()) {
    Replacement& r = steps[i++];
    r.fresh = hiddenSibling(r.target, "new");
    try {
      writeWholeFile(r.fresh, content, r.target);
    } catch (const WriteError& e) {
      fail(e.what());
    }
  }
  // 3. Keep the old files, then replace (or, for stale files, remove) the targets.
  for (Replacement& r : steps) {
    const fs::file_status status = fs::symlink_status(r.target, ec);
    r.existed = fs::exists(status);
    if (!r.existed) continue;
    if (fs::is_directory(status)) fail("cannot write '" + r.target + "': a directory is in the way");
    r.old = hiddenSibling(r.target, "old");
    if (const std::error_code kept = keep(r.target, r.old)) fail("cannot replace '" + r.target + "': " + reason(kept));
    r.kept = true;
  }
  for (Replacement& r : steps) {
    if (!r.fresh.empty()) {
      fs::rename(r.fresh, r.target, ec);
      if (ec) fail("cannot write '" + r.target + "': " + reason(ec));
      r.fresh.clear();
      r.placed = true;
    } else if (r.existed) {
      fs::remove(r.target, ec);
      if (ec) fail("cannot remove the stale '" + r.target + "': " + reason(ec));
      r.placed = true;
    }
  }
  // 4. Done: the kept old files go.
  for (Replacement& r : steps)
    if (r.kept) fs::remove(r.old, ec);
}

std::string stagingDirectory(const std::string& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw WriteError("cannot create the directory '" + directory + "': " + reason(ec));
  const std::string staging = hiddenSibling((fs::path(directory) / "staging").string(), "run");
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec) throw WriteError("cannot create the directory '" + staging + "': " + reason(ec));
  return staging;
}

void commitStagedEntries(const std::string& staging, const std::string& directory) {
  struct Move {
    fs::path from, to, old;  // old: the replaced entry's hidden name ("" when there was none)
    bool moved = false;
  };
  std::vector<Move> moves;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging, ec))
    moves.push_back({entry.path(), fs::path(directory) / entry.path().filename(), {}, false});
  const auto cleanUp = [&] {
    std::error_code ignored;
    for (const Move& m : moves)
      if (!m.old.empty()) fs::remove_all(m.old, ignored);
    fs::remove_all(staging, ignored);
  };
  const auto fail = [&](const std::string& message) {
    std::error_code ignored;
    for (auto m = moves.rbegin(); m != moves.rend(); ++m) {
      if (m->moved) fs::rename(m->to, m->from, ignored);
      if (!m->old.empty()) fs::rename(m->old, m->to, ignored);
      m->old.clear();
    }
    cleanUp();
    throw WriteError(message);
  };
  if (ec) fail("cannot read the directory '" + staging + "': " + reason(ec));
  for (Move& m : moves) {
    if (fs::exists(fs::symlink_status(m.to, ec))) {
      const fs::path old = hiddenSibling(m.to.string(), "old");
      fs::rename(m.to, old, ec);
      if (ec) fail("cannot replace '" + m.to.string() + "': " + reason(ec));
      m.old = old;
    }
    fs::rename(m.from, m.to, ec);
    if (ec) fail("cannot write '" + m.to.string() + "': " + reason(ec));
    m.moved = true;
  }
  cleanUp();
}

}  // namespace glissade
