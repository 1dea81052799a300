// The result record: today's column names (simulation/ResultColumns.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/ResultColumns.h"
#include "../support/TestFiles.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return test::sourcePath(rel); }

TEST(ResultColumns, NamedFunctionsGiveTodaysNames) {
  using G = GroundAxis;
  EXPECT_EQ(columns::time(), "time_s");
  EXPECT_EQ(columns::comPosition(G::X), "com_x_m");
  EXPECT_EQ(columns::comPosition(G::Y), "com_y_m");
  EXPECT_EQ(columns::comPosition(G::Z), "com_z_m");
  EXPECT_EQ(columns::comVelocity(G::X), "com_vx_mps");
  EXPECT_EQ(columns::trunkLean(), "trunk_lean_deg");
  EXPECT_EQ(columns::rootPosition(G::Z), "root_z_m");
  EXPECT_EQ(columns::coordinate("hip_r", true), "hip_r_deg");
  EXPECT_EQ(columns::coordinate("pelvis_tx", false), "pelvis_tx_m");
  EXPECT_EQ(columns::coordinateVelocity("hip_r", true), "hip_r_vel_deg_per_s");
  EXPECT_EQ(columns::coordinateVelocity("pelvis_tx", false), "pelvis_tx_vel_mps");
  EXPECT_EQ(columns::clinicalAngle(LegJoint::Hip, "_r"), "hip_flexion_r_deg");
  EXPECT_EQ(columns::clinicalAngle(LegJoint::Knee, "_l"), "knee_flexion_l_deg");
  EXPECT_EQ(columns::clinicalAngle(LegJoint::Ankle, "_r"), "ankle_dorsiflexion_r_deg");
  EXPECT_EQ(columns::muscleTorque(LegJoint::Knee, "_r"), "knee_r_muscle_torque_Nm");
  EXPECT_EQ(columns::limitTorque(LegJoint::Ankle, "_l"), "ankle_l_limit_torque_Nm");
  EXPECT_EQ(columns::grf("_r", G::X), "grf_r_x_N");
  EXPECT_EQ(columns::grf("_l", G::Y), "grf_l_y_N");
  EXPECT_EQ(columns::grf("_r", G::Z), "grf_r_z_N");
  EXPECT_EQ(columns::phase("_r"), "phase_r");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::Excitation), "SOL_r_u");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::Activation), "SOL_r_a");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::TendonForce), "SOL_r_F_N");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::NormalizedFiberLength), "SOL_r_lCE_norm");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::FiberVelocity), "SOL_r_vCE_mps");
  EXPECT_EQ(columns::muscle("SOL_r", MuscleQuantity::MetabolicRate), "SOL_r_metabolic_W");
  std::string mtu;
  EXPECT_TRUE(columns::parseMuscleColumn("GAS_l_a", MuscleQuantity::Activation, &mtu));
  EXPECT_EQ(mtu, "GAS_l");
  EXPECT_FALSE(columns::parseMuscleColumn("_a", MuscleQuantity::Activation, &mtu));
  EXPECT_FALSE(columns::parseMuscleColumn("GAS_l_u", MuscleQuantity::Activation, &mtu));
}

/** The walker's columns as GaitSimulation::timeSeriesColumns built them with string literals before the
 *  result record existed (the recipe copied from that code). */
std::vector<std::string> columnsBeforeTheRecord(const GaitSimulation& sim) {
  std::vector<std::string> c = {"time_s", "com_x_m", "com_y_m", "com_vx_mps", "trunk_lean_deg"};
  for (const auto& n : sim.model().getCoordinateNames()) {
    const bool rot = sim.model().isRotational(n);
    c.push_back(n + (rot ? "_deg" : "_m"));
    c.push_back(n + (rot ? "_vel_deg_per_s" : "_vel_mps"));
  }
  for (const auto& L : sim.model().getDescription().legs) {
    const std::string& sfx = L.suffix;
    for (const char* j : {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"}) c.push_back(std::string(j) + sfx + "_deg");
    for (const char* j : {"hip", "knee", "ankle"}) {
      c.push_back(std::string(j) + sfx + "_muscle_torque_Nm");
      c.push_back(std::string(j) + sfx + "_limit_torque_Nm");
    }
    c.push_back("grf" + sfx + "_x_N");
    c.push_back("grf" + sfx + "_y_N");
    c.push_back("phase" + sfx);
  }
  for (const auto& m : sim.model().getMuscles()) {
    const std::string& n = m.getParameters().name;
    for (const char* q : {"_u", "_a", "_F_N", "_lCE_norm", "_vCE_mps", "_metabolic_W"}) c.push_back(n + q);
  }
  return c;
}

TEST(ResultColumns, WalkerKeepsEveryColumnOfTodayInOrderAndAddsTheZColumns) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk_balance.yaml"));
  const std::vector<std::string> now = sim.timeSeriesColumns();
  const std::vector<std::string> added = {"com_z_m", "root_x_m", "root_y_m", "root_z_m", "grf_r_z_N", "grf_l_z_N"};
  std::vector<std::string> without;
  for (const auto& c : now)
    if (std::find(added.begin(), added.end(), c) == added.end()) without.push_back(c);
  EXPECT_EQ(without, columnsBeforeTheRecord(sim));
  EXPECT_EQ(now.size(), without.size() + added.size());
  // The new columns sit next to their siblings.
  const auto at = [&](const std::string& n) { return std::find(now.begin(), now.end(), n) - now.begin(); };
  EXPECT_EQ(at("com_z_m"), at("com_y_m") + 1);
  EXPECT_EQ(at("grf_r_z_N"), at("grf_r_y_N") + 1);
  EXPECT_EQ(at("grf_l_z_N"), at("grf_l_y_N") + 1);
}

TEST(ResultColumns, PlanarWalkerRecordsZeroZAndTheRootPoint) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk_balance.yaml"));
  SimulationOptions o;
  o.duration_s = 0.2;
  CsvTable ts(sim.timeSeriesColumns());
  sim.run(o, &ts);
  ASSERT_EQ(ts.rows(), 21u);
  double grf_y = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i) {
    EXPECT_EQ(ts.at(i, ts.column("com_z_m")), 0.0);
    EXPECT_EQ(ts.at(i, ts.column("root_z_m")), 0.0);
    EXPECT_EQ(ts.at(i, ts.column("grf_r_z_N")), 0.0);
    EXPECT_EQ(ts.at(i, ts.column("grf_l_z_N")), 0.0);
    // The GH2010 root (HAT) origin is the hip point (pelvis_tx, pelvis_ty).
    EXPECT_NEAR(ts.at(i, ts.column("root_x_m")), ts.at(i, ts.column("pelvis_tx_m")), 1e-12);
    EXPECT_NEAR(ts.at(i, ts.column("root_y_m")), ts.at(i, ts.column("pelvis_ty_m")), 1e-12);
    grf_y = std::max(grf_y, ts.at(i, ts.column("grf_r_y_N")) + ts.at(i, ts.column("grf_l_y_N")));
  }
  EXPECT_GT(grf_y, 500.0);  // the feet are loaded: the zero z force is not an empty column
}

}  // namespace
}  // namespace bioloco
