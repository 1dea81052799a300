// A run that goes non-finite stops as unstable and says which state went non-finite first (NonFiniteState,
// NonFiniteDiagnosis, GaitSimulation::run).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "../support/TestFiles.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/NonFiniteDiagnosis.h"
#include "bioloco/simulation/NonFiniteState.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return test::sourcePath(rel); }
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(NonFiniteState, FindsAndNamesTheFirstNonFiniteEntry) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  SimTK::State s = sim.makeInitialState();
  const StateEntryNames names(sim.model(), s);
  EXPECT_TRUE(isFiniteState(s));
  EXPECT_FALSE(findFirstNonFiniteState(names, s));
  const auto& sol = sim.model().getMuscle("GAS_l"), &ta = sim.model().getMuscle("TA_l");
  sol.setNormalizedFiberLength(s, kNaN);
  ta.setActivation(s, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(isFiniteState(s));
  const auto e = findFirstNonFiniteState(names, s);
  ASSERT_TRUE(e);
  // z order: the MTU with the lower channel comes first.
  const bool taFirst = sim.model().getMuscleChannel("TA_l") < sim.model().getMuscleChannel("GAS_l");
  EXPECT_EQ(e->vector, "z");
  EXPECT_EQ(e->count, 2);
  EXPECT_EQ(e->size, s.getNY());
  EXPECT_EQ(e->index, taFirst ? ta.getFirstZIndexInState(s) : sol.getFirstZIndexInState(s) + 1);
  EXPECT_EQ(e->element, taFirst ? names.z(ta.getFirstZIndexInState(s)) : names.z(sol.getFirstZIndexInState(s) + 1));
  EXPECT_TRUE(contains(e->describe(), "2 of " + std::to_string(s.getNY()) + " state entries non-finite; also MTU "))
      << e->describe();
  // q comes before u and z.
  sim.model().getCoordinate("hip_r").setAngle(sim.model().getMatter(), s, kNaN);
  const auto q = findFirstNonFiniteState(names, s);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->vector, "q");
  EXPECT_EQ(q->element, "coordinate hip_r");
  EXPECT_TRUE(std::isnan(q->value));
}

TEST(NonFiniteState, FindsNonFiniteDerivatives) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  SimTK::State s = sim.makeInitialState();
  const StateEntryNames names(sim.model(), s);
  sim.model().getSystem().realize(s, SimTK::Stage::Acceleration);
  EXPECT_FALSE(findFirstNonFiniteDerivative(names, s));
  // A NaN muscle activation makes (at least) that muscle's own derivatives non-finite.
  sim.model().getMuscle("VAS_r").setActivation(s, kNaN);
  sim.model().getSystem().realize(s, SimTK::Stage::Acceleration);
  const auto d = findFirstNonFiniteDerivative(names, s);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->vector.substr(1), "dot");
  EXPECT_TRUE(contains(d->describe(), "state derivatives non-finite")) << d->describe();
}

TEST(NonFiniteDiagnosis, FallsBackOnTheRunsStateWhenTheReplayStaysFinite) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  SimulationOptions o;
  o.duration_s = 0.02;
  SimTK::State failed = sim.makeInitialState();
  // The replay of chunk 1 is finite, so the state handed in is searched.
  EXPECT_FALSE(diagnoseNonFiniteRun(sim, o, 1, 0.01, failed));
  sim.model().getMuscle("HAM_l").setActivation(failed, kNaN);
  const auto c = diagnoseNonFiniteRun(sim, o, 1, 0.01, failed);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->entry.element, "MTU HAM_l (channel " + std::to_string(sim.model().getMuscleChannel("HAM_l")) +
                                  "): activation");
  EXPECT_TRUE(contains(c->describe(), "HAM_l (channel")) << c->describe();
  EXPECT_TRUE(contains(c->describe(), "became non-finite at t = ")) << c->describe();
}

/** The literal GH2010 walker with a 10x softer contact damping: fixed-step semi-explicit Euler at 2400 Hz
 *  blows up within 0.2 s (as in test_gait_simulation.cpp's CLI test). */
std::string unstableModel(const std::string& dir) {
  std::string text = test::readFile(src("models/gh2010_walker_literal.yaml"));
  text.replace(text.find("set: muscles/gh2010.yaml"), 24, "set: " + src("models/muscles/gh2010.yaml"));
  text.replace(text.find("vertical_max_velocity_mps: 0.03"), 31, "vertical_max_velocity_mps: 0.3");
  std::ofstream(dir + "/model.yaml") << text;
  return dir + "/model.yaml";
}

TEST(NonFiniteRun, AnUnstableRunNamesTheStateThatWentNonFiniteFirst) {
  const std::string dir = test::freshOutputDir("non_finite_run");
  const GaitSimulation sim(unstableModel(dir), src("models/controllers/gh2010_walk.yaml"));
  SimulationOptions o;
  o.duration_s = 1;
  o.integrator = IntegratorKind::FixedSemiExplicitEuler;
  o.fixed_step_s = 1.0 / 2400;
  const SimulationSummary s = sim.run(o);
  EXPECT_EQ(s.status, "unstable");
  EXPECT_LT(s.simulated_time_s, 0.2);
  // Measured: "integrator failure at t = 0.126250 s: … Inertia matrix contains a NaN. …; first non-finite: soft
  // joint limit of ankle_r: integral of torque squared became non-finite at t = 0.126250 s (z[48] = inf; 2 of 72
  // state entries non-finite; also soft joint limit of ankle_l: integral of torque squared)".
  // (Debian's Simbody; an optimized NDEBUG Simbody has no NaN check in the step, and the run's own check at the
  // chunk's end says "non-finite state at t = 0.130000 s; first non-finite: …" with the same diagnosis.)
  EXPECT_TRUE(contains(s.reason, "integrator failure at t = ") || contains(s.reason, "non-finite state at t = "))
      << s.reason;
  EXPECT_TRUE(contains(s.reason, "; first non-finite: soft joint limit of ankle_")) << s.reason;
  EXPECT_TRUE(contains(s.reason, "became non-finite at t = 0.12")) << s.reason;
  EXPECT_FALSE(contains(s.reason, "stiff model?")) << s.reason;  // the named cause replaces the guess
  // The summary describes the last finite state.
  EXPECT_TRUE(std::isfinite(s.distance_m));
  EXPECT_EQ(firstNonFiniteValue(s), nullptr);
}

TEST(SimulationSummary, NamesItsFirstNonFiniteNumber) {
  SimulationSummary s;
  EXPECT_EQ(firstNonFiniteValue(s), nullptr);
  s.head_acceleration_squared_mean = std::numeric_limits<double>::infinity();
  s.distance_m = kNaN;
  EXPECT_STREQ(firstNonFiniteValue(s), "distance_m");
}

}  // namespace
}  // namespace bioloco
