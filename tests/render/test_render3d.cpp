// The 3D humanoid in pictures and exports: drawing volumes sized from the model, sides, MTU anchors on its
// shorter segments, the cameras, the filmstrip of a run without a gait cycle, and the .mot under OpenSim's names.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "bioloco/core/Units.h"
#include "bioloco/export/GaitCycle.h"
#include "bioloco/export/GaitPoser.h"
#include "bioloco/export/OpenSimExport.h"
#include "bioloco/export/SegmentShapes.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/ResultColumns.h"
#include "bioloco/simulation/ResultSummary.h"
#ifdef BIOLOCO_WITH_VTK
#include "bioloco/render/CameraPlacement.h"
#include "bioloco/render/GaitRendering.h"
#include "bioloco/render/GaitScene.h"
#include "bioloco/render/PngImage.h"
#endif

#include "../support/TestFiles.h"

namespace bioloco {
namespace {

using Kind = SegmentShape::Kind;
std::string src(const std::string& rel) { return test::sourcePath(rel); }
SimTK::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/** 0.3 s of the humanoid standing under its PD servos, written like `bioloco simulate --out` does (once). */
class Humanoid3dRecord : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::freshSuiteOutputDir("render3d/stand");
    const std::string model = src("models/humanoid3d.yaml"), controller = src("models/controllers/humanoid3d_stand_pd.yaml");
    const GaitSimulation sim(model, controller);
    SimulationOptions o;
    o.duration_s = 0.3;
    o.record_interval_s = 0.01;
    CsvTable ts(sim.timeSeriesColumns());
    const SimulationSummary s = sim.run(o, &ts);
    writeResultFolder(dir_, &ts, makeResultSummary(s, model, controller, o));
  }
  static GaitResult load() { return loadGaitResult(dir_); }
  static std::string dir_;
};
std::string Humanoid3dRecord::dir_;

TEST(SegmentShapes, EveryHumanoidBodyGetsAVolumeSizedFromTheModel) {
  const ModelDescription d = loadModelDescription(src("models/humanoid3d.yaml"));
  const auto shapes = segmentShapes(d);
  ASSERT_EQ(shapes.size(), d.bodies.size());
  std::map<std::string, SegmentShape> by;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_GT(shapes[i].volume_m3(), 1e-5) << d.bodies[i].name;
    for (int k = 0; k < 3; ++k) EXPECT_GT(shapes[i].half_size_m[k], 0.005) << d.bodies[i].name;
    by[d.bodies[i].name] = shapes[i];
  }
  for (const char* s : {"_r", "_l"}) {
    for (const char* b : {"thigh", "shank", "upper_arm", "lower_arm"}) EXPECT_EQ(by[b + std::string(s)].kind, Kind::Capsule) << b << s;
    for (const char* b : {"foot", "toes"}) EXPECT_EQ(by[b + std::string(s)].kind, Kind::Box) << b << s;
    EXPECT_EQ(by["hand" + std::string(s)].kind, Kind::Ellipsoid);
  }
  for (const char* b : {"pelvis", "trunk", "head"}) EXPECT_EQ(by[b].kind, Kind::Ellipsoid) << b;

  // Thigh: a capsule from the hip to the knee (0.396 m) whose volume is the thigh's mass at 1 000 kg/m^3.
  const auto& thigh = by["thigh_r"];
  const SimTK::Vec3 knee = vec(d.findBody("shank_r")->parent_frame.position_m);
  EXPECT_NEAR(2 * thigh.half_size_m[1], knee.norm(), 1e-12);
  EXPECT_NEAR((thigh.frame.p() - 0.5 * knee).norm(), 0, 1e-12);
  EXPECT_NEAR(thigh.volume_m3(), d.findBody("thigh_r")->mass_kg / kDrawingDensity_kg_per_m3, 1e-9);
  EXPECT_NEAR(std::abs(~thigh.frame.R().y() * knee.normalize()), 1.0, 1e-12);   // its axis runs hip -> knee
  // Trunk: from the back joint to the neck, as wide as the shoulders.
  const auto& trunk = by["trunk"];
  EXPECT_GE(trunk.half_size_m[2], 0.16471 - 1e-12);
  EXPECT_GE(trunk.half_size_m[1], 0.5 * (0.22271 + 0.28816));
  // Foot: the box holds every contact sphere of the foot.
  const auto& foot = by["foot_r"];
  for (const auto& cp : d.contact_points) {
    if (cp.body != "foot_r") continue;
    const SimTK::Vec3 rel = vec(cp.position_m) - foot.frame.p();
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(rel[k]) + cp.radius_m, foot.half_size_m[k] + 1e-12) << cp.name;
  }
  // Head: a sphere (its COM is 9.5 cm from the neck) that reaches the neck joint.
  const auto& head = by["head"];
  EXPECT_NEAR(head.half_size_m[0], head.half_size_m[1], 1e-12);
  EXPECT_NEAR(head.half_size_m[1], vec(d.findBody("head")->com_m).norm(), 1e-12);
}

