#include "bioloco/io/FolderLock.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

/** True when the lock names a process that still runs on this host (or another host: then it cannot be checked
 *  and counts as live). */
bool holderAlive(const std::string& text) {
  std::istringstream in(text);
  long pid = 0;
  std::string host;
  in >> pid >> host;
  if (pid <= 0) return false;  // unreadable: a lock half-written by a killed process
  if (host != hostName()) return true;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir, const std::string& what) {
  std::filesystem::create_directories(dir);
  path_ = (std::filesystem::path(dir) / ".bioloco.lock").string();
  const std::string mine = std::to_string(getpid()) + " " + hostName() + " " + what + "\n";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const ssize_t n = write(fd, mine.data(), mine.size());
      close(fd);
      if (n != static_cast<ssize_t>(mine.size())) throw std::runtime_error(path_ + ": cannot write the lock file");
      return;
    }
    if (errno != EEXIST) throw std::runtime_error(path_ + ": cannot create the lock file: " + std::strerror(errno));
    std::ifstream in(path_);
    std::stringstream held;
    held << in.rdbuf();
    if (holderAlive(held.str())) {
      std::string who = held.str();
      while (!who.empty() && who.back() == '\n') who.pop_back();
      throw InputError(dir + ": another process writes this folder (pid host command: " + who +
                       "); wait for it, or use another --out (lock file " + path_ + ")");
    }
    std::fprintf(stderr, "[lock] %s: removing a stale lock (%s)\n", path_.c_str(), held.str().c_str());
    std::filesystem::remove(path_);
  }
  throw std::runtime_error(path_ + ": could not take the lock");
}

FolderLock::~FolderLock() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace bioloco
