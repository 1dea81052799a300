// Controller components composed from files: PD servos alone hold the walker standing, a composition that names a
// reflex file equals that file, a user-registered component type works from a file, and bad compositions give
// errors with file:line:column:key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../support/TestFiles.h"
#include "bioloco/control/BodyPush.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/control/JointPdServo.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return test::sourcePath(rel); }
using test::writeFile;

std::string expectInputError(const std::string& model, const std::string& controller) {
  try {
    GaitSimulation(model, controller);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(ControllerComposition, PdServosFromAFileHoldTheWalkerStandingForFiveSeconds) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/stand_pd.yaml"));
  ASSERT_EQ(sim.controllers().size(), 1);
  EXPECT_STREQ(sim.controllers().component(0).type(), "joint_pd");
  EXPECT_EQ(sim.controllers().gaitPhases(), nullptr);
  SimulationOptions o;
  o.duration_s = 5.0;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  ASSERT_EQ(s.status, "ok") << s.reason;
  EXPECT_FALSE(s.fell);
  EXPECT_NEAR(s.simulated_time_s, 5.0, 1e-9);
  const std::size_t y = ts.column("com_y_m"), pitch = ts.column("trunk_pitch_deg");
  double maxDy = 0, maxPitch = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i) {
    maxDy = std::max(maxDy, std::abs(ts.at(i, y) - ts.at(0, y)));
    maxPitch = std::max(maxPitch, std::abs(ts.at(i, pitch)));
  }
  EXPECT_LT(maxDy, 0.005);      // the COM stays within 5 mm of its standing height
  EXPECT_LT(maxPitch, 2.0);     // and the trunk within 2° of upright
  EXPECT_LT(std::abs(s.distance_m), 0.03);
  // The feet carry the body weight at the end: m g = 80 · 9.81 N.
  const std::size_t last = ts.rows() - 1;
  EXPECT_NEAR(ts.at(last, ts.column("grf_total_y_N")), 80 * 9.81, 0.02 * 80 * 9.81);
  EXPECT_GT(s.servo_torque_squared_mean, 0.0);  // J_R: the servos carry the load
  EXPECT_EQ(s.steps, 0);
}

TEST(ControllerComposition, ServoTorqueIsKpTimesErrorMinusKdTimesRate) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/stand_pd.yaml"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  SimTK::State s = sim.model().defaultState();
  const auto& hip = sim.model().getCoordinate("hip_r");
  hip.setAngle(sim.model().getMatter(), s, 170 * kRadPerDeg);     // 10° below the 180° target
  hip.setAngularVelocity(sim.model().getMatter(), s, 0.5);        // rad/s
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  // hip_r: kp 800 N·m/rad, kd 40 N·m·s/rad → τ = 800 · (10° in rad) − 40 · 0.5 = 139.626 − 20 = 119.626 N·m.
  EXPECT_NEAR(servo.torque(s, 0), 800 * 10 * kRadPerDeg - 40 * 0.5, 1e-9);
  EXPECT_NEAR(servo.torque(s, 0), 119.62634015954636, 1e-9);
}

TEST(ControllerComposition, AReflexFileNamedByACompositionEqualsTheFileItself) {
  const std::string dir = test::freshOutputDir("composition_reflex");
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  const std::string comp = writeFile(dir, "walk.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: reflex, file: " + walk + "}\n" +
      "initial_state:\n" + test::readFile(walk).substr(test::readFile(walk).find("initial_state:\n") + 15));
  const GaitSimulation a(src("models/gh2010_walker.yaml"), walk), b(src("models/gh2010_walker.yaml"), comp);
  SimulationOptions o;
  o.duration_s = 1.0;
  o.record_interval_s = 0;
  const SimulationSummary x = a.run(o), y = b.run(o);
  EXPECT_EQ(x.distance_m, y.distance_m);
  EXPECT_EQ(x.metabolic_energy_J, y.metabolic_energy_J);
  EXPECT_EQ(x.steps, y.steps);
  EXPECT_STREQ(b.controllers().component(0).type(), "reflex");
  EXPECT_NE(b.controllers().gaitPhases(), nullptr);
}