TEST(SegmentShapes, PlanarWalkerHatIsACapsuleUpFromTheHip) {
  const ModelDescription d = loadModelDescription(src("models/gh2010_walker.yaml"));
  const auto shapes = segmentShapes(d);
  ASSERT_EQ(d.bodies[0].name, "hat");
  EXPECT_EQ(shapes[0].kind, Kind::Capsule);
  EXPECT_NEAR(shapes[0].frame.p()[1], d.bodies[0].com_m[1], 1e-12);
  EXPECT_NEAR(shapes[0].half_size_m[1], std::abs(d.bodies[0].com_m[1]), 1e-12);   // hip to twice the COM
  EXPECT_NEAR(shapes[0].volume_m3(), d.bodies[0].mass_kg / kDrawingDensity_kg_per_m3, 1e-9);
  // The planar foot (contact points without radius on one line) still gets a box with its sole on them.
  for (std::size_t i = 0; i < d.bodies.size(); ++i)
    if (d.bodies[i].name == "foot_r") {
      EXPECT_EQ(shapes[i].kind, Kind::Box);
      EXPECT_NEAR(shapes[i].frame.p()[1] - shapes[i].half_size_m[1], 0.0, 1e-12);
      EXPECT_GT(shapes[i].half_size_m[2], 0.02);
    }
}

TEST_F(Humanoid3dRecord, PosesHaveOneSidedVolumePerBodyAndMusclesOnTheirSegments) {
  const GaitResult r = load();
  PoserOptions po;
  po.leg_separation_m = 0.2;   // ignored: the hips are apart
  po.mtu_z_offset_m = 0.04;    // ignored likewise
  GaitPoser poser(r, po);
  EXPECT_FALSE(poser.separatesLegs());
  const BodyPose p = poser.poseOfRow(0);
  ASSERT_EQ(p.segments.size(), r.model.bodies.size());
  std::map<std::string, const PoseSegment*> by;
  for (const auto& s : p.segments) by[s.body] = &s;
  for (const char* b : {"pelvis", "trunk", "head"}) EXPECT_EQ(by.at(b)->side, -1) << b;
  EXPECT_TRUE(by.at("pelvis")->root);
  for (const char* b : {"upper_arm", "lower_arm", "hand", "thigh", "shank", "foot", "toes"}) {
    EXPECT_EQ(by.at(b + std::string("_r"))->side, 0) << b;
    EXPECT_EQ(by.at(b + std::string("_l"))->side, 1) << b;
    // Right (+z) and left (-z) of the pelvis, mirror images in the standing pose.
    const SimTK::Vec3 cr = by.at(b + std::string("_r"))->shape.frame.p(), cl = by.at(b + std::string("_l"))->shape.frame.p();
    EXPECT_GT(cr[2] - p.pelvis[2], 0.03) << b;
    EXPECT_NEAR(cr[2] - p.pelvis[2], -(cl[2] - p.pelvis[2]), 2e-3) << b;
  }
  // The trunk's proximal joint is the back joint on the pelvis, not the trunk's origin (its COM).
  bool back = false;
  for (const auto& j : p.joints)
    if (j.name == "trunk") {
      back = true;
      EXPECT_NEAR(j.position[1] - p.pelvis[1], 0.0815, 5e-3);
      EXPECT_NEAR((by.at("trunk")->points.front() - j.position).norm(), 0, 1e-12);
    }
  EXPECT_TRUE(back);
  // MTU lines lie in their leg (no +z drawing aid on a 3D model); the GAS origin sits on the 0.396 m thigh.
  ASSERT_EQ(p.mtus.size(), 16u);
  for (const auto& m : p.mtus) {
    const SimTK::Vec3 hip = m.leg == 0 ? by.at("thigh_r")->points.front() : by.at("thigh_l")->points.front();
    EXPECT_NEAR(m.origin[2], hip[2], 0.02) << m.name;
    if (m.name.rfind("GAS", 0) == 0) {
      const SimTK::Vec3 knee = m.leg == 0 ? by.at("shank_r")->points.front() : by.at("shank_l")->points.front();
      EXPECT_GT(m.origin[1], knee[1]) << m.name;
      EXPECT_LT(m.origin[1], hip[1]) << m.name;
    }
  }
  ASSERT_EQ(p.grfs.size(), 2u);
  EXPECT_GT(p.grfs[0].force_N[1], 100.0);   // standing on both feet
  EXPECT_GT(p.grfs[1].force_N[1], 100.0);
}

