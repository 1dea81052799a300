// The paper's §4.4 out-of-plane and upper-body laws against hand values: the heading frame, heading-frame roll
// servos, the stance/swing measure switch of the coronal hip, SIMBICON's swing balance in the coronal plane, arm
// swing, and the reflex controller's d̃ and Θ measured in the pelvis heading frame.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../support/InputErrors.h"
#include "../support/TestFiles.h"
#include "bioloco/control/ArmSwing.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/control/HeadingFrame.h"
#include "bioloco/control/JointPdServo.h"
#include "bioloco/control/ReflexControllerComponent.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return test::sourcePath(rel); }
using test::writeFile;

SimTK::Vec3 ankleCentre(const GaitSimulation& sim, const SimTK::State& s, const std::string& coordinate) {
  const SimTK::MobilizedBody& b =
      sim.model().getMatter().getMobilizedBody(sim.model().getCoordinate(coordinate).mobilizedBodyIndex());
  return b.findStationLocationInGround(s, b.getDefaultOutboardFrame().p());
}

TEST(HeadingFrame, ForwardIsTheBodysXAxisOnTheGroundPlane) {
  const GaitSimulation sim(src("models/humanoid3d.yaml"), src("models/controllers/humanoid3d_stand_pd.yaml"));
  SimTK::State s = sim.model().defaultState();
  const SimTK::MobilizedBody& pelvis = sim.model().getRootBody();
  // Yawed 30° about +y, then pitched 0.4 rad about its own z: the x axis leaves the ground plane, its projection
  // keeps the heading (cos 30°, 0, −sin 30°).
  pelvis.setQToFitRotation(s, SimTK::Rotation(30 * kRadPerDeg, SimTK::YAxis) * SimTK::Rotation(0.4, SimTK::ZAxis));
  sim.model().getSystem().realize(s, SimTK::Stage::Position);
  const HeadingFrame h(pelvis.getMobilizedBodyIndex());
  const SimTK::Vec3 f = h.forward(sim.model().getMatter(), s);
  EXPECT_NEAR(f[0], std::cos(30 * kRadPerDeg), 1e-12);
  EXPECT_NEAR(f[1], 0.0, 1e-15);
  EXPECT_NEAR(f[2], -std::sin(30 * kRadPerDeg), 1e-12);
  // Components: forward, up, lateral ℓ = f × y.
  const SimTK::Vec3 v = HeadingFrame::express(f, SimTK::Vec3(1, 2, 3));
  EXPECT_NEAR(v[0], std::cos(30 * kRadPerDeg) * 1 - std::sin(30 * kRadPerDeg) * 3, 1e-12);
  EXPECT_EQ(v[1], 2.0);
  EXPECT_NEAR(v[2], std::sin(30 * kRadPerDeg) * 1 + std::cos(30 * kRadPerDeg) * 3, 1e-12);
  // Without a body: ground x, and the components are exactly x, y, z.
  const SimTK::Vec3 g = HeadingFrame().forward(sim.model().getMatter(), s);
  EXPECT_EQ(g, SimTK::Vec3(1, 0, 0));
  EXPECT_EQ(HeadingFrame::express(g, SimTK::Vec3(0.1, 0.2, 0.3)), SimTK::Vec3(0.1, 0.2, 0.3));
}

