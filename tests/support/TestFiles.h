#pragma once
// File helpers shared by the tests: paths in the source tree, reading and writing files, a fresh output folder,
// editing a CSV cell.
#include <gtest/gtest.h>

#include <cctype>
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

/** Writes `text` to DIR/NAME and returns that path. */
inline std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/** Replaces cell `column` (0-based) of line `line` (1-based; the header is line 1) of a CSV file. */
inline void setCell(const std::string& path, int line, std::size_t column, const std::string& value) {
  std::ifstream in(path);
  std::string text, l;
  for (int n = 1; std::getline(in, l); ++n) {
    if (n == line) {
      std::size_t start = 0;
      for (std::size_t c = 0; c < column; ++c) start = l.find(',', start) + 1;
      const std::size_t end = l.find(',', start);
      l.replace(start, end == std::string::npos ? std::string::npos : end - start, value);
    }
    text += l + "\n";
  }
  std::ofstream(path) << text;
}

/** build/test_output/NAME, emptied and created. */
inline std::string freshOutputDir(const std::string& name) {
  const std::string d = std::string(BIOLOCO_BINARY_DIR) + "/test_output/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/** build/test_output/NAME_FILTER, emptied and created, for a test suite's shared set-up (SetUpTestSuite): one folder
 *  per gtest filter, since CTest runs each test of a suite in its own process, in parallel, and one process's set-up
 *  would otherwise empty a folder another one is reading. */
inline std::string freshSuiteOutputDir(const std::string& name) {
  std::string filter = ::testing::GTEST_FLAG(filter);
  for (char& c : filter)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return freshOutputDir(name + "_" + filter.substr(0, 120));
}

}  // namespace bioloco::test