TEST_F(Humanoid3dRecord, MotHasAll36CoordinatesUnderOpenSimNames) {
  const GaitResult r = load();
  const OpenSimTable t = openSimCoordinates(r);
  const std::vector<std::string> expected = {
      "time", "pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz",
      "lumbar_extension", "lumbar_bending", "lumbar_rotation", "neck_extension", "neck_bending", "neck_rotation",
      "arm_flex_r", "arm_add_r", "arm_rot_r", "elbow_flex_r", "pro_sup_r",
      "arm_flex_l", "arm_add_l", "arm_rot_l", "elbow_flex_l", "pro_sup_l",
      "hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r", "ankle_angle_r", "subtalar_angle_r",
      "mtp_angle_r",
      "hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l", "ankle_angle_l", "subtalar_angle_l",
      "mtp_angle_l"};
  EXPECT_EQ(t.columns, expected);
  EXPECT_TRUE(t.in_degrees);
  ASSERT_EQ(t.rows.size(), r.table.rows());
  auto at = [&](std::size_t row, const std::string& name) {
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] == name) return t.rows[row][c];
    ADD_FAILURE() << name;
    return 0.0;
  };
  auto rec = [&](std::size_t row, const std::string& col) { return r.table.at(row, r.table.column(col)); };
  for (std::size_t i = 0; i < t.rows.size(); i += 3) {
    EXPECT_NEAR(at(i, "pelvis_ty"), rec(i, "pelvis_ty_m"), 1e-12);
    for (const std::string s : {"_r", "_l"}) {
      EXPECT_NEAR(at(i, "hip_flexion" + s), 180 - rec(i, "hip" + s + "_deg"), 1e-9);
      EXPECT_NEAR(at(i, "knee_angle" + s), rec(i, "knee" + s + "_deg") - 180, 1e-9);
      EXPECT_NEAR(at(i, "ankle_angle" + s), 90 - rec(i, "ankle" + s + "_deg"), 1e-9);
      EXPECT_NEAR(at(i, "subtalar_angle" + s), rec(i, "subtalar" + s + "_deg"), 1e-12);
      EXPECT_NEAR(at(i, "arm_flex" + s), rec(i, "arm_flex" + s + "_deg"), 1e-12);
    }
    EXPECT_NEAR(at(i, "neck_rotation"), rec(i, "neck_rotation_deg"), 1e-12);
    // The pelvis angles rebuild the recorded root orientation (body-fixed Z-X-Y).
    const SimTK::Rotation R(SimTK::Quaternion(rec(i, "root_qw"), rec(i, "root_qx"), rec(i, "root_qy"), rec(i, "root_qz")));
    SimTK::Rotation back;
    back.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, at(i, "pelvis_tilt") * kRadPerDeg,
                                             SimTK::ZAxis, at(i, "pelvis_list") * kRadPerDeg, SimTK::XAxis,
                                             at(i, "pelvis_rotation") * kRadPerDeg, SimTK::YAxis);
    EXPECT_LT((~R * back).convertRotationToAngleAxis()[0], 1e-9) << "row " << i;
  }
  EXPECT_LT(at(0, "knee_angle_r"), -4.0);   // knees at 175 deg: 5 deg of flexion, negative in OpenSim
}