TEST(JointPdServoHeadingFrame, RollIsMeasuredAboutTheHeadingForwardAxis) {
  const std::string dir = test::freshOutputDir("heading_pd");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "h.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_adduction_r, global: {body: pelvis, axis: x, frame: heading}, kp_Nm_per_rad: 300, "
      "kd_Nms_per_rad: 30, target_deg: 0}\n"
      "      - {coordinate: hip_adduction_l, global: {body: pelvis, axis: x}, kp_Nm_per_rad: 300, "
      "kd_Nms_per_rad: 30, target_deg: 0}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  SimTK::State s = sim.model().defaultState();
  const SimTK::MobilizedBody& pelvis = sim.model().getRootBody();
  // Walking along −z (yaw 90°), rolled 0.2 rad about its own forward axis at 0.3 rad/s.
  const SimTK::Rotation yaw(SimTK::Pi / 2, SimTK::YAxis);
  pelvis.setQToFitRotation(s, yaw * SimTK::Rotation(0.2, SimTK::XAxis));
  pelvis.setUToFitAngularVelocity(s, yaw * SimTK::Vec3(0.3, 0, 0));
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  double rate = 0;
  EXPECT_NEAR(servo.measured(s, 0, &rate), 0.2, 1e-12);  // heading frame: the roll
  EXPECT_NEAR(rate, 0.3, 1e-12);
  EXPECT_NEAR(servo.torque(s, 0), 300 * (0 - 0.2) - 30 * 0.3, 1e-9);
  // The ground-frame servo sees that roll as a rotation about ground z: its roll about ground x is ~0.
  EXPECT_NEAR(servo.measured(s, 1, &rate), 0.0, 1e-12);
  EXPECT_NEAR(rate, 0.0, 1e-12);
}

// The §4.4 coronal swing hip: the thigh's roll in the heading frame, target θ_d0 − c_d·d − c_v·v with d and v the
// COM's lateral offset from the stance (left) ankle and its lateral velocity; no gait state machine in this
// composition, so the leg is always in swing.
TEST(JointPdServoSwingBalance, TheCoronalSwingHipFollowsSimbiconsLaw) {
  const std::string dir = test::freshOutputDir("swing_balance");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "b.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - coordinate: hip_adduction_r\n"
      "        global: {body: thigh_r, axis: x, sign: 1, frame: heading}\n"
      "        kp_Nm_per_rad: 1000\n        kd_Nms_per_rad: 40\n        target_deg: 2\n"
      "        swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}\n"
      "        leg: _r\n"
      "        stance: {kp_Nm_per_rad: 800, kd_Nms_per_rad: 30, target_deg: 0,\n"
      "                 global: {body: pelvis, axis: x, sign: -1, frame: heading}}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  const SimTK::SimbodyMatterSubsystem& matter = sim.model().getMatter();
  SimTK::State s = sim.model().defaultState();
  const SimTK::MobilizedBody& pelvis = sim.model().getRootBody();
  pelvis.setQToFitTranslation(s, SimTK::Vec3(0.3, 1.0, 0.04));
  pelvis.setUToFitLinearVelocity(s, SimTK::Vec3(1.2, 0, -0.15));
  sim.model().getCoordinate("hip_adduction_r").setAngle(matter, s, 0.1);
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 com = matter.calcSystemMassCenterLocationInGround(s);
  const SimTK::Vec3 vcom = matter.calcSystemMassCenterVelocityInGround(s);
  const double d = com[2] - ankleCentre(sim, s, "ankle_l")[2];  // heading = ground x here: lateral = z
  const double expectedTarget = 2 * kRadPerDeg - (0.5 * d + 0.2 * vcom[2]);
  EXPECT_NEAR(servo.target(s, 0), expectedTarget, 1e-12);
  // The thigh's roll: its y axis in ground.
  const SimTK::Vec3 y = matter.getMobilizedBody(sim.model().getBody("thigh_r").getMobilizedBodyIndex())
                            .getBodyRotation(s).y();
  double rate = 0;
  const double roll = servo.measured(s, 0, &rate);
  EXPECT_NEAR(roll, std::atan2(y[2], y[1]), 1e-12);
  EXPECT_NEAR(servo.torque(s, 0), 1000 * (expectedTarget - roll) - 40 * rate, 1e-9);
  // Positive gains are stabilizing: the COM moving faster to the right (+z) lowers the thigh's roll target, i.e.
  // swings the right foot further right; so does the COM further right of the stance ankle (the left leg abducted
  // moves that ankle to the left, −z).
  SimTK::State s2 = s;
  pelvis.setUToFitLinearVelocity(s2, SimTK::Vec3(1.2, 0, 0.35));
  sim.model().getSystem().realize(s2, SimTK::Stage::Velocity);
  EXPECT_NEAR(servo.target(s2, 0) - servo.target(s, 0), -0.2 * 0.5, 1e-9);
  SimTK::State s3 = s;
  sim.model().getCoordinate("hip_adduction_l").setAngle(matter, s3, -0.2);
  sim.model().getSystem().realize(s3, SimTK::Stage::Velocity);
  const double d3 = matter.calcSystemMassCenterLocationInGround(s3)[2] - ankleCentre(sim, s3, "ankle_l")[2];
  EXPECT_GT(d3, d + 0.05);
  EXPECT_NEAR(servo.target(s3, 0), 2 * kRadPerDeg - (0.5 * d3 + 0.2 * vcom[2]), 1e-9);
  EXPECT_LT(servo.target(s3, 0), servo.target(s, 0));
  // Its parameter table lists the balance gains.
  bool found = false;
  for (const ComponentParameter& p : servo.parameterTable())
    if (p.name == "servos.hip_adduction_r.swing_balance.c_d_rad_per_m") found = (p.value == 0.5);
  EXPECT_TRUE(found);
}

