// One run owns its output folder. Before a run starts, FolderLock and OwnedFolder make sure
// that nothing in DIR can pass for this run's output unless this run wrote it:
//
//   FolderLock     an exclusive flock(2) on DIR/.monopod.lock for the life of the process
//                  (released by the kernel when it ends, however it ends); a second run or
//                  sweep into a locked folder is refused (std::invalid_argument: exit 2).
//   OwnedFolder    the lock, a write probe (a name unique to the process); then (claim(),
//                  once every folder of the command has been checked) the files an
//                  earlier run wrote there removed: those DIR/manifest.json lists; for a run
//                  that was stopped before it wrote its manifest ("complete": false), every
//                  file changed since it started; for a folder from before manifests (a
//                  summary.json without a manifest.json), the earlier files moved into
//                  DIR/previous-run/; and every NAME.partial (a write that never finished).
//                  Then manifest.json is written ("complete": false) and, when the run is
//                  over, rewritten with the files the run wrote ("complete": true).
// Files in DIR that no run of monopod wrote are left alone: a manifest.json or summary.json
// counts as a run's only when it is the JSON object a run writes (naming its scenario); a
// folder with another manifest.json is refused.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace monopod::cli {

class FolderLock {
 public:
  // Creates DIR (as_given names it in messages) and takes its lock, or throws
  // std::invalid_argument naming the folder.
  FolderLock(const std::filesystem::path& dir, const std::string& as_given);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  ~FolderLock();

 private:
  int fd_ = -1;
};

class OwnedFolder {
 public:
  // Creates and locks DIR and checks that files can be written there and that a
  // manifest.json there is a run's (std::invalid_argument naming it otherwise); touches
  // nothing else.
  OwnedFolder(const std::filesystem::path& dir, const std::string& as_given, const std::string& scenario);
  // Just before the run: removes or moves aside what earlier runs wrote, and writes the
  // manifest that says a run is under way. Throws std::runtime_error when it cannot be
  // written.
  void claim();
  // Rewrites DIR/manifest.json with every file written since the constructor. Throws
  // std::runtime_error naming the file when it cannot be written.
  void write_manifest() const;
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string scenario_;
  FolderLock lock_;
  std::map<std::string, std::filesystem::file_time_type> before_;  // files there before the run
};

}  // namespace monopod::cli
