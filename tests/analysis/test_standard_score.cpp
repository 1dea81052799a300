// Standard score (Wang et al. 2012 §6.1): identities on the shipped human curves, SD floor, offset removal,
// circular alignment, sign mapping of the simulated moments, and a report from a small synthetic result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "../support/TestFiles.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/analysis/HumanReference.h"
#include "bioloco/analysis/StandardScore.h"
#include "bioloco/analysis/ValidationReport.h"
#ifdef BIOLOCO_WITH_VTK
#include "bioloco/render/GaitCyclePlot.h"
#endif

namespace bioloco {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(BIOLOCO_SOURCE_DIR) + "/validation/data";

SimulatedCurves meanOf(const HumanReference& r) {
  SimulatedCurves s;
  for (int j = 0; j < 3; ++j) s.angle_deg[j] = r.angle_deg[j].mean, s.moment_Nm_per_kg[j] = r.moment_Nm_per_kg[j].mean;
  return s;
}

TEST(StandardScore, HumanMeanAgainstItselfIsZeroAndOneSdAwayIsOne) {
  for (const std::string name : {"walk-1.25", "run-4.0"}) {
    const HumanReference r = selectHumanReference(name, kData, NAN, "");
    StandardScoreOptions o;
    o.angle_sd_floor_deg = o.moment_sd_floor_Nm_per_kg = 0;  // exact SDs
    o.align = true;
    GaitScores g = scoreGait(meanOf(r), r, o);
    for (const JointScores* s : {&g.angles, &g.moments, &g.angles_offset_removed, &g.angles_aligned}) {
      for (double v : s->joint) EXPECT_EQ(v, 0.0) << name;
      EXPECT_EQ(s->average, 0.0);
    }
    EXPECT_EQ(g.shift_pct, 0);
    SimulatedCurves off = meanOf(r);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < kCyclePoints; ++i) {
        off.angle_deg[j][i] += (i % 2 ? 1 : -1) * r.angle_deg[j].sd[i];  // |±1 SD| everywhere
        off.moment_Nm_per_kg[j][i] -= r.moment_Nm_per_kg[j].sd[i];
      }
    g = scoreGait(off, r, o);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(g.angles.joint[j], 1.0, 1e-12) << name << " " << jointName(j);
      EXPECT_NEAR(g.moments.joint[j], 1.0, 1e-12) << name << " " << jointName(j);
    }
    EXPECT_NEAR(g.angles.average, 1.0, 1e-12);
  }
}

TEST(StandardScore, FloorOffsetRemovalAndAlignment) {
  HumanCurve h{std::vector<double>(101), std::vector<double>(101, 0.5)};
  std::vector<double> sim(101);
  for (int i = 0; i < 101; ++i) h.mean[i] = std::sin(2 * M_PI * i / 100.0), sim[i] = h.mean[i] + 3.0;
  EXPECT_NEAR(standardScore(sim, h, 0.0), 6.0, 1e-12);  // 3 / 0.5
  EXPECT_NEAR(standardScore(sim, h, 2.0), 1.5, 1e-12);  // the floor replaces SDs below it
  EXPECT_NEAR(standardScore(sim, h, 0.0, 0, 3.0), 0.0, 1e-12);
  // Point 100 is not scored: changing it changes nothing.
  sim[100] = 1e6;
  EXPECT_NEAR(standardScore(sim, h, 0.0), 6.0, 1e-12);
  // A cycle delayed by 7 %: alignment finds the shift and scores 0.
  HumanReference ref;
  SimulatedCurves s;
  for (int j = 0; j < 3; ++j) {
    ref.angle_deg[j] = ref.moment_Nm_per_kg[j] = h;
    s.angle_deg[j].resize(101);
    for (int i = 0; i < 101; ++i) s.angle_deg[j][i] = h.mean[((i - 7) % 100 + 100) % 100];
    s.moment_Nm_per_kg[j] = s.angle_deg[j];
  }
  StandardScoreOptions o;
  o.align = true;
  const GaitScores g = scoreGait(s, ref, o);
  EXPECT_GT(g.angles.average, 0.2);  // unaligned: 0.28
  EXPECT_EQ(g.shift_pct, 7);
  EXPECT_NEAR(g.angles_aligned.average, 0.0, 1e-12);
  EXPECT_NEAR(g.moments_aligned.average, 0.0, 1e-12);
}