TEST(JointPdServoSwingBalance, TheStanceMeasureIsThePelvisWhileTheLegIsInStance) {
  const std::string dir = test::freshOutputDir("stance_measure");
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "m.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: reflex, file: " + walk + "}\n  - type: joint_pd\n"
      "    servos:\n"
      "      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, frame: heading}, kp_Nm_per_rad: 100,\n"
      "         kd_Nms_per_rad: 10, target_deg: 0, leg: _r,\n"
      "         stance: {kp_Nm_per_rad: 200, kd_Nms_per_rad: 20, target_deg: 1,\n"
      "                  global: {body: pelvis, axis: x, sign: -1, frame: heading}}}\n"
      "      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading},\n"
      "         kp_Nm_per_rad: 100, kd_Nms_per_rad: 10, target_deg: 0, leg: _l,\n"
      "         stance: {kp_Nm_per_rad: 200, kd_Nms_per_rad: 20, target_deg: 1,\n"
      "                  global: {body: pelvis, axis: x, sign: 1, frame: heading}}}\n"
      "initial_state:\n  pelvis_vx_mps: 0\n  joints_deg: {hip_r: 180, knee_r: 175, ankle_r: 83, hip_l: 180, "
      "knee_l: 175, ankle_l: 83}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(1));
  const GaitPhaseSource* phases = sim.controllers().gaitPhases();
  ASSERT_NE(phases, nullptr);
  SimTK::State s = sim.makeInitialState();
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  const SimTK::SimbodyMatterSubsystem& matter = sim.model().getMatter();
  auto roll = [&](const std::string& body, double* w) {
    const SimTK::MobilizedBody& b = matter.getMobilizedBody(sim.model().getBody(body).getMobilizedBodyIndex());
    const SimTK::Vec3 y = b.getBodyRotation(s).y();
    *w = b.getBodyAngularVelocity(s)[0];
    return std::atan2(y[2], y[1]);
  };
  int stanceLegs = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const bool stance = isStance(phases->phase(s, leg));
    stanceLegs += stance;
    double w = 0;
    const double sign = leg == 0 ? 1 : -1;
    const double expected = stance ? -sign * (200 * (1 * kRadPerDeg - roll("pelvis", &w)) - 20 * w)
                                   : sign * (100 * (0 - roll(leg == 0 ? "thigh_r" : "thigh_l", &w)) - 10 * w);
    EXPECT_NEAR(servo.torque(s, leg), expected, 1e-9) << "leg " << leg << (stance ? " (stance)" : " (swing)");
  }
  EXPECT_EQ(stanceLegs, 2);  // standing: both in stance (swing is checked without a state machine above)
}