TEST_F(Humanoid3dRecord, AStandingRunHasNoGaitCycleSoPosesSpanTheRun) {
  const GaitResult r = load();
  EXPECT_LT(findTouchDowns(r, 0).size(), 2u);
  const PoseTimes t = filmstripPoseTimes(r, 0, 4);
  EXPECT_FALSE(t.gait_cycle);
  ASSERT_EQ(t.times_s.size(), 4u);
  EXPECT_DOUBLE_EQ(t.times_s.front(), r.startTime());
  EXPECT_DOUBLE_EQ(t.times_s.back(), r.endTime());
  EXPECT_NEAR(t.times_s[1] - t.times_s[0], (r.endTime() - r.startTime()) / 3, 1e-12);
  EXPECT_EQ(filmstripPoseTimes(r, 0, 1).times_s, std::vector<double>{r.endTime()});
}

TEST(FilmstripPoseTimes, AWalkShowsItsLastGaitCycle) {
  GaitResult r;
  r.model = loadModelDescription(src("models/gh2010_walker.yaml"));
  r.table = CsvTable({"time_s", "grf_r_y_N"});
  for (int i = 0; i <= 300; ++i) r.table.addRow({i * 0.01, i % 100 >= 20 && i % 100 < 80 ? 700.0 : 0.0});
  const PoseTimes t = filmstripPoseTimes(r, 0, 5);
  EXPECT_TRUE(t.gait_cycle);
  EXPECT_NEAR(t.end_s - t.start_s, 1.0, 1e-9);   // strikes 1 s apart
  ASSERT_EQ(t.times_s.size(), 5u);
  EXPECT_DOUBLE_EQ(t.times_s[0], t.start_s);
  EXPECT_NEAR(t.times_s[4], t.start_s + 0.8, 1e-12);   // the cycle's end is the next cycle's start
}

#ifdef BIOLOCO_WITH_VTK
TEST(CameraPlacement, FrontLooksBackAlongTheWalkingDirectionSideAcrossIt) {
  const SimTK::Vec3 com(2.0, 0.95, 0.1), x(1, 0, 0), z(0, 0, 1);
  const CameraPlacement front = placeCamera(CameraMode::Front, com, 0, 0, 16.0 / 9);
  const SimTK::Vec3 df = front.direction();
  SimTK::Vec3 hf(df[0], 0, df[2]);
  hf = hf.normalize();
  EXPECT_NEAR(~hf * x, -1.0, 1e-12);      // horizontally along -x: the frontal plane's normal is the walking direction
  EXPECT_GT(front.position[0], com[0] + 3.0);
  EXPECT_NEAR(front.focal_point[2], com[2], 1e-12);
  for (const CameraMode m : {CameraMode::Side, CameraMode::Follow}) {
    const CameraPlacement side = placeCamera(m, com, 1.0, 3.0, 16.0 / 9);
    const SimTK::Vec3 ds = side.direction();
    EXPECT_NEAR(ds[0], 0.0, 1e-12) << cameraModeName(m);   // normal to the walking direction
    EXPECT_LT(ds[2], -0.95) << cameraModeName(m);          // from the walker's right
  }
  // Filmstrips: orthographic, framing the row of poses.
  const CameraPlacement strip = placeCamera(CameraMode::Front, SimTK::Vec3(0, 0, -2.6), -5.45, 0.2, 4.0, true);
  EXPECT_GT(strip.parallel_half_height_m, 0.9);
  EXPECT_NEAR(strip.focal_point[2], -2.625, 1e-12);
  EXPECT_EQ(placeCamera(CameraMode::Follow, com, 0, 0, 2.0).parallel_half_height_m, 0.0);
}

bool haveDisplay() { return std::getenv("DISPLAY") && *std::getenv("DISPLAY"); }

