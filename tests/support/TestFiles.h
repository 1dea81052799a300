#pragma once
// File helpers shared by the tests: paths in the source tree, reading a file, a fresh output folder.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bioloco::test {

/** A path relative to the project's source folder. */
inline std::string sourcePath(const std::string& relative) { return std::string(BIOLOCO_SOURCE_DIR) + "/" + relative; }

/** The whole file as text ("" if it cannot be read). */
inline std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/** build/test_output/NAME, emptied and created. */
inline std::string freshOutputDir(const std::string& name) {
  const std::string d = std::string(BIOLOCO_BINARY_DIR) + "/test_output/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace bioloco::test