// `stance: local: true`: a servo that aims a body in swing (here the swing thigh's heading) measures its own
// coordinate while its leg is in stance — the transverse hips of humanoid3d_walk_posture_stage2.yaml.
TEST(JointPdServoStanceMeasure, LocalInStanceMeasuresTheCoordinate) {
  const std::string dir = test::freshOutputDir("stance_local");
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "m.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: reflex, file: " + walk + "}\n  - type: joint_pd\n"
      "    servos:\n"
      "      - {coordinate: hip_rotation_r, global: {body: thigh_r, axis: y, sign: 1}, kp_Nm_per_rad: 100,\n"
      "         kd_Nms_per_rad: 10, target_deg: 0, leg: _r,\n"
      "         stance: {kp_Nm_per_rad: 200, kd_Nms_per_rad: 20, target_deg: 3, local: true}}\n"
      "initial_state:\n  pelvis_vx_mps: 0\n  joints_deg: {hip_r: 180, knee_r: 175, ankle_r: 83, hip_l: 180, "
      "knee_l: 175, ankle_l: 83}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(1));
  const GaitPhaseSource* phases = sim.controllers().gaitPhases();
  ASSERT_NE(phases, nullptr);
  SimTK::State s = sim.makeInitialState();
  const JointCoordinate& q = sim.model().getCoordinate("hip_rotation_r");
  q.setAngle(sim.model().getMatter(), s, 0.1);
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  ASSERT_TRUE(isStance(phases->phase(s, 0)));  // standing: the right leg is in stance
  const double w = q.angularVelocity(sim.model().getMatter(), s);
  EXPECT_NEAR(servo.torque(s, 0), 200 * (3 * kRadPerDeg - 0.1) - 20 * w, 1e-9);
  EXPECT_NEAR(servo.measured(s, 0), 0.1, 1e-12);

  const std::string both = writeFile(dir, "both.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_rotation_r, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0, leg: _r,\n"
      "         stance: {kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0, local: true,\n"
      "                  global: {body: pelvis, axis: y}}}\n");
  const std::string m = test::inputErrorOf([&] { loadControllerDescription(both); });
  EXPECT_NE(m.find("both.yaml:6:"), std::string::npos) << m;
  EXPECT_NE(m.find("local"), std::string::npos) << m;
}

TEST(JointPdServoSwingBalance, BadBalanceEntriesNameTheKey) {
  const std::string dir = test::freshOutputDir("swing_balance_bad");
  const std::string noLeg = writeFile(dir, "noleg.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x}, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1,\n"
      "         target_deg: 0, swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}}\n");
  const std::string m = test::inputErrorOf([&] { loadControllerDescription(noLeg); });
  EXPECT_NE(m.find("noleg.yaml:6:"), std::string::npos) << m;
  EXPECT_NE(m.find("swing_balance"), std::string::npos) << m;
  const std::string heading = writeFile(dir, "yaw.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_rotation_r, global: {body: pelvis, axis: y}, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1,\n"
      "         target_deg: 0, leg: _r, stance: {kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0},\n"
      "         swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}}\n");
  EXPECT_THROW(loadControllerDescription(heading), InputError);
  const std::string frame = writeFile(dir, "frame.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, frame: pelvis}, kp_Nm_per_rad: 1,\n"
      "         kd_Nms_per_rad: 1, target_deg: 0}\n");
  EXPECT_THROW(loadControllerDescription(frame), InputError);
}