TEST_F(Humanoid3dRecord, SceneHasOneVolumeActorPerBodyAndAFrontView) {
  if (!haveDisplay()) GTEST_SKIP() << "DISPLAY is unset: rendering needs an X server (run the suite under xvfb-run -a)";
  const GaitResult r = load();
  GaitPoser poser(r);
  const BodyPose p = poser.poseOfRow(0);
  SceneOptions so;
  so.width = 320, so.height = 240, so.viewports = 2;
  GaitScene scene(so);
  scene.addPose(p);
  scene.setCamera(CameraMode::Follow, p.com, 0, 0, 0);
  scene.setCamera(CameraMode::Front, p.com, 0, 0, 1);
  const auto segs = scene.segments();
  ASSERT_EQ(segs.size(), r.model.bodies.size());   // 17: one actor per body
  std::map<std::string, SceneSegment> by;
  for (const auto& s : segs) {
    EXPECT_EQ(by.count(s.body), 0u) << s.body;
    by[s.body] = s;
    for (int k = 0; k < 3; ++k) EXPECT_GT(s.bounds[2 * k + 1] - s.bounds[2 * k], 0.01) << s.body << " axis " << k;
  }
  for (const char* b : {"pelvis", "trunk", "head", "upper_arm_r", "upper_arm_l", "lower_arm_r", "lower_arm_l", "hand_r",
                        "hand_l", "thigh_r", "thigh_l", "shank_r", "shank_l", "foot_r", "foot_l"})
    EXPECT_EQ(by.count(b), 1u) << b;
  // Both arms hang beside the trunk, on their own side; sides differ in shade; head, trunk, pelvis each their own.
  EXPECT_GT(by["upper_arm_r"].bounds[5], by["trunk"].bounds[5] - 0.05);
  EXPECT_LT(by["upper_arm_l"].bounds[4], by["trunk"].bounds[4] + 0.05);
  EXPECT_GT((by["upper_arm_r"].rgb - by["upper_arm_l"].rgb).norm(), 0.2);
  EXPECT_GT((by["thigh_r"].rgb - by["thigh_l"].rgb).norm(), 0.2);
  EXPECT_GT((by["trunk"].rgb - by["head"].rgb).norm(), 0.05);
  EXPECT_GT((by["trunk"].rgb - by["pelvis"].rgb).norm(), 0.05);
  EXPECT_GT(by["head"].bounds[2], by["trunk"].bounds[2]);
  EXPECT_EQ(by["thigh_r"].kind, SegmentShape::Kind::Capsule);
  // The actor holds the shape's size: the thigh's bounds span its capsule's length (nearly vertical standing).
  double thigh_length = 0;
  for (const auto& s : p.segments)
    if (s.body == "thigh_r") thigh_length = s.shape.length_m();
  EXPECT_NEAR(by["thigh_r"].bounds[3] - by["thigh_r"].bounds[2], thigh_length, 0.03);
  // Viewport 1 looks from the front, viewport 0 from the side.
  const SimTK::Vec3 d1 = scene.camera(1).direction(), d0 = scene.camera(0).direction();
  EXPECT_LT(d1[0], -0.9);
  EXPECT_NEAR(d1[2], 0.0, 1e-9);
  EXPECT_LT(d0[2], -0.9);
  EXPECT_NEAR(d0[0], 0.0, 1e-9);
  const auto rgb = scene.captureRgb();
  EXPECT_EQ(rgb.size(), 320u * 240u * 3u);
}

TEST_F(Humanoid3dRecord, StandingFilmstripFallsBackToPosesOverTheRunInBothViews) {
  if (!haveDisplay()) GTEST_SKIP() << "DISPLAY is unset: rendering needs an X server (run the suite under xvfb-run -a)";
  const GaitResult r = load();
  const std::string d = test::freshOutputDir("render3d/film");
  FilmstripOptions f;
  f.poses = 3, f.width = 480, f.height = 160, f.view = RenderView::Both;
  const PoseTimes t = renderFilmstrip(r, d + "/film.png", f);
  EXPECT_FALSE(t.gait_cycle);
  EXPECT_DOUBLE_EQ(t.start_s, r.startTime());
  EXPECT_DOUBLE_EQ(t.end_s, r.endTime());
  const RgbImage img = readPng(d + "/film.png");
  EXPECT_EQ(img.width, 480);
  EXPECT_EQ(img.height, 320);   // side strip above the front strip
  // Frames of both views side by side.
  RenderOptions o;
  o.width = 320, o.height = 120, o.fps = 10, o.end_s = 0.1, o.view = RenderView::Both;
  EXPECT_EQ(renderFrames(r, d + "/frames", o).frames, 2);
  EXPECT_EQ(readPng(d + "/frames/frame_00001.png").width, 320);
  RenderView v;
  EXPECT_TRUE(parseRenderView("both", &v));
  EXPECT_EQ(v, RenderView::Both);
  EXPECT_FALSE(parseRenderView("top", &v));
}
#endif

}  // namespace
}  // namespace bioloco