/** A user-written component: constant excitation on one MTU. */
class ConstantExcitation : public ControllerComponent, public ExcitationSource {
 public:
  ConstantExcitation(MusculoskeletalModel& model, const std::string& muscle, double u)
      : channel_(model.getMuscleChannel(muscle)), u_(u) {}
  const std::string& name() const override { return name_; }
  const char* type() const override { return "constant_excitation"; }
  std::vector<int> drivenMuscleChannels() const override { return {channel_}; }
  const ExcitationSource* excitationSource() const override { return this; }
  double getExcitation(const SimTK::State&, int) const override { return u_; }

 private:
  std::string name_ = "constant";
  int channel_;
  double u_;
};

TEST(ControllerComposition, AUserRegisteredComponentTypeWorksFromAFile) {
  registerControllerComponentType("constant_excitation", [](const YamlNode& entry, const std::string&) {
    entry.expectKeys({"type", "muscle", "u"});
    const std::string muscle = entry.getString("muscle");
    const double u = entry.getDouble("u", Range::closed(0, 1));
    return ControllerComponentFactory([muscle, u](MusculoskeletalModel& m) -> std::unique_ptr<ControllerComponent> {
      return std::make_unique<ConstantExcitation>(m, muscle, u);
    });
  });
  const std::string dir = test::freshOutputDir("composition_user");
  const std::string comp = writeFile(dir, "c.yaml",
      "format: bioloco-composition/1\ncomponents:\n"
      "  - {type: constant_excitation, muscle: SOL_r, u: 0.7}\n"
      "  - type: joint_pd\n    servos: [{coordinate: hip_r, kp_Nm_per_rad: 100, kd_Nms_per_rad: 1, target_deg: 180}]\n"
      "initial_state: {pelvis_vx_mps: 0, joints_deg: {}}\n");
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), comp);
  ASSERT_EQ(sim.controllers().size(), 2);
  SimTK::State s = sim.makeInitialState();
  sim.model().getSystem().realize(s, SimTK::Stage::Dynamics);
  EXPECT_EQ(sim.model().getMuscle("SOL_r").getOutputs(s).excitation, 0.7);
  // Undriven MTUs get 0, clamped to their minimum excitation.
  EXPECT_EQ(sim.model().getMuscle("SOL_l").getOutputs(s).excitation,
            sim.model().getMuscle("SOL_l").getParameters().min_excitation);
}