TEST(ArmSwing, TargetsFollowThePapersFormula) {
  ArmSwingParameters p;
  p.alpha_arm = -0.25;
  p.theta_de_rad = 10 * kRadPerDeg;
  p.beta = -13.0 / 48;
  p.gamma = -13.0 / 96;
  // Same hip flexed 20°, other extended 10°: θ_s = −0.25 · 30° + β · 10° (rad).
  const ArmSwingTargets t = armSwingTargets(p, 20 * kRadPerDeg, -10 * kRadPerDeg);
  EXPECT_NEAR(t.shoulder_flexion_rad, (-0.25 * 30 - 13.0 / 48 * 10) * kRadPerDeg, 1e-15);
  EXPECT_NEAR(t.shoulder_rotation_rad, -13.0 / 96 * 10 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(t.elbow_rad, 10 * kRadPerDeg, 1e-15);
}

TEST(ArmSwing, ServosTrackTheTargetsWithThePapersArmGainsAndShoulderFlexionIsForward) {
  const std::string dir = test::freshOutputDir("arm_swing");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "a.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: arm_swing\n    name: arms\n"
      "    alpha_arm: -0.25\n    theta_de_deg: 10\n    beta: -0.27\n    gamma: -0.135\n"
      "    arms:\n"
      "      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, "
      "other_hip: hip_l}\n"
      "      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, "
      "other_hip: hip_r}\n"));
  const auto& arms = dynamic_cast<const ArmSwing&>(sim.controllers().component(0));
  EXPECT_EQ(arms.parameters().kp_Nm_per_rad, 30.0);  // paper §4.4 defaults
  EXPECT_EQ(arms.parameters().kd_Nms_per_rad, 3.0);
  const SimTK::SimbodyMatterSubsystem& matter = sim.model().getMatter();
  SimTK::State s = sim.model().defaultState();
  auto c = [&](const char* n) -> const JointCoordinate& { return sim.model().getCoordinate(n); };
  c("hip_r").setAngle(matter, s, SimTK::Pi - 20 * kRadPerDeg);  // right hip flexed 20°
  c("hip_l").setAngle(matter, s, SimTK::Pi + 10 * kRadPerDeg);  // left hip extended 10°
  c("arm_flex_r").setAngle(matter, s, 0.1);
  c("arm_flex_r").setAngularVelocity(matter, s, 0.5);
  c("elbow_flex_l").setAngle(matter, s, 0.3);
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  const double de = 10 * kRadPerDeg;
  const std::array<double, 3> r = arms.torques(s, 0), l = arms.torques(s, 1);
  EXPECT_NEAR(r[0], 30 * (-0.25 * (30 * kRadPerDeg) - 0.27 * de - 0.1) - 3 * 0.5, 1e-9);
  EXPECT_NEAR(r[1], 30 * (-0.135 * de), 1e-9);
  EXPECT_NEAR(l[0], 30 * (-0.25 * (-30 * kRadPerDeg) - 0.27 * de), 1e-9);  // counter-phase on the left
  EXPECT_NEAR(l[2], 30 * (de - 0.3), 1e-9);
  // α < 0 is counter-phase in this model's signs: positive shoulder flexion moves the hand forward (+x), on both arms.
  for (const char* side : {"_r", "_l"}) {
    SimTK::State a = sim.model().defaultState();
    const std::string arm = std::string("arm_flex") + side;
    const SimTK::MobilizedBody& hand = matter.getMobilizedBody(
        sim.model().getCoordinate(std::string("elbow_flex") + side).mobilizedBodyIndex());
    sim.model().getSystem().realize(a, SimTK::Stage::Position);
    const double x0 = hand.getBodyOriginLocation(a)[0];
    c(arm.c_str()).setAngle(matter, a, 0.3);
    sim.model().getSystem().realize(a, SimTK::Stage::Position);
    EXPECT_GT(hand.getBodyOriginLocation(a)[0], x0 + 0.03) << arm;
  }
  // J_R counts its torques.
  EXPECT_NEAR(arms.jointTorqueSquared(s), r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + l[0] * l[0] + l[1] * l[1] +
                                              l[2] * l[2], 1e-9);
}

TEST(ArmSwing, AnUnknownCoordinateNamesTheEntry) {
  const std::string dir = test::freshOutputDir("arm_swing_bad");
  const std::string f = writeFile(dir, "bad.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: arm_swing\n"
      "    alpha_arm: -0.25\n    theta_de_deg: 10\n    beta: -0.27\n    gamma: -0.135\n"
      "    arms:\n      - {shoulder_flexion: arm_flex_x, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, "
      "hip: hip_r, other_hip: hip_l}\n");
  const std::string m = test::inputErrorOf([&] { GaitSimulation(src("models/humanoid3d.yaml"), f); });
  EXPECT_NE(m.find("bad.yaml:9:"), std::string::npos) << m;
  EXPECT_NE(m.find("arm_flex_x"), std::string::npos) << m;
}

