// Rendering and exports of a simulate result: OpenSim .mot/.sto and ParaView .pvd/.vtp read back with the same
// values; under an X display, frames of a short result have the requested size and show the body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "bioloco/export/GaitCycle.h"
#include "bioloco/export/GaitPoser.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/export/MuscleAnchors.h"
#include "bioloco/export/OpenSimExport.h"
#include "bioloco/export/VtpSeriesExport.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/ResultColumns.h"
#ifdef BIOLOCO_WITH_VTK
#include "bioloco/render/DisplayGuard.h"
#include "bioloco/render/GaitRendering.h"
#include "bioloco/render/GaitScene.h"
#include "bioloco/render/PngImage.h"
#endif

#include "../support/TestFiles.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;
std::string src(const std::string& rel) { return test::sourcePath(rel); }
std::string read(const std::string& path) { return test::readFile(path); }
std::string outDir(const std::string& name) { return test::freshOutputDir("render_export/" + name); }

/** A 0.6 s result of the shipped walker, written once like `bioloco simulate` does. */
class RenderExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = outDir("result");
    const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk_balance.yaml"));
    SimulationOptions o;
    o.duration_s = 0.6;
    o.record_interval_s = 0.01;
    CsvTable ts(sim.timeSeriesColumns());
    sim.run(o, &ts);
    ts.write(dir_ + "/timeseries.csv");
    writeFileAtomically(dir_ + "/summary.yaml", "model: \"" + src("models/gh2010_walker.yaml") + "\"\ncontroller: \"" +
                                                    src("models/controllers/gh2010_walk_balance.yaml") + "\"\n");
  }
  static GaitResult load() { return loadGaitResult(dir_); }
  static std::string dir_;
};
std::string RenderExport::dir_;

double col(const GaitResult& r, std::size_t row, const std::string& name) { return r.table.at(row, r.table.column(name)); }
std::size_t index(const OpenSimTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST_F(RenderExport, ResultLoadsAndMissingFilesAreInputErrors) {
  const GaitResult r = load();
  EXPECT_EQ(r.table.rows(), 61u);
  EXPECT_EQ(r.model.name, "gh2010_walker");
  EXPECT_THROW(loadGaitResult(outDir("empty")), InputError);
  // Interpolation half-way between two rows.
  const std::size_t c = r.table.column("hip_r_deg");
  EXPECT_NEAR(r.valueAt(c, 0.105), 0.5 * (r.table.at(10, c) + r.table.at(11, c)), 1e-9);
}

TEST_F(RenderExport, MotHasOpenSimNamesAndConventionsAndReadsBack) {
  const GaitResult r = load();
  const std::string path = outDir("mot") + "/walk.mot";
  writeOpenSimFile(r, "mot", path);
  const std::string text = read(path);
  EXPECT_NE(text.find("\ninDegrees=yes\n"), std::string::npos);
  EXPECT_NE(text.find("\nendheader\n"), std::string::npos);
  const OpenSimTable t = parseOpenSimStorage(text, path);
  EXPECT_TRUE(t.in_degrees);
  const std::vector<std::string> expected = {"time", "pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r",
                                             "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l",
                                             "ankle_angle_l"};
  EXPECT_EQ(t.columns, expected);
  ASSERT_EQ(t.rows.size(), r.table.rows());
  double max_knee_flexion = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const double tol = 1e-7;
    EXPECT_NEAR(row[0], col(r, i, "time_s"), 1e-9);
    EXPECT_NEAR(row[index(t, "pelvis_tilt")], -col(r, i, "trunk_pitch_deg"), tol);
    EXPECT_NEAR(row[index(t, "pelvis_tx")], col(r, i, "pelvis_tx_m"), tol);
    EXPECT_NEAR(row[index(t, "pelvis_ty")], col(r, i, "pelvis_ty_m"), tol);
    for (const std::string s : {"_r", "_l"}) {
      EXPECT_NEAR(row[index(t, "hip_flexion" + s)], 180 - col(r, i, "hip" + s + "_deg"), tol);
      EXPECT_NEAR(row[index(t, "knee_angle" + s)], -(180 - col(r, i, "knee" + s + "_deg")), tol);
      EXPECT_NEAR(row[index(t, "ankle_angle" + s)], 90 - col(r, i, "ankle" + s + "_deg"), tol);
      // Same as the simulation's own clinical columns (knee: OpenSim's sign is the opposite of flexion).
      EXPECT_NEAR(row[index(t, "hip_flexion" + s)], col(r, i, "hip_flexion" + s + "_deg"), 1e-5);
      EXPECT_NEAR(row[index(t, "knee_angle" + s)], -col(r, i, "knee_flexion" + s + "_deg"), 1e-5);
      EXPECT_NEAR(row[index(t, "ankle_angle" + s)], col(r, i, "ankle_dorsiflexion" + s + "_deg"), 1e-5);
      max_knee_flexion = std::max(max_knee_flexion, -row[index(t, "knee_angle" + s)]);
    }
  }
  EXPECT_GT(max_knee_flexion, 5.0);  // the knees flex: OpenSim knee_angle is negative then
}

