// Atomic files: the temporary name, and the removal of temporaries that killed writers left behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "../support/TestFiles.h"
#include "bioloco/io/AtomicFile.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;

/** The PID of a process that has exited (a reaped child). */
pid_t deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

TEST(AtomicFile, WritesThroughATemporaryNamedAfterThePid) {
  const std::string dir = test::freshOutputDir("atomic_file");
  EXPECT_EQ(temporaryPathFor(dir + "/a.csv"), dir + "/a.csv.tmp." + std::to_string(getpid()));
  writeFileAtomically(dir + "/sub/a.csv", "x\n");
  EXPECT_EQ(test::readFile(dir + "/sub/a.csv"), "x\n");
  EXPECT_FALSE(fs::exists(temporaryPathFor(dir + "/sub/a.csv")));
}

TEST(AtomicFile, RemovesStaleTemporariesOfDeadProcessesOnly) {
  const std::string dir = test::freshOutputDir("atomic_file_stale");
  const std::string dead = std::to_string(deadPid()), mine = std::to_string(getpid());
  for (const std::string& name : {"summary.yaml.tmp." + dead, "timeseries.csv.tmp." + mine, std::string("notes.tmp.x12"),
                                  std::string("checkpoint.txt"), "a.tmp." + dead + ".bak", "sub/c.txt.tmp." + dead})
    writeFileAtomically(dir + "/" + name, "partial");
  fs::create_directories(dir + "/walk_frames.tmp." + dead);  // a staging folder of a killed vtp export
  std::ofstream(dir + "/walk_frames.tmp." + dead + "/frame_00000.vtp") << "partial";
  std::vector<std::string> removed = removeStaleTemporaryFiles(dir);
  std::sort(removed.begin(), removed.end());
  const std::vector<std::string> expected = {dir + "/summary.yaml.tmp." + dead, dir + "/walk_frames.tmp." + dead};
  EXPECT_EQ(removed, expected);
  EXPECT_FALSE(fs::exists(dir + "/summary.yaml.tmp." + dead));
  EXPECT_FALSE(fs::exists(dir + "/walk_frames.tmp." + dead));
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv.tmp." + mine));  // a live process's (this one's)
  EXPECT_TRUE(fs::exists(dir + "/notes.tmp.x12"));
  EXPECT_TRUE(fs::exists(dir + "/checkpoint.txt"));
  EXPECT_TRUE(fs::exists(dir + "/a.tmp." + dead + ".bak"));
  EXPECT_TRUE(fs::exists(dir + "/sub/c.txt.tmp." + dead));  // subfolders are not searched
  EXPECT_TRUE(removeStaleTemporaryFiles(dir + "/absent").empty());
}

}  // namespace
}  // namespace bioloco