// The reflex controller measures d̃ and Θ in the pelvis heading frame: the same body turned to walk along −z senses
// the same d̃ and Θ.
TEST(ReflexControllerHeading, DTildeAndThetaDoNotChangeWhenTheWholeBodyTurns) {
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), walk);
  const auto& reflex = dynamic_cast<const ReflexControllerComponent&>(sim.controllers().component(0)).controller();
  SimTK::State s = sim.makeInitialState();
  const SimTK::MobilizedBody& pelvis = sim.model().getRootBody();
  // Lean the pelvis forward a little so that Θ and d̃ are not trivially 0.
  const SimTK::Rotation lean(-0.15, SimTK::ZAxis);
  pelvis.setQToFitRotation(s, lean);
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  const double d0 = reflex.getNormalizedComAnkleDistance(s, 0), t0 = reflex.getTrunkLean(s);
  EXPECT_GT(std::abs(d0), 0.01);
  SimTK::State turned = s;
  pelvis.setQToFitRotation(turned, SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis) * lean);
  sim.model().getSystem().realize(turned, SimTK::Stage::Velocity);
  EXPECT_NEAR(reflex.getNormalizedComAnkleDistance(turned, 0), d0, 1e-12);
  EXPECT_NEAR(reflex.getNormalizedComAnkleDistance(turned, 1), reflex.getNormalizedComAnkleDistance(s, 1), 1e-12);
  EXPECT_NEAR(reflex.getTrunkLean(turned), t0, 1e-12);
}


// Every global servo of the shipped §4.4 posture file has the sign that makes a positive coordinate torque turn its
// measured body toward a larger measured angle: a body outboard of the joint (swing thigh, foot, trunk, head) turns
// with the coordinate, the pelvis (inboard of a stance hip) against it.
class Humanoid3dPosture : public ::testing::TestWithParam<const char*> {};

TEST_P(Humanoid3dPosture, EveryGlobalServoPushesItsBodyTowardItsTarget) {
  const GaitSimulation sim(src("models/humanoid3d.yaml"), src(std::string("models/controllers/") + GetParam()));
  const auto& servos = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  const SimTK::SimbodyMatterSubsystem& matter = sim.model().getMatter();
  auto angle = [&](const SimTK::State& s, const std::string& body, int axis) {
    const SimTK::Rotation& R = matter.getMobilizedBody(sim.model().getBody(body).getMobilizedBodyIndex())
                                   .getBodyRotation(s);
    const SimTK::Vec3 x = R.x(), y = R.y();
    return axis == 0 ? std::atan2(y[2], y[1]) : axis == 2 ? std::atan2(-y[0], y[1]) : std::atan2(-x[2], x[0]);
  };
  int checked = 0;
  for (const PdServoParameters& p : servos.parameters().servos) {
    for (const PdServoMeasure* m : {&p.global, &p.stance_global}) {
      if (m->body.empty()) continue;
      const JointCoordinate& c = sim.model().getCoordinate(p.coordinate);
      std::string child;
      for (const auto& b : sim.model().getDescription().bodies)
        if (sim.model().getBody(b.name).getMobilizedBodyIndex() == c.mobilizedBodyIndex()) child = b.name;
      SimTK::State s = sim.model().defaultState();
      sim.model().getSystem().realize(s, SimTK::Stage::Position);
      const double before = angle(s, child, m->axis);
      c.setAngle(matter, s, c.angle(matter, s) + 0.01);
      sim.model().getSystem().realize(s, SimTK::Stage::Position);
      const double change = angle(s, child, m->axis) - before;
      EXPECT_GT(std::abs(change), 0.003) << p.coordinate << " barely turns " << child << " about axis " << m->axis;
      const double expected = (m->body == child ? 1.0 : -1.0) * (change > 0 ? 1.0 : -1.0);
      EXPECT_EQ(m->sign, expected) << p.coordinate << " measuring " << m->body << " about axis " << m->axis;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
}

INSTANTIATE_TEST_SUITE_P(ShippedPostureFiles, Humanoid3dPosture,
                         ::testing::Values("humanoid3d_walk_posture.yaml", "humanoid3d_walk_posture_stage2.yaml"));

}  // namespace
}  // namespace bioloco
