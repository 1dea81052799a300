// Layers only look down: every #include "bioloco/X/..." in plugin/bioloco/ and tools/ names a folder that the
// including file's folder may include, as docs/architecture.md's layer table says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/TestFiles.h"

namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t`"), b = s.find_last_not_of(" \t`");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/** folder → folders it may include, from the "| folder | level | owns | may include |" table. */
std::map<std::string, std::set<std::string>> layerTable() {
  std::map<std::string, std::set<std::string>> out;
  std::istringstream in(bioloco::test::readFile(bioloco::test::sourcePath("docs/architecture.md")));
  bool inTable = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| folder | level |", 0) == 0) { inTable = true; continue; }
    if (!inTable) continue;
    if (line.empty() || line[0] != '|') break;
    if (line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(trim(c));
    if (cells.size() < 4) continue;
    std::set<std::string> allowed = {cells[0]};
    std::stringstream deps(cells[3]);
    for (std::string d; std::getline(deps, d, ',');)
      if (!trim(d).empty()) allowed.insert(trim(d));
    out[cells[0]] = allowed;
  }
  return out;
}

TEST(Layering, TheArchitectureTableListsEveryLibraryFolder) {
  const auto table = layerTable();
  ASSERT_FALSE(table.empty()) << "no layer table in docs/architecture.md";
  for (const auto& e : fs::directory_iterator(bioloco::test::sourcePath("plugin/bioloco")))
    if (e.is_directory()) EXPECT_TRUE(table.count(e.path().filename().string())) << e.path();
  EXPECT_TRUE(table.count("tools"));
}

TEST(Layering, NoFileIncludesAFolderAboveItsOwn) {
  const auto table = layerTable();
  ASSERT_TRUE(table.count("tools"));
  const std::regex include(R"re(#include\s+"bioloco/([a-z_]+)/)re");
  int files = 0, includes = 0;
  auto check = [&](const fs::path& root, const std::string& fixedFolder) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      const std::string folder =
          fixedFolder.empty() ? fs::relative(e.path(), root).begin()->string() : fixedFolder;
      ASSERT_TRUE(table.count(folder)) << "folder '" << folder << "' is not in docs/architecture.md";
      ++files;
      std::ifstream f(e.path());
      int lineNo = 0;
      for (std::string line; std::getline(f, line);) {
        ++lineNo;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        ++includes;
        EXPECT_TRUE(table.at(folder).count(m[1].str()))
            << e.path().string() << ":" << lineNo << ": " << folder << "/ includes " << m[1].str()
            << "/, which docs/architecture.md does not allow";
      }
    }
  };
  check(bioloco::test::sourcePath("plugin/bioloco"), "");
  check(bioloco::test::sourcePath("tools"), "tools");
  EXPECT_GT(files, 100);
  EXPECT_GT(includes, 200);
}

}  // namespace
