// The one text hash (io/TextHash.h): pinned values, so that the optimizer's fingerprints in checkpoints already on
// disk stay valid.
#include <gtest/gtest.h>

#include <fstream>

#include "../support/TestFiles.h"
#include "bioloco/io/TextHash.h"

namespace bioloco {
namespace {

TEST(TextHash, PinnedValuesAndFiles) {
  EXPECT_EQ(textHash(""), "14650fb0739d0383");  // the start value (see the header)
  EXPECT_EQ(textHash("bioloco"), "36e1c4e061feaf50");
  EXPECT_EQ(textHash64("bioloco"), 0x36e1c4e061feaf50ull);
  EXPECT_NE(textHash("bioloco\n"), textHash("bioloco"));
  const std::string path = test::freshOutputDir("text_hash") + "/f.txt";
  std::ofstream(path) << "bioloco";
  EXPECT_EQ(fileHash(path), textHash("bioloco"));
  EXPECT_EQ(fileHash(path + ".absent"), "missing");
}

}  // namespace
}  // namespace bioloco