TEST_F(RenderExport, StoCarriesActivationFiberLengthAndForce) {
  const GaitResult r = load();
  const std::string path = outDir("sto") + "/walk.sto";
  writeOpenSimFile(r, "sto", path);
  const OpenSimTable t = parseOpenSimStorage(read(path), path);
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.columns.size(), 1u + 16u * 4u);
  ASSERT_EQ(t.rows.size(), r.table.rows());
  for (std::size_t i = 0; i < t.rows.size(); i += 7) {
    EXPECT_NEAR(t.rows[i][index(t, "/forceset/SOL_r/activation")], col(r, i, "SOL_r_a"), 1e-9);
    EXPECT_NEAR(t.rows[i][index(t, "/forceset/SOL_r/normalized_fiber_length")], col(r, i, "SOL_r_lCE_norm"), 1e-9);
    EXPECT_NEAR(t.rows[i][index(t, "/forceset/SOL_r/fiber_length")], 0.04 * col(r, i, "SOL_r_lCE_norm"), 1e-9);
    EXPECT_NEAR(t.rows[i][index(t, "/forceset/VAS_l/tendon_force")], col(r, i, "VAS_l_F_N"), 1e-6 * (1 + col(r, i, "VAS_l_F_N")));
    EXPECT_NEAR(t.rows[i][index(t, "/forceset/RF_l/activation")], col(r, i, "RF_l_a"), 1e-9);
  }
  EXPECT_THROW(writeOpenSimFile(r, "trc", path), InputError);
}