TEST(ControllerComposition, BadCompositionsNameFileLineAndKey) {
  const std::string dir = test::freshOutputDir("composition_bad");
  const std::string model = src("models/gh2010_walker.yaml");
  // A servo on a coordinate the model lacks.
  std::string m = expectInputError(model, writeFile(dir, "a.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n"
      "    servos: [{coordinate: hip_x, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0}]\n"));
  EXPECT_NE(m.find("a.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("components[0].servos[0].coordinate"), std::string::npos) << m;
  EXPECT_NE(m.find("hip_x"), std::string::npos) << m;
  EXPECT_NE(m.find("hip_r"), std::string::npos) << m;  // lists the known coordinates
  // An unknown component type lists the known ones.
  m = expectInputError(model, writeFile(dir, "b.yaml", "format: bioloco-composition/1\ncomponents:\n  - {type: magic}\n"));
  EXPECT_NE(m.find("b.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("components[0].type"), std::string::npos) << m;
  EXPECT_NE(m.find("joint_pd"), std::string::npos) << m;
  // An unknown key in a servo.
  m = expectInputError(model, writeFile(dir, "c.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n"
      "    servos: [{coordinate: hip_r, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0, kq: 3}]\n"));
  EXPECT_NE(m.find("c.yaml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("kq"), std::string::npos) << m;
  // Two components driving the same MTUs.
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  m = expectInputError(model, writeFile(dir, "d.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: reflex, file: " + walk + "}\n  - {type: reflex, file: " +
      walk + "}\n"));
  EXPECT_NE(m.find("d.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("driven by two components"), std::string::npos) << m;
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

TEST(BodyPush, PushesTheTrunkWithTheScheduledForceAndDirection) {
  const std::string dir = test::freshOutputDir("push");
  auto composition = [&](const std::string& force) {
    return "format: bioloco-composition/1\ncomponents:\n"
           "  - {type: reflex, file: " + src("models/controllers/walk_1.25_default.yaml") + "}\n"
           "  - type: push\n    body: hat\n    force_N: " + force + "\n    duration_s: 0.4\n"
           "    pushes: [{start_s: 1.0, direction_deg: 0}, {start_s: 2.0, direction_deg: 180}]\n"
           "    random: {seed: 7, first_s: 3, last_s: 9, interval_s: [2, 2], directions_deg: [90]}\n"
           "initial_state: {pelvis_vx_mps: 1.3, joints_deg: {hip_r: 140, hip_l: 178, knee_r: 174, knee_l: 174}}\n";
  };
  const std::string comp = writeFile(dir, "push.yaml", composition("100"));
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), comp);
  ASSERT_EQ(sim.controllers().size(), 2);
  const auto& push = dynamic_cast<const BodyPush&>(sim.controllers().component(1));
  // Explicit pushes and random ones at 3, 5, 7, 9 s (interval exactly 2 s), all sideways.
  ASSERT_EQ(push.parameters().pushes.size(), 6u);
  EXPECT_EQ(push.force(0.99), SimTK::Vec3(0));
  EXPECT_NEAR(push.force(1.0)[0], 100.0, 1e-12);
  EXPECT_NEAR(push.force(1.39)[0], 100.0, 1e-12);
  EXPECT_EQ(push.force(1.4), SimTK::Vec3(0));
  EXPECT_NEAR(push.force(2.2)[0], -100.0, 1e-12);
  EXPECT_NEAR(push.force(5.1)[2], 100.0, 1e-12);
  EXPECT_NEAR(push.force(9.39)[2], 100.0, 1e-12);
  // The push acts on the body: the pushed walker is ahead of the same walker pushed with 0 N once the push ends.
  const GaitSimulation plain(src("models/gh2010_walker.yaml"), writeFile(dir, "no_push.yaml", composition("0")));
  SimulationOptions o;
  o.duration_s = 1.4;
  o.record_interval_s = 0;
  const double dx = sim.run(o).distance_m - plain.run(o).distance_m;
  // A free body would gain ½ (F/M) T² = ½ · 1.25 m/s² · (0.4 s)² = 0.1 m; the walker's legs and reflexes change
  // that by tens of percent either way, so the test asks for the sign and the order of magnitude.
  EXPECT_GT(dx, 0.03);
  EXPECT_LT(dx, 0.2);
}

TEST(BodyPush, TheSameSeedGivesTheSameScheduleAndABadBodyNamesTheKey) {
  const std::string dir = test::freshOutputDir("push_bad");
  const std::string model = src("models/gh2010_walker.yaml");
  const std::string m = expectInputError(model, writeFile(dir, "p.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: push, body: torso, force_N: 1, duration_s: 1}\n"));
  EXPECT_NE(m.find("p.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("components[0].body"), std::string::npos) << m;
  EXPECT_NE(m.find("hat"), std::string::npos) << m;
  const std::string text = "format: bioloco-composition/1\ncomponents:\n  - type: push\n    body: hat\n"
                           "    force_N: 50\n    duration_s: 0.4\n"
                           "    random: {seed: 3, first_s: 1, last_s: 60, interval_s: [1, 3], directions_deg: [0, 180]}\n";
  const GaitSimulation a(model, writeFile(dir, "a.yaml", text)), b(model, writeFile(dir, "b.yaml", text));
  const auto& pa = dynamic_cast<const BodyPush&>(a.controllers().component(0)).parameters().pushes;
  const auto& pb = dynamic_cast<const BodyPush&>(b.controllers().component(0)).parameters().pushes;
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_GT(pa.size(), 15u);  // 59 s at a mean interval of 2 s
  bool forward = false, backward = false;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].start_s, pb[i].start_s);
    EXPECT_EQ(pa[i].direction_rad, pb[i].direction_rad);
    if (i) EXPECT_GE(pa[i].start_s - pa[i - 1].start_s, 1.0 - 1e-12);
    if (i) EXPECT_LE(pa[i].start_s - pa[i - 1].start_s, 3.0 + 1e-12);
    (pa[i].direction_rad == 0 ? forward : backward) = true;
  }
  EXPECT_TRUE(forward && backward);
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

double parameterValue(const ControllerComponent& c, const std::string& name) {
  for (const auto& p : c.parameterTable())
    if (p.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

TEST(ControllerComponent, ReportsItsParameterTableAndWhatItSenses) {
  const GaitSimulation walk(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  const ControllerComponent& reflex = walk.controllers().component(0);
  // Values as the file gives them (degrees for _deg keys).
  EXPECT_EQ(parameterValue(reflex, "stance.G_SOL"), 1.1736224135416793);
  EXPECT_NEAR(parameterValue(reflex, "stance.theta_k_off_deg"), 7.441761029971142, 1e-12);
  EXPECT_EQ(parameterValue(reflex, "stance.p.SOL"), 0.0013203877736492082);
  EXPECT_EQ(parameterValue(reflex, "delays_s.ankle"), 0.02);
  EXPECT_GT(reflex.parameterTable().size(), 56u);
  ASSERT_FALSE(reflex.sensedSignals().empty());
  EXPECT_NE(reflex.sensedSignals()[2].find("20 ms"), std::string::npos) << reflex.sensedSignals()[2];

  const GaitSimulation stand(src("models/gh2010_walker.yaml"), src("models/controllers/stand_pd.yaml"));
  const ControllerComponent& pd = stand.controllers().component(0);
  EXPECT_EQ(parameterValue(pd, "servos.hip_r.kp_Nm_per_rad"), 800.0);
  EXPECT_EQ(parameterValue(pd, "servos.ankle_l.kd_Nms_per_rad"), 5.0);
  EXPECT_NEAR(parameterValue(pd, "servos.knee_r.target_deg"), 175.0, 1e-12);
  EXPECT_EQ(pd.drivenCoordinates().size(), 6u);
  EXPECT_TRUE(pd.drivenMuscleChannels().empty());
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

TEST(JointPdServoGlobal, APitchServoMeasuresTheBodysGlobalAngleAndRate) {
  const std::string dir = test::freshOutputDir("global_pd");
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), writeFile(dir, "g.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_r, global: {body: hat, axis: z, sign: -1}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 10, "
      "target_deg: 0}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  SimTK::State s = sim.model().defaultState();
  const SimTK::MobilizedBody& hat = sim.model().getRootBody();
  hat.setOneQ(s, 0, 0.1);  // the HAT pitched 0.1 rad about +z (backward for the walker)
  hat.setOneU(s, 0, 0.2);  // at 0.2 rad/s
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  // y axis of the HAT = (−sin 0.1, cos 0.1, 0): pitch atan2(sin 0.1, cos 0.1) = 0.1 rad; rate ω_z = 0.2 rad/s;
  // τ = −1 · (100 · (0 − 0.1) − 10 · 0.2) = 10 + 2 = 12 N·m on hip_r.
  EXPECT_NEAR(servo.torque(s, 0), 12.0, 1e-12);
}

TEST(JointPdServoGlobal, ARollServoOnTheFreePelvisOfThe3dHumanoid) {
  const std::string dir = test::freshOutputDir("global_pd3d");
  const GaitSimulation sim(src("models/humanoid3d.yaml"), writeFile(dir, "g.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_adduction_r, global: {body: pelvis, axis: x}, kp_Nm_per_rad: 300, "
      "kd_Nms_per_rad: 30, target_deg: 5}\n"));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  SimTK::State s = sim.model().defaultState();
  const SimTK::MobilizedBody& pelvis = sim.model().getRootBody();
  pelvis.setQToFitRotation(s, SimTK::Rotation(0.2, SimTK::XAxis));  // rolled 0.2 rad about forward +x
  pelvis.setUToFitAngularVelocity(s, SimTK::Vec3(0.3, 0, 0));
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  // roll atan2(sin 0.2, cos 0.2) = 0.2 rad; τ = 300 · (5° − 0.2 rad) − 30 · 0.3.
  EXPECT_NEAR(servo.torque(s, 0), 300 * (5 * kRadPerDeg - 0.2) - 30 * 0.3, 1e-9);
}

TEST(JointPdServoGlobal, StanceAndSwingGainsFollowTheReflexControllersPhases) {
  const std::string dir = test::freshOutputDir("phase_pd");
  const std::string walk = src("models/controllers/walk_1.25_default.yaml");
  std::string initial = test::readFile(walk);
  initial = initial.substr(initial.find("initial_state:"));
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), writeFile(dir, "p.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - {type: reflex, file: " + walk + "}\n  - type: joint_pd\n"
      "    servos:\n"
      "      - {coordinate: trunk_pitch, kp_Nm_per_rad: 10, kd_Nms_per_rad: 1, target_deg: 2, leg: _r,\n"
      "         stance: {kp_Nm_per_rad: 50, kd_Nms_per_rad: 5, target_deg: 4}}\n"
      "      - {coordinate: trunk_pitch, kp_Nm_per_rad: 10, kd_Nms_per_rad: 1, target_deg: 2, leg: _l,\n"
      "         stance: {kp_Nm_per_rad: 50, kd_Nms_per_rad: 5, target_deg: 4}}\n" + initial));
  const auto& servo = dynamic_cast<const JointPdServo&>(sim.controllers().component(1));
  const GaitPhaseSource* phases = sim.controllers().gaitPhases();
  ASSERT_NE(phases, nullptr);
  SimTK::State s = sim.makeInitialState();
  sim.model().getSystem().realize(s, SimTK::Stage::Velocity);
  const auto& c = sim.model().getCoordinate("trunk_pitch");
  const double th = c.angle(sim.model().getMatter(), s), w = c.angularVelocity(sim.model().getMatter(), s);
  int stanceLegs = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const bool stance = isStance(phases->phase(s, leg));
    stanceLegs += stance;
    const double expected = stance ? 50 * (4 * kRadPerDeg - th) - 5 * w : 10 * (2 * kRadPerDeg - th) - 1 * w;
    EXPECT_NEAR(servo.torque(s, leg), expected, 1e-12) << "leg " << leg << (stance ? " (stance)" : " (swing)");
  }
  EXPECT_EQ(stanceLegs, 1);  // the shipped initial state: one foot on the ground, so both gain sets are checked
  // A leg suffix the model lacks is an error with the file and key.
  const std::string m = expectInputError(src("models/gh2010_walker.yaml"), writeFile(dir, "bad.yaml",
      "format: bioloco-composition/1\ncomponents:\n  - type: joint_pd\n    servos:\n"
      "      - {coordinate: hip_r, kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0, leg: _x,\n"
      "         stance: {kp_Nm_per_rad: 1, kd_Nms_per_rad: 1, target_deg: 0}}\n"));
  EXPECT_NE(m.find("bad.yaml:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("_x"), std::string::npos) << m;
}

}  // namespace
}  // namespace bioloco
