// The shipped 2D controllers give the same summary numbers as the code they were optimized with (pinned at
// 195685c, before the pipeline became model-agnostic), and the 3D humanoid's as when they were added: every
// summary quantity within 1e-12 relative. A refactor
// that changes any of these changed the physics or the controller, not only the code's shape.
//
// Regenerate (only when a change of the numbers is intended and explained in the commit):
//   BIOLOCO_PIN_WRITE=1 ./build/tests/bioloco_tests --gtest_filter='PinnedResults.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../support/TestFiles.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

struct PinCase {
  const char* name;
  const char* model;
  const char* controller;
  IntegratorKind integrator;
  double duration_s;
};

const PinCase kCases[] = {
    {"walk_1.25_default", "models/gh2010_walker.yaml", "models/controllers/walk_1.25_default.yaml",
     IntegratorKind::FixedSemiExplicitEuler, 4.0},
    {"gh2010_walk_balance", "models/gh2010_walker_literal.yaml", "models/controllers/gh2010_walk_balance.yaml",
     IntegratorKind::SemiExplicitEuler2, 1.5},
    {"walk_1.25_from_gh2010", "models/gh2010_walker_literal.yaml", "models/controllers/walk_1.25_from_gh2010.yaml",
     IntegratorKind::SemiExplicitEuler2, 1.5},
    {"walk_1.25_optimized", "models/gh2010_walker_literal.yaml", "models/controllers/walk_1.25_optimized.yaml",
     IntegratorKind::SemiExplicitEuler2, 1.5},
    {"gh2010_walk_falls", "models/gh2010_walker_literal.yaml", "models/controllers/gh2010_walk.yaml",
     IntegratorKind::SemiExplicitEuler2, 2.0},
    // The 3D humanoid (pinned when added): quiet standing under PD servos, and the §4.4 walking attempt before it
    // falls (reflex legs, out-of-plane and arm servos, heading frame).
    {"humanoid3d_stand_pd", "models/humanoid3d.yaml", "models/controllers/humanoid3d_stand_pd.yaml",
     IntegratorKind::FixedSemiExplicitEuler, 1.0},
    {"humanoid3d_walk_1.25", "models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25.yaml",
     IntegratorKind::FixedSemiExplicitEuler, 1.5},
    {"humanoid3d_walk_1.25_stage4", "models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25_stage4.yaml",
     IntegratorKind::FixedSemiExplicitEuler, 1.5},
};

std::map<std::string, double> quantities(const SimulationSummary& s) {
  return {{"fell", s.fell ? 1.0 : 0.0},
          {"fall_time_s", s.fall_time_s},
          {"simulated_time_s", s.simulated_time_s},
          {"distance_m", s.distance_m},
          {"mean_speed_mps", s.mean_speed_mps},
          {"steps", double(s.steps)},
          {"stride_time_s", s.stride_time_s},
          {"metabolic_energy_J", s.metabolic_energy_J},
          {"basal_energy_J", s.basal_energy_J},
          {"cost_of_transport_J_per_kg_m", s.cost_of_transport_J_per_kg_m},
          {"mean_metabolic_rate_W", s.mean_metabolic_rate_W},
          {"limit_torque_squared_mean", s.limit_torque_squared_mean},
          {"trunk_lean_mean_rad", s.trunk_lean_mean_rad},
          {"trunk_lean_squared_mean_rad2", s.trunk_lean_squared_mean_rad2},
          {"head_acceleration_squared_mean", s.head_acceleration_squared_mean},
          {"muscle_torque_squared_mean", s.muscle_torque_squared_mean},
          {"activation_squared_mean", s.activation_squared_mean},
          {"integrator_steps", double(s.integrator_steps)},
          {"realizations", double(s.realizations)}};
}

const std::string kDataFile = "tests/simulation/data/pinned_summaries.txt";

std::map<std::string, double> readPinned() {
  std::map<std::string, double> out;
  std::istringstream in(test::readFile(test::sourcePath(kDataFile)));
  for (std::string key, value; in >> key >> value;) out[key] = std::strtod(value.c_str(), nullptr);
  return out;
}

TEST(PinnedResults, ShippedControllersGiveThePinnedSummaries) {
  const bool write = std::getenv("BIOLOCO_PIN_WRITE") != nullptr;
  const auto pinned = write ? std::map<std::string, double>{} : readPinned();
  if (!write) ASSERT_FALSE(pinned.empty()) << "no pinned values in " << kDataFile;
  std::ostringstream generated;
  for (const PinCase& c : kCases) {
    SCOPED_TRACE(c.name);
    const GaitSimulation sim(test::sourcePath(c.model), test::sourcePath(c.controller));
    SimulationOptions o;
    o.duration_s = c.duration_s;
    o.integrator = c.integrator;
    o.record_interval_s = 0;
    const SimulationSummary s = sim.run(o);
    for (const auto& [q, v] : quantities(s)) {
      const std::string key = std::string(c.name) + "." + q;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      generated << key << " " << buf << "\n";
      if (write) continue;
      ASSERT_TRUE(pinned.count(key)) << key;
      const double p = pinned.at(key);
      EXPECT_LE(std::abs(v - p), 1e-12 * std::max(1.0, std::abs(p))) << key << ": " << buf << " vs pinned " << p;
    }
  }
  if (write) std::ofstream(test::sourcePath(kDataFile)) << generated.str();
}

}  // namespace
}  // namespace bioloco
