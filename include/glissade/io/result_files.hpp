#pragma once
// The files of one result directory (plan.json, summary.json, report.html, ...), held in memory
// and committed together: every file of a command's run replaces the old one, or none does.
//
// commitResultFiles(files, replaced):
//   1. creates the directory (and its parents) if missing;
//   2. writes every file to a hidden temporary file beside its target (".NAME.new.PID.THREAD");
//   3. keeps each existing target (and each existing file named in `replaced` that this run does
//      not write: a stale output of an earlier run) as a hidden hard link (".NAME.old.PID.THREAD",
//      a copy where the file system has no hard links), then renames the temporary files over
//      the targets and removes the stale files;
//   4. removes the kept old files.
// A failure in 1–3 undoes what was done (the old files are renamed back, new targets that had no
// predecessor are removed, temporaries deleted) and throws WriteError naming the path that failed
// and the operating system's reason: the directory then holds exactly its previous files. Each
// rename is atomic, so a reader never sees a half-written file; a crash between the renames of
// step 3 can leave a mix, and the hidden ".old" files beside it.
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace glissade {

/// The files of a result directory that a new `glissade optimize` or `glissade mpc` run replaces
/// as a whole (report/report.hpp reads them back): a file of an earlier run that the new run does
/// not write is removed, so a directory never mixes two runs.
inline constexpr std::array<std::string_view, 6> kResultDirectoryFiles = {
    "plan.json", "summary.json", "report.html", "mpc.json", "trajectory.json", "tracking.json"};

class ResultFiles {
 public:
  explicit ResultFiles(std::string directory) : directory_(std::move(directory)) {}

  const std::string& directory() const { return directory_; }
  /// DIR/name, as messages name it.
  std::string path(const std::string& name) const;

  /// Adds the file `name` (a plain file name: no directory part), or replaces its content.
  void set(const std::string& name, std::string content);
  /// The content of `name`, or nullptr when the set has no such file.
  const std::string* find(const std::string& name) const;
  const std::map<std::string, std::string>& files() const { return files_; }

 private:
  std::string directory_;
  std::map<std::string, std::string> files_;
};

/// Those of `names` that exist in `directory`, read into memory. InputError naming the file when
/// one exists but cannot be read (a directory, no permission).
ResultFiles readResultFiles(const std::string& directory, const std::vector<std::string>& names);

/// Commits `files` to their directory as described above; `replaced`: file names whose stale
/// versions are removed in the same commit. Throws WriteError (then nothing changed).
void commitResultFiles(const ResultFiles& files, const std::vector<std::string>& replaced = {});

/// Moves every entry (file or directory) of `staging` into `directory`, replacing entries of the
/// same names, as one change: each replaced entry is first renamed to a hidden name beside it;
/// a failure renames them back, removes what was moved in and throws WriteError naming the path
/// and the reason (then `directory` is as before). Removes `staging` and the replaced entries at
/// the end (also after a failure). `staging` must be on the file system of `directory` (a hidden
/// folder inside it: stagingDirectory).
void commitStagedEntries(const std::string& staging, const std::string& directory);

/// A new hidden folder inside `directory` (created with its parents) to stage a commit in.
/// WriteError when it cannot be created.
std::string stagingDirectory(const std::string& directory);

/// kResultDirectoryFiles as a list for commitResultFiles.
std::vector<std::string> resultDirectoryFiles();

}  // namespace glissade
