#pragma once
/** @file
 * One writer per output folder: a lock file DIR/.bioloco.lock holding the writer's PID, host and command, created
 * exclusively (O_CREAT | O_EXCL). A second writer fails at once with an InputError naming the first; a lock left by
 * a process that no longer runs on this host is stale and taken over (with a note on stderr). Released (removed)
 * when the FolderLock is destroyed.
 */
#include <string>

namespace bioloco {

class FolderLock {
 public:
  /** Creates `dir` if needed and locks it for `what` (e.g. "bioloco simulate"); InputError when another live
   *  process holds the lock, std::runtime_error when the lock file cannot be created. */
  FolderLock(const std::string& dir, const std::string& what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace bioloco
