// The default walker is not stiff (the reason it runs at > 20x real time with a fixed 1/1200 s step) and the
// literal GH2010 model is, with the stiff mode where docs/benchmarks.md says it is.
#include <gtest/gtest.h>

#include <algorithm>

#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/StiffnessAnalysis.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return std::string(BIOLOCO_SOURCE_DIR) + "/" + rel; }

/** Fastest mode at each instant of a walk. */
std::vector<StiffnessMode> fastestModes(const std::string& model, const std::string& controller,
                                        const std::vector<double>& times) {
  StiffnessAnalysisOptions o;
  o.num_modes = 1;
  std::vector<StiffnessMode> out;
  for (const auto& r : analyzeStiffnessAlongWalk(GaitSimulation(src(model), src(controller)), times, o))
    out.push_back(r.modes.at(0));
  return out;
}

TEST(Stiffness, StateNamesCoverEveryContinuousState) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  const SimTK::State s = sim.makeInitialState();
  const auto names = continuousStateNames(sim, s);
  ASSERT_EQ(static_cast<int>(names.size()), s.getNY());
  EXPECT_EQ(std::count(names.begin(), names.end(), "lce:VAS_r"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "a:SOL_l"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "u:foot_r.0"), 1);
  EXPECT_EQ(std::count_if(names.begin(), names.end(), [](const std::string& n) { return n.rfind("E:", 0) == 0; }), 16);
}

TEST(Stiffness, DefaultWalkerIsStableForTheDefaultFixedStep) {
  // Semi-explicit Euler is stable for real modes with h·|λ| < 2; the default step is 1/1200 s, so |λ| < 2400.
  // Measured: 820–1 540 1/s over the first 3 s (docs/benchmarks.md).
  const auto modes = fastestModes("models/gh2010_walker.yaml", "models/controllers/walk_1.25_default.yaml",
                                  {0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0});
  for (const auto& m : modes) EXPECT_LT(m.magnitude_per_s, 2.0 * 1200) << m.dominant[0].first;
}

TEST(Stiffness, LiteralGh2010ModelHasAStiffFootContactMode) {
  // GH2010's contact damping k·d/v_max (v_max = 0.03 m/s) on the light foot: 37 000–89 000 1/s.
  const auto modes = fastestModes("models/gh2010_walker_literal.yaml", "models/controllers/gh2010_walk_balance.yaml",
                                  {0.25, 0.5});
  for (const auto& m : modes) {
    EXPECT_GT(m.magnitude_per_s, 20000);
    EXPECT_EQ(m.dominant[0].first.rfind("u:foot_", 0), 0u) << m.dominant[0].first;
  }
}

}  // namespace
}  // namespace bioloco
