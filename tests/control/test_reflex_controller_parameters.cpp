// The controller file's one parameter table (control/ReflexControllerParameterTable.h) and what derives from it:
// the loader, the writer, the optimizer's parameter space and docs/controller_parameters.md.
//   ./build/tests/bioloco_tests --gtest_filter='ControllerParameter*'
#include "bioloco/control/ReflexControllerParameterTable.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "../support/TestFiles.h"
#include "bioloco/control/ControllerParameterDocs.h"
#include "bioloco/control/ReflexControllerParameterSpace.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

using test::readFile;
using test::sourcePath;
using Space = ReflexControllerParameterSpace;

const char* kShipped[] = {"models/controllers/gh2010_walk.yaml", "models/controllers/gh2010_walk_balance.yaml",
                          "models/controllers/walk_1.25_default.yaml", "models/controllers/walk_1.25_from_gh2010.yaml",
                          "models/controllers/walk_1.25_optimized.yaml"};

std::string errorOf(const std::string& text) {
  try {
    parseControllerSetup(text, "ctrl.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string gh2010Text() { return readFile(sourcePath("models/controllers/gh2010_walk.yaml")); }

TEST(ControllerParameterDocs, CommittedDocMatchesTheTable) {
  const std::string path = sourcePath("docs/controller_parameters.md");
  const std::string generated = controllerParametersMarkdown();
  if (std::getenv("BIOLOCO_DOCS_WRITE")) std::ofstream(path) << generated;
  EXPECT_TRUE(readFile(path) == generated)
      << "docs/controller_parameters.md differs from the parameter table (control/ReflexControllerParameterTable.cpp)."
         " Regenerate it with:\n  BIOLOCO_DOCS_WRITE=1 ./build/tests/bioloco_tests "
         "--gtest_filter='ControllerParameterDocs.*'";
}

TEST(ControllerParameterTable, EachKeyIsDeclaredOnceWithItsSourceAndRange) {
  std::set<std::string> keys;
  for (const auto& d : controllerParameterTable()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    EXPECT_NE(std::string(d.source), "") << d.key;
    EXPECT_NE(std::string(d.meaning), "") << d.key;
    const bool numeric = d.kind != ControllerValueKind::kChoice && d.kind != ControllerValueKind::kFlag;
    if (numeric) EXPECT_LT(d.min, d.max) << d.key;
    const std::string key = d.key;
    const bool deg = key.size() > 4 && key.substr(key.size() - 4) == "_deg";
    if (d.kind == ControllerValueKind::kAngle) EXPECT_TRUE(deg) << key << ": angle keys end in _deg";
    if (deg) EXPECT_TRUE(d.kind == ControllerValueKind::kAngle || d.kind == ControllerValueKind::kCoordinateValues)
        << key << ": a _deg key converts degrees to radians (or is the map of initial joint angles, in degrees)";
    EXPECT_NO_THROW(controllerFileSectionOf(d)) << d.key;
  }
  // The paper's 30 stance + 26 swing MTU parameters (Wang et al. 2012 §4.2–4.3, §5): stance 8 p + 18 scalars + 4 s,
  // swing 8 q + 18 scalars.
  int stance = 0, swing = 0;
  for (const auto& d : controllerParameterTable()) {
    const std::string k = d.key;
    const int n = d.kind == ControllerValueKind::kMuscleValues ? 0 : 1;
    if (k.rfind("stance.", 0) == 0) stance += n;
    if (k.rfind("swing.", 0) == 0) swing += n;
  }
  EXPECT_EQ(stance, 18);  // + p (8) + s (4) = 30
  EXPECT_EQ(swing, 18);   // + q (8) = 26
}

TEST(ControllerParameterTable, ParameterSpaceRangesAreTheLoadersRanges) {
  // One range per key: the optimizer's info() and the loader's check come from the same declaration.
  const ControllerSetup s = loadControllerSetup(sourcePath("models/controllers/gh2010_walk.yaml"));
  for (const auto& d : controllerParameterTable()) {
    if (d.kind != ControllerValueKind::kNumber && d.kind != ControllerValueKind::kAngle) continue;
    const ControllerParameterInfo info = Space::info(s, d.key);
    EXPECT_EQ(info.min, d.min) << d.key;
    EXPECT_EQ(info.max, d.max) << d.key;
  }
  EXPECT_EQ(Space::info(s, "stance.p.SOL").max, 1.0);
  EXPECT_EQ(Space::info(s, "initial_state.joints_deg.hip_r").min, -360.0);
  // Out of the range the space reports: the loader rejects it, naming the key and the range.
  std::string text = gh2010Text();
  text.replace(text.find("G_SOL: 1.2"), 10, "G_SOL: 100.5");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("ctrl.yaml:24:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'stance.G_SOL'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 100]"), std::string::npos) << e;
}

TEST(ControllerParameterTable, ShippedControllersLoadAndRoundTripThroughTheWriter) {
  for (const char* file : kShipped) {
    const ControllerSetup a = loadControllerSetup(sourcePath(file));
    const std::string written = writeControllerYaml(a);
    const ControllerSetup b = parseControllerSetup(written, "written.yaml");
    const auto names = Space::parameters(a);
    ASSERT_EQ(names.size(), Space::parameters(b).size()) << file;
    for (const auto& p : names) EXPECT_EQ(Space::get(a, p.name), Space::get(b, p.name)) << file << " " << p.name;
    EXPECT_EQ(a.parameters.trunk_HFL.target_rad, b.parameters.trunk_HFL.target_rad);
    EXPECT_EQ(a.parameters.theta_k_off_rad, b.parameters.theta_k_off_rad);
    EXPECT_TRUE(a.parameters.p == b.parameters.p && a.parameters.q == b.parameters.q && a.parameters.s == b.parameters.s);
    EXPECT_EQ(a.parameters.hip_target_global, b.parameters.hip_target_global);
    EXPECT_EQ(a.parameters.sp_replaces, b.parameters.sp_replaces);
    EXPECT_EQ(a.initial_state.joints_deg, b.initial_state.joints_deg);
    // Writing again gives the same text (a fixed point), and the per-muscle maps keep the file's order.
    EXPECT_EQ(writeControllerYaml(b), written) << file;
    EXPECT_EQ(b.parameters.p.entries()[0].muscle, "SOL");
    // The optimizer wrote the walk_1.25 files: below their provenance, the text is the writer's, byte for byte.
    const std::string original = readFile(sourcePath(file));
    if (std::string(file).find("walk_1.25") != std::string::npos) {
      const std::string tail = "\nsample_rate_Hz:";
      ASSERT_NE(original.find(tail), std::string::npos);
      EXPECT_EQ(original.substr(original.find(tail)), written.substr(written.find(tail))) << file;
    }
  }
}

TEST(ControllerParameterTable, OptionalKeysTakeTheTablesDefaults) {
  std::string text = gh2010Text();
  for (const char* line : {"sample_rate_Hz: 2400", "  hip_target_frame: local", "options:", "  sp_replaces: true"}) {
    const auto at = text.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    text.erase(at, text.find('\n', at) - at);
  }
  const ControllerSetup s = parseControllerSetup(text, "ctrl.yaml");
  EXPECT_EQ(s.parameters.sample_rate_Hz, 2400);
  EXPECT_FALSE(s.parameters.hip_target_global);
  EXPECT_TRUE(s.parameters.sp_replaces);
  // No initial_state block: the setup has none (the simulation then starts from the model's default pose).
  text.erase(text.find("initial_state:"));
  const ControllerSetup t = parseControllerSetup(text, "ctrl.yaml");
  EXPECT_TRUE(t.initial_state.joints_deg.empty());
}

TEST(ControllerParameterTable, BadKeysAndValuesNameFileLineColumnAndKey) {
  std::string text = gh2010Text();
  text.replace(text.find("  G_SOL_TA: 0.4"), 14, "  G_SOLTA: 0.4");
  std::string e = errorOf(text);
  EXPECT_NE(e.find("ctrl.yaml:27:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'stance.G_SOLTA': unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("G_SOL_TA"), std::string::npos) << e;  // did you mean
  text = gh2010Text();
  text.replace(text.find("  G_GAS: 1.1\n"), 13, "");
  e = errorOf(text);
  EXPECT_NE(e.find("key 'stance': missing required key 'G_GAS'"), std::string::npos) << e;
  text = gh2010Text();
  text.replace(text.find("hip_target_frame: local"), 23, "hip_target_frame: thigh");
  e = errorOf(text);
  EXPECT_NE(e.find("key 'balance.hip_target_frame': unknown value 'thigh'"), std::string::npos) << e;
  text = gh2010Text();
  const std::string ham = "HAM: {K_per_rad: 1.91, D_s_per_rad: 0.2, target_deg: 6}";
  text.replace(text.find(ham), ham.size(), "HAM: {K_per_rad: 1.91, D_s_per_rad: 0.2}");
  e = errorOf(text);
  EXPECT_NE(e.find("key 'stance.trunk_pd.HAM': missing required key 'target_deg'"), std::string::npos) << e;
  text = gh2010Text();
  text.replace(text.find("VAS: 0.08"), 9, "VAS: 1.08");
  e = errorOf(text);
  EXPECT_NE(e.find("ctrl.yaml:23:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'stance.p.VAS'"), std::string::npos) << e;
  text = gh2010Text();
  text.replace(text.find("format: bioloco-controller/1"), 28, "format: bioloco-controller/2");
  EXPECT_NE(errorOf(text).find("unsupported format"), std::string::npos) << errorOf(text);
}

}  // namespace
}  // namespace bioloco
