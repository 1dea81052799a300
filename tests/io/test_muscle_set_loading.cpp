// Loading muscle-set YAML files: the shipped file, and clear errors (file, line, column, key) for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "bioloco/io/InputError.h"
#include "bioloco/muscle/MuscleSet.h"

namespace bioloco {
namespace {

std::string shippedText() {
  std::ifstream f(std::string(BIOLOCO_SOURCE_DIR) + "/models/muscles/gh2010.yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string errorOf(const std::string& text) {
  try {
    parseMuscleSet(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

TEST(MuscleSetLoading, ShippedGh2010SetHasEightMusclesWithGh2010Values) {
  const MuscleSet set = loadMuscleSet(std::string(BIOLOCO_SOURCE_DIR) + "/models/muscles/gh2010.yaml");
  ASSERT_EQ(set.muscles.size(), 8u);
  for (const char* n : {"GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"}) EXPECT_NE(set.find(n), nullptr) << n;
  const auto& sol = set.get("SOL");
  EXPECT_EQ(sol.max_isometric_force_N, 4000);
  EXPECT_EQ(sol.optimal_fiber_length_m, 0.04);
  EXPECT_EQ(sol.tendon_slack_length_m, 0.26);
  EXPECT_EQ(sol.max_contraction_velocity_lopt_per_s, 6);
  EXPECT_NEAR(sol.joints[0].phi_max_rad, 110 * M_PI / 180, 1e-12);
  EXPECT_EQ(set.get("GAS").joints.size(), 2u);
  EXPECT_EQ(set.curves.fl_exponent, 3);
  EXPECT_TRUE(set.curves.pe_scaled_by_fv);
  EXPECT_EQ(set.get("VAS").activation_time_constant_s, 0.01);
  EXPECT_THROW(set.get("BFSH"), InputError);
}

TEST(MuscleSetLoading, SyntaxErrorNamesFileLineAndColumn) {
  const std::string text = replaceOnce(shippedText(), "  fl_width: 0.56", "  fl_width: [0.56");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_TRUE(std::regex_search(e, std::regex("bad\\.yaml:[0-9]+:[0-9]+:"))) << e;
}

TEST(MuscleSetLoading, UnknownKeyIsNamedWithLineAndSuggestion) {
  const std::string text = replaceOnce(shippedText(), "    max_isometric_force_N: 4000", "    max_isometric_force: 4000");
  const std::string e = errorOf(text);
  const int line = lineOf(text, "    max_isometric_force: 4000");
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(line) + ":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("muscles.SOL.max_isometric_force"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'max_isometric_force_N'"), std::string::npos) << e;
}

TEST(MuscleSetLoading, WrongTypeAndRangeAreNamed) {
  std::string e = errorOf(replaceOnce(shippedText(), "    optimal_fiber_length_m: 0.04", "    optimal_fiber_length_m: short"));
  EXPECT_NE(e.find("muscles.SOL.optimal_fiber_length_m"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got 'short'"), std::string::npos) << e;
  e = errorOf(replaceOnce(shippedText(), "    optimal_fiber_length_m: 0.04", "    optimal_fiber_length_m: -0.04"));
  EXPECT_NE(e.find("outside the allowed range"), std::string::npos) << e;
  e = errorOf(replaceOnce(shippedText(), "    optimal_fiber_length_m: 0.04", "    optimal_fiber_length_m: .nan"));
  EXPECT_NE(e.find("muscles.SOL.optimal_fiber_length_m"), std::string::npos) << e;
  e = errorOf(replaceOnce(shippedText(), "action: plantarflexion, moment_arm_m: 0.05, phi_max_deg: 110", "action: plantar, moment_arm_m: 0.05, phi_max_deg: 110"));
  EXPECT_NE(e.find("muscles.SOL.joints[0].action"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown value 'plantar'"), std::string::npos) << e;
  e = errorOf(replaceOnce(shippedText(), "  pe_scaled_by_fv: true", "  pe_scaled_by_fv: maybe"));
  EXPECT_NE(e.find("options.pe_scaled_by_fv"), std::string::npos) << e;
}

TEST(MuscleSetLoading, MissingKeyIsNamed) {
  const std::string text = replaceOnce(shippedText(), "    tendon_slack_length_m: 0.26\n", "");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("key 'muscles.SOL': missing required key 'tendon_slack_length_m'"), std::string::npos) << e;
  EXPECT_TRUE(std::regex_search(e, std::regex("bad\\.yaml:[0-9]+:[0-9]+:"))) << e;
}

TEST(MuscleSetLoading, OptionsSwitchCurves) {
  std::string text = replaceOnce(shippedText(), "  fl_exponent: 3 ", "  fl_exponent: 4 ");
  text = replaceOnce(text, "  pe_scaled_by_fv: true", "  pe_scaled_by_fv: false");
  text = replaceOnce(text, "  tendon_curve: gh2010_quadratic", "  tendon_curve: thelen2003_exponential");
  text = replaceOnce(text, "  model: paper ", "  model: opensim_bhargava2004 ");
  const MuscleSet set = parseMuscleSet(text, "options.yaml");
  EXPECT_EQ(set.curves.fl_exponent, 4);
  EXPECT_FALSE(set.curves.pe_scaled_by_fv);
  EXPECT_EQ(set.curves.tendon_curve, TendonCurve::Thelen2003Exponential);
  EXPECT_TRUE(set.metabolics.maintenance_uses_excitation);
  EXPECT_EQ(set.metabolics.basal_rate_W_per_kg, 1.2);
}

TEST(MuscleSetLoading, MissingFileIsAnInputError) {
  try {
    loadMuscleSet("/nonexistent/muscles.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/muscles.yaml: cannot open file"), std::string::npos);
  }
}

}  // namespace
}  // namespace bioloco