/** The numbers of a named DataArray in a .vtp (the first one with that name after `after`). */
std::vector<double> vtpArray(const std::string& text, const std::string& name, const std::string& after = "") {
  std::size_t from = after.empty() ? 0 : text.find(after);
  const std::size_t a = text.find("Name=\"" + name + "\"", from);
  if (a == std::string::npos) return {};
  const std::size_t s = text.find('>', a) + 1, e = text.find("</DataArray>", s);
  std::istringstream in(text.substr(s, e - s));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST_F(RenderExport, VtpSeriesReadsBackWithPosesAndMuscleData) {
  const GaitResult r = load();
  const std::string d = outDir("vtp");
  EXPECT_EQ(writeVtpSeries(r, d + "/walk.pvd", 2), 31);
  const std::string pvd = read(d + "/walk.pvd");
  const std::regex ds("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<std::pair<double, std::string>> sets;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), ds); it != std::sregex_iterator(); ++it)
    sets.push_back({std::stod((*it)[1]), (*it)[2]});
  ASSERT_EQ(sets.size(), 31u);
  EXPECT_NEAR(sets[5].first, r.table.at(10, 0), 1e-9);
  const std::string frame = read(d + "/" + sets[5].second);
  // 7 segment polylines + 16 MTU lines, 4 contact-point vertices.
  EXPECT_NE(frame.find("NumberOfVerts=\"4\" NumberOfLines=\"23\""), std::string::npos);
  const std::size_t p0 = frame.find("<Points>");
  const std::size_t s = frame.find('>', frame.find("<DataArray", p0)) + 1;
  std::istringstream in(frame.substr(s, frame.find("</DataArray>", s) - s));
  std::vector<double> xyz;
  for (double x; in >> x;) xyz.push_back(x);
  // First point: the HAT origin, i.e. the hip point (pelvis_tx, pelvis_ty).
  ASSERT_GE(xyz.size(), 3u);
  EXPECT_NEAR(xyz[0], col(r, 10, "pelvis_tx_m"), 1e-7);
  EXPECT_NEAR(xyz[1], col(r, 10, "pelvis_ty_m"), 1e-7);
  // The same frame from the poser: every point matches.
  GaitPoser poser(r);
  const BodyPose pose = poser.poseOfRow(10);
  EXPECT_EQ(frame, vtpOfPose(pose));
  // MTU activation point data: the last 32 points are the 16 MTU end pairs, in model order.
  const auto act = vtpArray(frame, "activation");
  ASSERT_EQ(act.size() * 3, xyz.size());
  const std::vector<std::string> order = {"SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL", "RF"};
  for (std::size_t k = 0; k < 16; ++k) {
    const std::string name = order[k % 8] + (k < 8 ? "_r" : "_l");
    EXPECT_NEAR(act[act.size() - 32 + 2 * k], col(r, 10, name + "_a"), 1e-8) << name;
  }
  const auto force = vtpArray(frame, "force_N");
  EXPECT_NEAR(force[force.size() - 32], col(r, 10, "SOL_r_F_N"), 1e-6 * (1 + col(r, 10, "SOL_r_F_N")));
  // Segment lengths: thigh 0.5 m from hip to knee.
  const auto& thigh = pose.segments[1];
  EXPECT_EQ(thigh.body, "thigh_r");
  EXPECT_NEAR((thigh.points[1] - thigh.points[0]).norm(), 0.5, 1e-9);
}

TEST(ResultTouchDowns, FromVerticalGrf) {
  GaitResult r;
  r.model = loadModelDescription(src("models/gh2010_walker.yaml"));
  r.table = CsvTable({"time_s", "grf_r_y_N"});
  for (int i = 0; i <= 300; ++i) {
    const int phase = i % 100;   // 0.01 s steps: strikes at 0.2, 1.2, 2.2 s
    r.table.addRow({i * 0.01, phase >= 20 && phase < 80 ? 700.0 : 0.0});
  }
  // One detector (simulation/HeelStrikes.h): the 20 N crossing is interpolated between the samples at
  // 0.19 s (0 N) and 0.20 s (700 N), as for the gait cycles of the validation report.
  const double late = 0.01 * 20.0 / 700.0 - 0.01;
  const auto td = findTouchDowns(r, 0);
  ASSERT_EQ(td.size(), 3u);
  EXPECT_NEAR(td[0], 0.2 + late, 1e-9);
  EXPECT_NEAR(td[2], 2.2 + late, 1e-9);
  const auto c = lastGaitCycle(r, 0);
  EXPECT_NEAR(c.first, 1.2 + late, 1e-9);
  EXPECT_NEAR(c.second, 2.2 + late, 1e-9);
  EXPECT_TRUE(findTouchDowns(r, 1).empty());  // no grf_l column
}

TEST_F(RenderExport, PlanarModelPosesStayInItsPlane) {
  const GaitResult r = load();
  ASSERT_GE(r.findColumn("com_z_m"), 0);
  ASSERT_GE(r.findColumn("grf_r_z_N"), 0);
  GaitPoser poser(r);
  EXPECT_TRUE(poser.separatesLegs());  // both hips at z = 0
  for (std::size_t row : {0u, 25u, 60u}) {
    const BodyPose p = poser.poseOfRow(row);
    for (const auto& s : p.segments)
      for (const auto& x : s.points) EXPECT_EQ(x[2], 0.0) << s.body;
    for (const auto& c : p.contacts) EXPECT_EQ(c.position[2], 0.0) << c.name;
    for (const auto& m : p.mtus) EXPECT_EQ(m.origin[2], 0.0) << m.name;
    for (const auto& g : p.grfs) EXPECT_EQ(g.force_N[2], 0.0);
    EXPECT_EQ(p.com[2], 0.0);
    EXPECT_NEAR(p.com[0], col(r, row, "com_x_m"), 1e-12);
  }
  // The drawing aid of the renderer: legs at z = ±0.1 m, MTUs 4 cm towards the side camera.
  PoserOptions po;
  po.leg_separation_m = 0.2;
  po.mtu_z_offset_m = 0.04;
  GaitPoser apart(r, po);
  const BodyPose p = apart.poseOfRow(10);
  for (const auto& s : p.segments)
    for (const auto& x : s.points) EXPECT_EQ(x[2], s.leg < 0 ? 0.0 : s.leg == 0 ? 0.1 : -0.1) << s.body;
  for (const auto& m : p.mtus) {
    EXPECT_NEAR(m.origin[2], (m.leg == 0 ? 0.1 : -0.1) + 0.04, 1e-15) << m.name;
    EXPECT_NEAR(m.insertion[2], (m.leg == 0 ? 0.1 : -0.1) + 0.04, 1e-15) << m.name;
  }
}

TEST_F(RenderExport, GroundReactionsFileHasForcesAndThreeDPoints) {
  const GaitResult r = load();
  const std::string path = outDir("grf") + "/walk_grf.mot";
  writeOpenSimFile(r, "grf", path);
  const OpenSimTable t = parseOpenSimStorage(read(path), path);
  ASSERT_EQ(t.columns.size(), 1u + 2u * 9u);
  EXPECT_EQ(t.columns[1], "r_ground_force_vx");
  EXPECT_EQ(t.columns[6], "r_ground_force_pz");
  EXPECT_EQ(t.columns[18], "l_ground_torque_z");
  ASSERT_EQ(t.rows.size(), r.table.rows());
  GaitPoser poser(r);
  for (std::size_t i = 0; i < t.rows.size(); i += 5) {
    const BodyPose p = poser.poseOfRow(i);
    for (int leg = 0; leg < 2; ++leg) {
      const std::string s = leg == 0 ? "_r" : "_l", n = leg == 0 ? "r" : "l";
      const double tol = 1e-6 * (1 + std::abs(col(r, i, "grf" + s + "_y_N")));
      EXPECT_NEAR(t.rows[i][index(t, n + "_ground_force_vx")], col(r, i, "grf" + s + "_x_N"), tol);
      EXPECT_NEAR(t.rows[i][index(t, n + "_ground_force_vy")], col(r, i, "grf" + s + "_y_N"), tol);
      EXPECT_NEAR(t.rows[i][index(t, n + "_ground_force_vz")], col(r, i, "grf" + s + "_z_N"), tol);
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(t.rows[i][index(t, n + "_ground_force_p" + "xyz"[a])], p.grfs[leg].point[a], 1e-9);
    }
  }
}

/** The shipped walker with its hips 0.1 m apart in z (thigh_r at z = +0.1, thigh_l at −0.1 in the HAT frame),
 *  written next to the test output; the pins still turn about z. */
std::string walkerWithHipsApart() {
  std::string text = read(src("models/gh2010_walker.yaml"));
  text.replace(text.find("set: muscles/gh2010.yaml"), 24, "set: " + src("models/muscles/gh2010.yaml"));
  for (const char* leg : {"thigh_r", "thigh_l"}) {
    const std::string key = std::string("  - name: ") + leg + "\n    parent: hat\n    mobilizer: pin";
    const std::size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos) << leg;
    text.insert(at + key.size(), std::string("\n    parent_frame: {position_m: [0, 0, ") +
                                     (leg == std::string("thigh_r") ? "0.1" : "-0.1") + "]}");
  }
  const std::string path = outDir("hips_apart") + "/model.yaml";
  writeFileAtomically(path, text);
  return path;
}

TEST(RenderExport3D, PosesAndExportsUseTheModelsZ) {
  GaitResult r;
  r.model = loadModelDescription(walkerWithHipsApart());
  std::vector<std::string> cols = {"time_s"};
  for (const auto& c : r.model.coordinates) cols.push_back(columns::coordinate(c.name, c.rotational));
  for (const GroundAxis a : kGroundAxes) cols.push_back(columns::comPosition(a));
  for (const GroundAxis a : kGroundAxes) cols.push_back(columns::grf("_r", a));
  r.table = CsvTable(cols);
  // Standing straight with the hip point 1.02 m up; the right foot pushed sideways (30 N in z).
  std::vector<double> row = {0.0};
  for (const auto& c : r.model.coordinates)
    row.push_back(c.name == "pelvis_ty"                 ? 1.02
                  : c.name.rfind("ankle", 0) == 0       ? 90.0    // neutral
                  : c.name.rfind("hip", 0) == 0 || c.name.rfind("knee", 0) == 0 ? 180.0  // straight
                                                        : 0.0);  // trunk upright, pelvis_tx 0
  row.insert(row.end(), {0.01, 1.1, 0.003, 5.0, 700.0, 30.0});
  r.table.addRow(row);
  row[0] = 0.01;
  r.table.addRow(row);

  PoserOptions po;
  po.leg_separation_m = 0.2;  // ignored: the legs are apart already
  po.mtu_z_offset_m = 0.04;
  GaitPoser poser(r, po);
  EXPECT_FALSE(poser.separatesLegs());
  const BodyPose p = poser.poseOfRow(0);
  for (const auto& s : p.segments) {
    if (s.leg < 0) continue;
    for (const auto& x : s.points) EXPECT_NEAR(x[2], s.leg == 0 ? 0.1 : -0.1, 1e-12) << s.body;
  }
  for (const auto& c : p.contacts) EXPECT_NEAR(c.position[2], c.leg == 0 ? 0.1 : -0.1, 1e-12) << c.name;
  // HFL, GLU, HAM, RF start on the HAT at their hip's z; the +z drawing aid (mtu_z_offset_m) is for planar
  // models only.
  for (const auto& m : p.mtus) {
    EXPECT_NEAR(m.origin[2], m.leg == 0 ? 0.1 : -0.1, 1e-12) << m.name;
    EXPECT_NEAR(m.insertion[2], m.leg == 0 ? 0.1 : -0.1, 1e-12) << m.name;
  }
  EXPECT_NEAR(p.grfs[0].force_N[2], 30.0, 1e-12);
  EXPECT_NEAR(p.grfs[0].point[2], 0.1, 1e-12);
  EXPECT_NEAR(p.com[2], 0.003, 1e-12);  // com_z_m
  // Exports: the .vtp points and the ground-reaction file carry the same z.
  const std::string vtp = vtpOfPose(GaitPoser(r).poseOfRow(0));
  EXPECT_NE(vtp.find(" 0.1 "), std::string::npos);
  const OpenSimTable g = openSimGroundReactions(r);
  EXPECT_NEAR(g.rows[0][index(g, "r_ground_force_vz")], 30.0, 1e-12);
  EXPECT_NEAR(g.rows[0][index(g, "r_ground_force_pz")], 0.1, 1e-12);
  EXPECT_NEAR(g.rows[0][index(g, "l_ground_force_pz")], -0.1, 1e-12);
  EXPECT_EQ(g.rows[0][index(g, "l_ground_force_vz")], 0.0);  // no grf_l columns: zero force
}

TEST(MuscleAnchors, EveryGh2010TypeHasAnchors) {
  for (const char* t : {"SOL", "TA", "GAS", "VAS", "HAM", "GLU", "HFL", "RF"}) EXPECT_NE(findMuscleAnchor(t), nullptr) << t;
  EXPECT_EQ(findMuscleAnchor("XYZ"), nullptr);
}

#ifdef BIOLOCO_WITH_VTK
TEST(RenderDisplay, MissingDisplayIsAClearError) {
  const char* d = std::getenv("DISPLAY");
  const std::string saved = d ? d : "";
  unsetenv("DISPLAY");
  try {
    requireDisplay();
    ADD_FAILURE() << "requireDisplay() accepted an unset DISPLAY";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run -a"), std::string::npos) << e.what();
  }
  setenv("DISPLAY", ":987", 1);  // no such server
  EXPECT_THROW(requireDisplay(), std::runtime_error);
  if (d) setenv("DISPLAY", saved.c_str(), 1);
  else unsetenv("DISPLAY");
}

/** Pixels in the band |x − w/2| ≤ 20, upper half of the image, that are trunk grey (the background is bluish
 *  and lighter). */
int trunkPixels(const RgbImage& img) {
  int n = 0;
  for (int y = img.height / 2; y < img.height; ++y)
    for (int x = img.width / 2 - 20; x <= img.width / 2 + 20; ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] < 190 && std::abs(int(p[0]) - int(p[2])) < 14) ++n;
    }
  return n;
}