TEST(HumanReference, LoadsSelectsAndChecks) {
  const auto names = listHumanReferences(kData);
  for (const char* n : {"walk-1.0", "walk-1.25", "walk-1.5", "walk-1.75", "run-2.0", "run-3.0", "run-4.0", "run-5.0"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  EXPECT_EQ(selectHumanReference("auto", kData, 1.30, "walk").name, "walk-1.25");
  EXPECT_EQ(selectHumanReference("auto", kData, 3.8, "run").name, "run-4.0");
  EXPECT_EQ(selectHumanReference("auto", kData, 1.97, "").name, "walk-1.96");
  const HumanReference r = selectHumanReference("walk-1.25", kData, NAN, "");
  EXPECT_EQ(r.gait, "walk");
  EXPECT_DOUBLE_EQ(r.speed_mps, 1.25);
  EXPECT_DOUBLE_EQ(r.angle_deg[kHip].mean[0], 32.581);  // bovi2011 interpolated file, 1.25 m/s, 0 %
  EXPECT_THROW(selectHumanReference("walk-9.9", kData, NAN, ""), InputError);
  const fs::path bad = fs::temp_directory_path() / "bioloco_bad_ref.csv";
  std::ofstream(bad) << "percent_gait_cycle,hip_flexion_deg_mean\n0,1\n";
  EXPECT_THROW(loadHumanReference(bad.string()), InputError);
  fs::remove(bad);
}

/** A synthetic 2-leg result: right strikes every 1.0 s (GRF and phase), known angles and torques. */
void writeFixture(const fs::path& dir, double mass) {
  fs::create_directories(dir);
  std::vector<std::string> cols = {"time_s"};
  for (const char* sfx : {"_r", "_l"}) {
    for (const char* j : {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"}) cols.push_back(std::string(j) + sfx + "_deg");
    for (const char* j : {"hip", "knee", "ankle"})
      cols.push_back(std::string(j) + sfx + "_muscle_torque_Nm"), cols.push_back(std::string(j) + sfx + "_limit_torque_Nm");
    cols.push_back(std::string("grf") + sfx + "_y_N");
    cols.push_back(std::string("phase") + sfx);
  }
  cols.push_back("SOL_r_a");
  CsvTable t(cols);
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    const double time = k * 0.01;  // right strike at 0.5, 1.5, ... (exact cycle fractions from integers)
    std::vector<double> row = {time};
    for (int leg = 0; leg < 2; ++leg) {
      const double ph = ((k + 50 + 50 * leg) % 100) / 100.0;
      row.insert(row.end(), {20.0 + ph * 10, 30.0, -5.0});                      // angles (deg)
      row.insert(row.end(), {0.5 * mass, 0.0, 0.2 * mass, -0.1 * mass, 0.0, 0.0});  // hip 0.5, knee 0.1 N m/kg
      row.push_back(ph < 0.6 ? 700.0 : 0.0);
      row.push_back(ph < 0.6 ? 0.0 : 2.0);
    }
    row.push_back(0.25);
    t.addRow(row);
  }
  t.write((dir / "timeseries.csv").string());
  std::ofstream(dir / "summary.yaml") << "model: \"" << BIOLOCO_SOURCE_DIR << "/models/gh2010_walker.yaml\"\n"
                                      << "status: ok\nmean_speed_mps: 1.3\n";
}

/** A fresh folder `name` in the temp dir holding the synthetic result "synth" (80 kg), and options for it. */
fs::path freshSyntheticResult(const std::string& name, ValidationOptions* o) {
  const fs::path base = fs::temp_directory_path() / name;
  fs::remove_all(base);
  writeFixture(base / "synth", 80.0);
  o->reference_dir = kData;
  o->cycles.transient_s = 2.0;
  return base;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ValidationReport, SyntheticResultGivesExpectedNumbers) {
  ValidationOptions o;
  const fs::path base = freshSyntheticResult("bioloco_validate_test", &o);
  o.cycles.source = StrikeSource::Phase;  // at the first stance sample, i.e. exactly at the synthetic strikes
  const ResultValidation r = validateResult((base / "synth").string(), o);
  EXPECT_NEAR(r.mass_kg, 80.0, 1e-9);  // the GH2010 walker's total mass, read from the model
  EXPECT_EQ(r.reference.name, "walk-1.25");  // auto: nearest walking speed to 1.3 m/s
  EXPECT_EQ(r.gait, "walk");
  EXPECT_EQ(r.cycles, 7);  // strikes at 2.5 .. 9.5 s
  EXPECT_NEAR(r.cycle_duration_s, 1.0, 1e-9);
  // Sign mapping: muscle + limit torque per kg, extension +; angles copied.
  EXPECT_NEAR(r.moment_Nm_per_kg[kHip].mean[40], 0.5, 1e-9);
  EXPECT_NEAR(r.moment_Nm_per_kg[kKnee].mean[40], 0.1, 1e-9);
  EXPECT_NEAR(r.angle_deg[kHip].mean[0], 20.0, 1e-6);
  EXPECT_NEAR(r.angle_deg[kHip].mean[50], 25.0, 1e-6);
  EXPECT_NEAR(r.angle_deg[kHip].sd[50], 0.0, 1e-9);
  // Expected knee score: constant 30 deg against the reference.
  const HumanReference& h = r.reference;
  double expect = 0;
  for (int i = 0; i < 100; ++i) expect += std::fabs(30.0 - h.angle_deg[kKnee].mean[i]) / std::max(h.angle_deg[kKnee].sd[i], 1.0);
  EXPECT_NEAR(r.scores.angles.joint[kKnee], expect / 100, 1e-12);
  // GRF strikes (interpolated 20 N crossing, 9.7 ms earlier here) give the same cycles.
  ValidationOptions op = o;
  op.cycles.source = StrikeSource::Grf;
  EXPECT_EQ(validateResult((base / "synth").string(), op).cycles, 7);

  std::vector<ResultValidation> rs = {r, r};
  const ReportOutput out = writeValidationReport(rs, o, (base / "report").string());
  EXPECT_EQ(rs[1].name, "synth_2");
  const std::string md = slurp(base / "report" / "table.md"), csv = slurp(base / "report" / "table.csv"),
                    html = slurp(base / "report" / "report.html");
  char knee[32];
  std::snprintf(knee, sizeof knee, "| %.2f |", r.scores.angles.joint[kKnee]);
  EXPECT_NE(md.find(knee), std::string::npos) << md;
  EXPECT_NE(md.find("| walk-1.25 (1.25 m/s) | synth | 1.300 | 7 |"), std::string::npos) << md;
  char full[40];
  std::snprintf(full, sizeof full, ",%.17g,", r.scores.angles.joint[kKnee]);
  EXPECT_NE(csv.find(full), std::string::npos) << csv;
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_TRUE(fs::exists(base / "report" / "synth_cycles.csv"));
  // Without a display the report is still written, with a warning and no images.
  bool display = false;
#ifdef BIOLOCO_WITH_VTK
  display = plotDisplayAvailable();
#endif
  if (!display) {
    ASSERT_FALSE(out.warnings.empty());
    EXPECT_NE(out.warnings[0].find("plots skipped"), std::string::npos);
  }
}

TEST(ValidationReport, ImagesWhenADisplayIsAvailable) {
#ifdef BIOLOCO_WITH_VTK
  std::string why;
  if (!plotDisplayAvailable(&why)) GTEST_SKIP() << "image check skipped: " << why;
  ValidationOptions o;
  const fs::path base = freshSyntheticResult("bioloco_validate_images_test", &o);
  std::vector<ResultValidation> rs = {validateResult((base / "synth").string(), o)};
  const ReportOutput out = writeValidationReport(rs, o, (base / "report").string());
  EXPECT_TRUE(out.warnings.empty());
  for (const char* f : {"synth_angles.png", "synth_moments.png", "synth_activations.png"})
    EXPECT_GT(fs::file_size(base / "report" / f), 1000u) << f;
  EXPECT_NE(slurp(base / "report" / "report.html").find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);
#else
  GTEST_SKIP() << "image check skipped: built without VTK";
#endif
}

TEST(ValidationReport, BatchListsResultsThatCannotBeScored) {
  ValidationOptions o;
  o.plots = false;
  const fs::path base = freshSyntheticResult("bioloco_validate_batch", &o);
  fs::create_directories(base / "empty");  // no summary.yaml, no timeseries.csv
  const std::vector<std::string> dirs = {(base / "synth").string(), (base / "empty").string()};
  ValidationBatch b = validateResults(dirs, o);
  ASSERT_EQ(b.results.size(), 1u);
  ASSERT_EQ(b.skipped.size(), 1u);
  EXPECT_EQ(b.skipped[0].dir, dirs[1]);
  EXPECT_NE(b.skipped[0].reason.find("summary.yaml: not found"), std::string::npos) << b.skipped[0].reason;
  writeValidationReport(b.results, o, (base / "report").string(), b.skipped);
  const std::string md = slurp(base / "report" / "table.md"), html = slurp(base / "report" / "report.html");
  EXPECT_NE(md.find("\n## Not scored\n\n| result | reason |\n|---|---|\n| " + dirs[1] + " | "), std::string::npos) << md;
  EXPECT_NE(html.find("<h2>Not scored</h2>"), std::string::npos);
  // A single folder's error is thrown; so is the first when none can be scored.
  EXPECT_THROW(validateResults({dirs[1]}, o), InputError);
  EXPECT_THROW(validateResults({dirs[1], dirs[1]}, o), InputError);
  // With --mass the model is not needed: a summary without model: scores.
  std::ofstream(base / "synth" / "summary.yaml") << "status: ok\nmean_speed_mps: 1.3\n";
  o.mass_kg = 70;
  EXPECT_NEAR(validateResult(dirs[0], o).mass_kg, 70.0, 0);
  o.mass_kg = 0;
  EXPECT_THROW(validateResult(dirs[0], o), InputError);
}

using test::setCell;

TEST(ValidationReport, RefusesANonFiniteTimeSeriesValueNamingFileLineAndColumn) {
  ValidationOptions o;
  o.plots = false;
  const fs::path base = freshSyntheticResult("bioloco_validate_nan", &o);
  const fs::path series = base / "synth" / "timeseries.csv";
  setCell(series.string(), 302, 2, "nan");  // knee_flexion_r_deg at t = 3.00 s, inside a scored cycle
  const std::string expected = series.string() + ":302: column 'knee_flexion_r_deg': non-finite value nan";
  try {
    validateResult((base / "synth").string(), o);
    FAIL() << "a NaN was scored";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
  }
  // The command: exit status 2, the message on stderr, no score printed.
  const fs::path log = base / "validate.log";
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco validate " + (base / "synth").string() +
                          " --reference-dir " + kData + " --transient 2 --no-plots --report " +
                          (base / "report").string() + " > /dev/null 2> " + log.string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string err = slurp(log);
  EXPECT_NE(err.find(expected), std::string::npos) << err;
  EXPECT_EQ(err.find("nan |"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(base / "report" / "table.md"));
}

TEST(StandardScore, RefusesANonFiniteSimulatedCurve) {
  const HumanReference ref = loadHumanReference(kData + "/walk-1.25.csv");
  SimulatedCurves sim = meanOf(ref);
  EXPECT_NO_THROW(scoreGait(sim, ref));
  sim.moment_Nm_per_kg[kAnkle][40] = std::nan("");
  try {
    scoreGait(sim, ref);
    FAIL() << "a NaN curve was scored";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ankle moment curve is not finite at 40 %"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bioloco
