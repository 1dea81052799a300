// One writer per output folder: a second simulate into a locked folder fails at once; a stale lock is taken over.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../support/TestFiles.h"
#include "bioloco/io/FolderLock.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

int runCli(const std::string& args) {
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(FolderLock, ASecondWriterIsRefusedAndTheLockIsReleased) {
  const std::string dir = test::freshOutputDir("lock") + "/out";
  {
    const FolderLock held(dir, "test");
    EXPECT_TRUE(std::filesystem::exists(dir + "/.bioloco.lock"));
    EXPECT_THROW(FolderLock(dir, "second"), InputError);
    // Another process (bioloco simulate) into the same folder: bad input, nothing written.
    EXPECT_EQ(runCli("simulate " + test::sourcePath("models/gh2010_walker.yaml") + " --controller " +
                     test::sourcePath("models/controllers/walk_1.25_default.yaml") + " --duration 0.1 --out " + dir),
              2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/summary.yaml"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/.bioloco.lock"));  // released
  EXPECT_NO_THROW(FolderLock(dir, "third"));
}

TEST(FolderLock, AStaleLockOfADeadProcessIsTakenOver) {
  const std::string dir = test::freshOutputDir("lock_stale");
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  // pid 2^22 + 1 is above Linux's default pid_max: no such process.
  std::ofstream(dir + "/.bioloco.lock") << "4194305 " << host << " bioloco simulate\n";
  EXPECT_NO_THROW(FolderLock(dir, "new"));
  std::ofstream(dir + "/.bioloco.lock") << "garbage";  // half-written by a killed process
  EXPECT_NO_THROW(FolderLock(dir, "new"));
}

}  // namespace
}  // namespace bioloco