TEST_F(RenderExport, FramesUnderADisplayShowTheBody) {
  if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))
    GTEST_SKIP() << "DISPLAY is unset: rendering needs an X server (run the suite under xvfb-run -a)";
  const GaitResult r = load();
  const std::string d = outDir("frames");
  RenderOptions o;
  o.width = 320, o.height = 240, o.fps = 10, o.end_s = 0.2;
  o.camera = CameraMode::Follow;
  const RenderStats s = renderFrames(r, d, o);
  EXPECT_EQ(s.frames, 3);
  for (int k = 0; k < 3; ++k) {
    const RgbImage img = readPng(d + "/frame_0000" + std::to_string(k) + ".png");
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    // The follow camera centres the COM: the trunk rises above the image centre.
    EXPECT_GT(trunkPixels(img), 300) << "frame " << k;
  }
  EXPECT_FALSE(fs::exists(d + "/frame_00003.png"));
  // Negative control: the same view without the walker has no trunk-grey pixels there.
  SceneOptions so;
  so.width = 320, so.height = 240, so.color_bar = false, so.time_label = false;
  GaitScene empty(so);
  GaitPoser poser(r);
  empty.setCamera(CameraMode::Follow, poser.poseAt(0).com, 0, 1);
  RgbImage bg;
  bg.width = 320, bg.height = 240, bg.rgb = empty.captureRgb();
  EXPECT_LT(trunkPixels(bg), 10);
  // The movie writer and the filmstrip produce files.
  const RenderStats m = renderMovie(r, d + "/walk.ogv", o);
  EXPECT_EQ(m.frames, 3);
  EXPECT_GT(fs::file_size(d + "/walk.ogv"), 1000u);
  EXPECT_EQ(read(d + "/walk.ogv").substr(0, 4), "OggS");
  FilmstripOptions f;
  f.poses = 4, f.width = 640, f.height = 200;
  renderFilmstrip(r, d + "/film.png", f);
  const RgbImage film = readPng(d + "/film.png");
  EXPECT_EQ(film.width, 640);
  EXPECT_EQ(film.height, 200);
}
#endif

}  // namespace
}  // namespace bioloco
