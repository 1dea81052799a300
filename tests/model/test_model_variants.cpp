// The experiment models of Wang et al. 2012 §6 (weak muscles, no activation dynamics) are the default walker with
// one line changed: a test keeps them from drifting apart, and checks that each line does what it says.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "../support/TestFiles.h"
#include "bioloco/io/InputError.h"
#include "bioloco/model/ModelDescription.h"

namespace bioloco {
namespace {

/** The file's lines from `format:` on (the header comment above it explains the variant). */
std::vector<std::string> body(const std::string& rel) {
  const std::string text = test::readFile(test::sourcePath(rel));
  std::istringstream in(text.substr(text.find("format: bioloco-model/1")));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/** Lines of `variant` that differ from the default walker's (the variant may add lines after `options:`). */
std::vector<std::string> changedLines(const std::string& variant) {
  const auto a = body("models/gh2010_walker.yaml"), b = body(variant);
  std::vector<std::string> changed;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] == b[j]) { ++i, ++j; continue; }
    changed.push_back(b[j]);
    if (j + 1 < b.size() && a[i] == b[j + 1]) ++j;  // an added line
    else ++i, ++j;                                   // a replaced line
  }
  for (; j < b.size(); ++j) changed.push_back(b[j]);
  return changed;
}

double f0(const ModelDescription& d, const std::string& type) {
  for (const auto& m : d.muscle_set.muscles)
    if (m.name == type) return m.max_isometric_force_N;
  ADD_FAILURE() << type;
  return 0;
}

TEST(ModelVariants, WeakModelsDifferFromTheDefaultOnlyInNameAndStrength) {
  const ModelDescription base = loadModelDescription(test::sourcePath("models/gh2010_walker.yaml"));
  struct V { const char* file; std::vector<std::pair<std::string, double>> factors; };
  for (const V& v : {V{"models/gh2010_walker_weak_gas_sol.yaml", {{"GAS", 0.25}, {"SOL", 0.25}}},
                     V{"models/gh2010_walker_weak_ham.yaml", {{"HAM", 0.25}}},
                     V{"models/gh2010_walker_weak_vas.yaml", {{"VAS", 0.1}}}}) {
    SCOPED_TRACE(v.file);
    const auto changed = changedLines(v.file);
    ASSERT_EQ(changed.size(), 2u);
    EXPECT_EQ(changed[0].rfind("name: gh2010_walker_weak_", 0), 0u) << changed[0];
    EXPECT_EQ(changed[1].rfind("  strength: {", 0), 0u) << changed[1];
    const ModelDescription d = loadModelDescription(test::sourcePath(v.file));
    for (const auto& m : base.muscle_set.muscles) {
      double factor = 1;
      for (const auto& [type, k] : v.factors)
        if (type == m.name) factor = k;
      EXPECT_EQ(f0(d, m.name), m.max_isometric_force_N * factor) << m.name;
    }
  }
}

TEST(ModelVariants, TheAblationModelOnlyTurnsActivationDynamicsOff) {
  const auto changed = changedLines("models/gh2010_walker_no_activation_dynamics.yaml");
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_NE(changed[1].find("activation_dynamics: false"), std::string::npos) << changed[1];
  EXPECT_NE(changed[1].find("fiber_damping: 0.1"), std::string::npos) << changed[1];
  const ModelDescription d = loadModelDescription(test::sourcePath("models/gh2010_walker_no_activation_dynamics.yaml"));
  EXPECT_FALSE(d.muscle_set.curves.activation_dynamics);
  EXPECT_TRUE(loadModelDescription(test::sourcePath("models/gh2010_walker.yaml")).muscle_set.curves.activation_dynamics);
}

TEST(ModelVariants, AStrengthForAnUnknownMuscleNamesTheKeyAndTheKnownOnes) {
  std::string text = test::readFile(test::sourcePath("models/gh2010_walker_weak_ham.yaml"));
  text.replace(text.find("{HAM: 0.25}"), 11, "{HAMS: 0.25}");
  try {
    parseModelDescription(text, "weak.yaml", test::sourcePath("models"));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("weak.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("muscles.strength.HAMS"), std::string::npos) << m;
    EXPECT_NE(m.find("HAM,"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bioloco
