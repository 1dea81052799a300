// The result record (simulation/ResultColumns.h, ResultSummary.h, GaitResult.h, HeelStrikes.h): today's column
// names, summary.yaml written and read back, errors naming file and key, the one heel-strike detector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/HeelStrikes.h"
#include "bioloco/simulation/ResultColumns.h"
#include "bioloco/simulation/ResultSummary.h"
#include "../support/InputErrors.h"
#include "../support/TestFiles.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;
std::string src(const std::string& rel) { return test::sourcePath(rel); }
std::string outDir(const std::string& name) { return test::freshOutputDir("result_record/" + name); }

using test::inputErrorOf;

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
  const std::vector<std::string> added = {"com_z_m",   "root_x_m",  "root_y_m",  "root_z_m",      "root_qw",
                                          "root_qx",   "root_qy",   "root_qz",   "grf_r_z_N",     "grf_l_z_N",
                                          "grf_total_x_N", "grf_total_y_N", "grf_total_z_N"};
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

/** A summary with every field set (numbers exact in 10 digits, a reason with quotes and a newline). */
ResultSummary sampleSummary() {
  SimulationSummary s;
  s.status = "fell";
  s.reason = "fell at t = 3.5 s: \"knee\" low\nsecond line \\ end";
  s.fell = true;
  s.fall_time_s = 3.5;
  s.simulated_time_s = 3.5;
  s.distance_m = 4.123456789;
  s.mean_speed_mps = 1.178130511;
  s.steps = 7;
  s.stride_time_s = 1.0625;
  s.metabolic_energy_J = 1234.5;
  s.basal_energy_J = 422.8;
  s.mean_metabolic_rate_W = 473.3714286;
  s.cost_of_transport_J_per_kg_m = 5.021;
  s.limit_torque_squared_mean = 12.75;
  s.wall_time_s = 0.25;
  s.real_time_factor = 14;
  s.integrator_steps = 4200;
  s.integrator_steps_attempted = 4321;
  s.realizations = 3000000000LL;  // beyond int
  SimulationOptions o;
  o.integrator = IntegratorKind::SemiExplicitEuler2;
  o.accuracy = 1e-4;
  o.fixed_step_s = 1.0 / 2400;
  return makeResultSummary(s, "models/gh2010_walker.yaml", "models/controllers/my \"walk\".yaml", o);
}

TEST(ResultSummary, TextHasTodaysKeysAndFormat) {
  const std::string text = summaryYamlText(sampleSummary());
  const std::string expected =
      "# bioloco simulate summary (written last: its presence means the run finished)\n"
      "model: \"models/gh2010_walker.yaml\"\n"
      "controller: \"models/controllers/my \\\"walk\\\".yaml\"\n"
      "integrator: see2\naccuracy: 0.0001\nfixed_step_s: 0.0004166666667\n"
      "status: fell\n"
      "reason: \"fell at t = 3.5 s: \\\"knee\\\" low\\nsecond line \\\\ end\"\n"
      "fell: true\nfall_time_s: 3.5\nsimulated_time_s: 3.5\ndistance_m: 4.123456789\nmean_speed_mps: 1.178130511\n"
      "steps: 7\nstride_time_s: 1.0625\nmetabolic_energy_J: 1234.5\nbasal_energy_J: 422.8\n"
      "mean_metabolic_rate_W: 473.3714286\ncost_of_transport_J_per_kg_m: 5.021\n"
      "limit_torque_squared_mean_N2m2: 12.75\nwall_time_s: 0.25\nreal_time_factor: 14\n"
      "integrator_steps: 4200\nintegrator_steps_attempted: 4321\nrealizations: 3000000000\n";
  EXPECT_EQ(text, expected);
  // Every key of summaryYamlKeys(), in that order.
  std::size_t from = 0;
  for (const auto& k : summaryYamlKeys()) {
    const std::size_t at = text.find("\n" + k + ": ", from);
    ASSERT_NE(at, std::string::npos) << k;
    from = at + 1;
  }
}

