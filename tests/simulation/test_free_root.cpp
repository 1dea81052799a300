// A free (6-DOF, quaternion) root: a box dropped on four contact points falls under gravity, lands and settles,
// checked from the record.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/TestFiles.h"
#include "bioloco/io/InputError.h"
#include "bioloco/export/GaitPoser.h"
#include "bioloco/export/OpenSimExport.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/ResultSummary.h"

namespace bioloco {
namespace {

TEST(FreeRoot, ADroppedBoxFallsLandsAndSettlesAtItsStaticPenetration) {
  const GaitSimulation sim(test::sourcePath("tests/simulation/data/free_box.yaml"),
                           test::sourcePath("tests/simulation/data/drop_box.yaml"));
  SimulationOptions o;
  o.duration_s = 6.0;
  o.stop_on_fall = false;  // the box's COM drops by more than a quarter of its height: that is the test
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  ASSERT_NE(s.status, "unstable") << s.reason;
  const std::size_t y = ts.column("com_y_m"), fy = ts.column("grf_total_y_N"), vx = ts.column("box_tx_vel_mps");
  const std::size_t last = ts.rows() - 1;
  // Start: lowest contact point 0.2 m above the ground, box centre 0.1 m above its bottom corners.
  EXPECT_NEAR(ts.at(0, y), 0.3, 1e-12);
  EXPECT_NEAR(ts.at(0, vx), 0.5, 1e-12);
  // Free fall until touchdown: semi-explicit Euler at h = 1/1200 s gives y_n = 0.3 − g h² n(n+1)/2 exactly
  // (u first, then q), at t = 0.1 s (n = 120) 0.250541 m, vs the exact 0.3 − g t²/2 = 0.250950 m.
  const std::size_t i01 = 10;
  const double h = 1.0 / 1200;
  EXPECT_NEAR(ts.at(i01, 0), 0.1, 1e-12);
  EXPECT_NEAR(ts.at(i01, y), 0.3 - 9.81 * h * h * 120 * 121 / 2, 1e-12);
  EXPECT_EQ(ts.at(i01, fy), 0.0);
  // It lands: at some time the contact carries more than its weight (the impact).
  double maxF = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i) maxF = std::max(maxF, ts.at(i, fy));
  EXPECT_GT(maxF, 10 * 9.81);
  // Settled (it bounces for ~4 s: GH2010's vertical damping is light): over the last 0.5 s the contact force is
  // m g, the height the static penetration below 0.1 m, 0.1 − m g/(4 k) = 0.1 − 98.1/40000, and it is at rest.
  double meanF = 0, meanY = 0, maxV = 0;
  int n = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i)
    if (ts.at(i, 0) >= 5.5) {
      meanF += ts.at(i, fy), meanY += ts.at(i, y), maxV = std::max(maxV, std::abs(ts.at(i, vx))), ++n;
    }
  ASSERT_GT(n, 40);
  EXPECT_NEAR(meanF / n, 10 * 9.81, 0.005 * 98.1);
  EXPECT_NEAR(meanY / n, 0.1 - 98.1 / 40000.0, 2e-5);
  EXPECT_LT(maxV, 5e-3);
  EXPECT_NEAR(ts.at(last, ts.column("grf_total_z_N")), 0.0, 1e-9);  // nothing pushes it sideways
  // Distance is measured along +x: the box slid forward on landing before friction stopped it.
  EXPECT_GT(s.distance_m, 0.05);
  EXPECT_EQ(s.steps, 0);               // no gait state machine
  EXPECT_EQ(s.basal_energy_J, 0.0);    // no muscles, no metabolic model
}