TEST(ResultSummary, WriteThenReadGivesTheSameSummary) {
  const ResultSummary a = sampleSummary();
  const std::string path = outDir("roundtrip") + "/summary.yaml";
  writeSummaryYaml(path, a);
  const ResultSummary b = readSummaryYaml(path, summaryYamlKeys());
  EXPECT_EQ(b.model, a.model);
  EXPECT_EQ(b.controller, a.controller);
  EXPECT_EQ(b.integrator, IntegratorKind::SemiExplicitEuler2);
  EXPECT_EQ(b.accuracy, 1e-4);
  EXPECT_NEAR(b.fixed_step_s, 1.0 / 2400, 1e-13);
  EXPECT_EQ(b.run.status, "fell");
  EXPECT_EQ(b.run.reason, a.run.reason);
  EXPECT_TRUE(b.run.fell);
  EXPECT_EQ(b.run.fall_time_s, 3.5);
  EXPECT_EQ(b.run.distance_m, 4.123456789);
  EXPECT_EQ(b.run.mean_speed_mps, 1.178130511);
  EXPECT_EQ(b.run.steps, 7);
  EXPECT_EQ(b.run.stride_time_s, 1.0625);
  EXPECT_EQ(b.run.metabolic_energy_J, 1234.5);
  EXPECT_EQ(b.run.basal_energy_J, 422.8);
  EXPECT_EQ(b.run.mean_metabolic_rate_W, 473.3714286);
  EXPECT_EQ(b.run.cost_of_transport_J_per_kg_m, 5.021);
  EXPECT_EQ(b.run.limit_torque_squared_mean, 12.75);
  EXPECT_EQ(b.run.wall_time_s, 0.25);
  EXPECT_EQ(b.run.real_time_factor, 14);
  EXPECT_EQ(b.run.integrator_steps, 4200);
  EXPECT_EQ(b.run.integrator_steps_attempted, 4321);
  EXPECT_EQ(b.run.realizations, 3000000000LL);
  EXPECT_EQ(b.keys, summaryYamlKeys());
  EXPECT_TRUE(b.has("realizations"));
  // Written again, the text is the same.
  EXPECT_EQ(summaryYamlText(b), summaryYamlText(a));
  // A partial file (hand-written, or older tools) reads with defaults for the absent keys.
  const ResultSummary p = parseSummaryYaml("model: m.yaml\nmean_speed_mps: 1.3\n", "partial.yaml", {"model"});
  EXPECT_EQ(p.model, "m.yaml");
  EXPECT_EQ(p.run.mean_speed_mps, 1.3);
  EXPECT_FALSE(p.has("status"));
  EXPECT_EQ(p.run.status, "ok");
}

/** A result folder: a tiny time series and the given summary text (none if empty). */
std::string folder(const std::string& name, const std::string& summary) {
  const std::string d = outDir(name);
  CsvTable t({"time_s", "x"});
  t.addRow({0, 1});
  t.addRow({0.01, 2});
  t.write(resultTimeSeriesPath(d));
  if (!summary.empty()) std::ofstream(resultSummaryPath(d)) << summary;
  return d;
}