TEST(FreeRoot, TheRecordPosesTheFreeRootForExportsAndRendering) {
  const std::string model = test::sourcePath("tests/simulation/data/free_box.yaml");
  const std::string controller = test::sourcePath("tests/simulation/data/drop_box.yaml");
  const GaitSimulation sim(model, controller);
  SimulationOptions o;
  o.duration_s = 6.0;
  o.stop_on_fall = false;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  const std::string dir = test::freshOutputDir("free_root_record");
  writeResultFolder(dir, &ts, makeResultSummary(s, model, controller, o));
  const GaitResult result = loadGaitResult(dir);
  GaitPoser poser(result);
  // Start: the four corners 0.2 m above the ground, the box level; end: resting on all four corners at the
  // static penetration, whatever it rotated while bouncing. The poser reads the quaternion root from the record.
  const BodyPose first = poser.poseOfRow(0), last = poser.poseOfRow(ts.rows() - 1);
  ASSERT_EQ(first.contacts.size(), 4u);
  for (const auto& c : first.contacts) EXPECT_NEAR(c.position[1], 0.2, 1e-9) << c.name;
  for (const auto& c : last.contacts) EXPECT_NEAR(c.position[1], -98.1 / 40000.0, 3e-4) << c.name;
  // The posed root is where the record says it is (timeseries.csv holds 10 significant digits).
  const std::size_t row = ts.rows() - 1;
  EXPECT_NEAR(last.pelvis[0], ts.at(row, ts.column("root_x_m")), 1e-9);
  EXPECT_NEAR(last.pelvis[1], ts.at(row, ts.column("root_y_m")), 1e-9);
  EXPECT_NEAR(last.pelvis[2], ts.at(row, ts.column("root_z_m")), 1e-9);
  const double qn = std::hypot(std::hypot(ts.at(row, ts.column("root_qw")), ts.at(row, ts.column("root_qx"))),
                               std::hypot(ts.at(row, ts.column("root_qy")), ts.at(row, ts.column("root_qz"))));
  EXPECT_NEAR(qn, 1.0, 1e-12);
  // The OpenSim motion gives the free root's orientation as pelvis tilt/list/rotation (body-fixed Z-X-Y, deg),
  // which rebuild the recorded rotation; as in OpenSim's models they come before the translations.
  const OpenSimTable mot = openSimCoordinates(result);
  ASSERT_EQ(mot.columns.size(), 1u + 3u + 3u);
  EXPECT_EQ(mot.columns[1], "pelvis_tilt");
  EXPECT_EQ(mot.columns[3], "pelvis_rotation");
  EXPECT_EQ(mot.columns[4], "box_tx");
  double maxAngle = 0;
  for (std::size_t i = 0; i < ts.rows(); i += 7) {
    const SimTK::Rotation R(SimTK::Quaternion(ts.at(i, ts.column("root_qw")), ts.at(i, ts.column("root_qx")),
                                              ts.at(i, ts.column("root_qy")), ts.at(i, ts.column("root_qz"))));
    const double d = SimTK::Pi / 180;
    SimTK::Rotation back;
    back.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, mot.rows[i][1] * d, SimTK::ZAxis,
                                             mot.rows[i][2] * d, SimTK::XAxis, mot.rows[i][3] * d, SimTK::YAxis);
    EXPECT_LT((~R * back).convertRotationToAngleAxis()[0], 1e-6) << "row " << i;
    maxAngle = std::max({maxAngle, std::abs(mot.rows[i][1]), std::abs(mot.rows[i][2]), std::abs(mot.rows[i][3])});
  }
  EXPECT_GT(maxAngle, 0.01);  // the landing tips the box a little
  EXPECT_EQ(mot.rows[0][1], 0.0);
}

TEST(FreeRoot, FallDetectionUsesTheHeightAlongTheUpAxis) {
  const GaitSimulation sim(test::sourcePath("tests/simulation/data/free_box.yaml"),
                           test::sourcePath("tests/simulation/data/drop_box.yaml"));
  SimulationOptions o;
  o.duration_s = 1.0;
  o.record_interval_s = 0;
  const SimulationSummary s = sim.run(o);
  // COM 0.3 m → below 0.75 · 0.3 = 0.225 m after sqrt(2 · 0.075 / 9.81) = 0.124 s: the first 10 ms check after.
  EXPECT_TRUE(s.fell);
  EXPECT_NEAR(s.fall_time_s, 0.13, 1e-9);
}

TEST(FreeRoot, RotationsOfAFreeMobilizerCannotCarryACoordinate) {
  std::string text = test::readFile(test::sourcePath("tests/simulation/data/free_box.yaml"));
  text.replace(text.find("q: 4, type: translational"), 25, "q: 1, type: translational");
  try {
    parseModelDescription(text, "free_box_bad.yaml", test::sourcePath("tests/simulation/data"));
    FAIL() << "a quaternion q accepted as a coordinate";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("free_box_bad.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("coordinates[0].q"), std::string::npos) << m;
    EXPECT_NE(m.find("quaternion"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bioloco