TEST(ResultFolder, MissingOrMalformedSummaryNamesFileAndKey) {
  const std::string model = "model: \"" + src("models/gh2010_walker.yaml") + "\"\n";
  // No summary.yaml: the file is named.
  std::string d = folder("no_summary", "");
  std::string e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml: not found"), std::string::npos) << e;
  // No model key.
  d = folder("no_model", "status: ok\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required key 'model'"), std::string::npos) << e;
  // A malformed number: file, line, column and key.
  d = folder("bad_number", model + "status: ok\ndistance_m: far\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml:3:13: key 'distance_m': expected a number, got 'far'"), std::string::npos) << e;
  // A misspelt key.
  d = folder("typo", model + "mean_sped_mps: 1\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml:2:1: key 'mean_sped_mps': unknown key (did you mean 'mean_speed_mps'?)"),
            std::string::npos) << e;
  // A bad status and a bad integrator.
  d = folder("bad_status", model + "status: walking\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find("key 'status': unknown value 'walking'"), std::string::npos) << e;
  d = folder("bad_integrator", model + "integrator: euler\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find("key 'integrator': unknown integrator 'euler'"), std::string::npos) << e;
  // A key the caller needs.
  d = folder("no_speed", model);
  GaitResultOptions o;
  o.required_summary_keys = {"mean_speed_mps"};
  e = inputErrorOf([&] { loadGaitResult(d, o); });
  EXPECT_NE(e.find(d + "/summary.yaml:1:1: missing required key 'mean_speed_mps'"), std::string::npos) << e;
  // A model that does not exist, and no YAML at all.
  d = folder("no_model_file", "model: nowhere/none.yaml\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml: key 'model': model file 'nowhere/none.yaml' not found"), std::string::npos) << e;
  d = folder("syntax", "model: [unclosed\n");
  e = inputErrorOf([&] { loadGaitResult(d); });
  EXPECT_NE(e.find(d + "/summary.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ResultFolder, WrittenFolderLoadsBack) {
  const std::string d = outDir("written");
  std::ofstream(resultSummaryPath(d)) << "stale\n";
  prepareResultFolder(d);
  EXPECT_FALSE(fs::exists(resultSummaryPath(d)));  // a stale summary must not vouch for a new run
  CsvTable t({"time_s", "pelvis_tx_m"});
  for (int i = 0; i <= 10; ++i) t.addRow({i * 0.1, 0.2 * i});
  ResultSummary s = sampleSummary();
  s.model = src("models/gh2010_walker.yaml");
  writeResultFolder(d, &t, s);
  const GaitResult r = loadGaitResult(d);
  EXPECT_EQ(r.model_path, s.model);
  EXPECT_EQ(r.model.name, "gh2010_walker");
  EXPECT_EQ(r.controller_path, s.controller);
  EXPECT_EQ(r.summary.run.steps, 7);
  EXPECT_EQ(r.table.rows(), 11u);
  EXPECT_NEAR(r.valueAt(1, 0.25), 0.5, 1e-12);
  EXPECT_EQ(r.findColumn("pelvis_tx_m"), 1);
  EXPECT_EQ(r.findColumn("com_z_m"), -1);
  // Without the model (e.g. validate --mass): the model key may be absent.
  std::ofstream(resultSummaryPath(d)) << "mean_speed_mps: 1.2\n";
  GaitResultOptions o;
  o.load_model = false;
  EXPECT_EQ(loadGaitResult(d, o).summary.run.mean_speed_mps, 1.2);
  EXPECT_THROW(loadGaitResult(d), InputError);  // with the model it is needed
}

TEST(HeelStrikes, FromSyntheticVerticalGrf) {
  // 100 Hz; the foot loads with a 100 N/sample ramp from 0 at t = 1.00, 2.00, 3.00 s (the 20 N threshold is
  // crossed 2 ms after each), unloads at 1.60 and 2.60 s; the third stance lasts to 3.94 s with a 50 ms dip to
  // 0 N at 3.68-3.72 s, too short to count as a swing.
  std::vector<double> t, f;
  for (int i = 0; i <= 400; ++i) {
    const double time = i * 0.01;
    double force = 0;
    for (double strike : {1.0, 2.0, 3.0}) {
      const double since = time - strike;
      if (since >= -1e-9 && since < 0.6 - 1e-9) force = std::min(800.0, 100.0 * std::round(since / 0.01));
    }
    if (time > 3.6 - 1e-9 && time < 3.95) force = 800;
    if (time > 3.68 - 1e-9 && time < 3.72 + 1e-9) force = 0;  // dip
    t.push_back(time);
    f.push_back(force);
  }
  const std::vector<double> s = heelStrikesFromGrf(t, f, 20.0, 0.1);
  ASSERT_EQ(s.size(), 3u) << "the reloading after the dip must not count";
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(s[k], 1.0 + k + 0.002, 1e-12) << k;
  // A larger minimum unloaded time drops the strikes after 0.4 s swings.
  EXPECT_EQ(heelStrikesFromGrf(t, f, 20.0, 0.5).size(), 1u);
  // A record that starts loaded: the first rise has no preceding swing.
  std::vector<double> t2 = {0, 0.1, 0.2, 0.3, 0.4, 0.5}, f2 = {500, 500, 0, 0, 0, 500};
  EXPECT_TRUE(heelStrikesFromGrf({0, 0.1}, {500, 500}).empty());
  const auto s2 = heelStrikesFromGrf(t2, f2);
  ASSERT_EQ(s2.size(), 1u);
  EXPECT_NEAR(s2[0], 0.4 + 0.1 * 20.0 / 500, 1e-12);

  // From the phase: the first stance sample (0 or 1) after swing (2 or 3).
  const std::vector<double> ph = {0, 1, 2, 3, 3, 0, 1, 2, 0};
  const std::vector<double> tp = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(heelStrikesFromPhase(tp, ph), (std::vector<double>{5, 8}));

  // From a table: by column name, and a missing column is named.
  CsvTable ts({"time_s", "grf_r_y_N", "phase_r"});
  for (std::size_t i = 0; i < t.size(); ++i) ts.addRow({t[i], f[i], f[i] > 0 ? 0.0 : 2.0});
  EXPECT_EQ(findHeelStrikes(ts, "_r"), s);
  HeelStrikeOptions po;
  po.source = StrikeSource::Phase;
  EXPECT_NEAR(findHeelStrikes(ts, "_r", po).front(), 1.01, 1e-12);  // first sample with load
  const std::string e = inputErrorOf([&] { findHeelStrikes(ts, "_l"); });
  EXPECT_NE(e.find("missing column 'grf_l_y_N'"), std::string::npos) << e;
}

}  // namespace
}  // namespace bioloco
