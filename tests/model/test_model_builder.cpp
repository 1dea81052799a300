// Model YAML builder, the GH2010 walker, and the GH2010 ground contact law (Geyer & Herr 2010).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "../support/TestFiles.h"
#include "bioloco/io/InputError.h"
#include "bioloco/core/MassCenter.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {
namespace {

std::string sourcePath(const std::string& rel) { return std::string(BIOLOCO_SOURCE_DIR) + "/" + rel; }

// ---------------------------------------------------------------------------------------------------------
// The GH2010 walker.

TEST(ModelBuilder, Gh2010WalkerHasThePaperStructure) {
  const ModelDescription d = loadModelDescription(sourcePath("models/gh2010_walker.yaml"));
  const MusculoskeletalModel model(d);
  EXPECT_NEAR(model.getTotalMass(), 80.0, 1e-9);
  const SimTK::State s = model.defaultState();
  EXPECT_EQ(s.getNU(), 9);
  EXPECT_EQ(s.getNQ(), 9);
  EXPECT_NEAR(model.getMatter().calcSystemMass(s), 80.0, 1e-9);
  EXPECT_EQ(model.getMuscles().size(), 16u);
  EXPECT_EQ(model.getSoftLimits().size(), 6u);
  ASSERT_TRUE(model.hasContact());
  EXPECT_EQ(model.getContact().getNumPoints(), 4);
  EXPECT_EQ(model.getMuscleChannel("SOL_r"), 0);
  EXPECT_EQ(model.getMuscleChannel("SOL_l"), 8);
  EXPECT_EQ(model.getMuscle("RF_l").getParameters().name, "RF_l");
  // Contact stiffness from BW/0.01 m and BW/0.1 m.
  EXPECT_NEAR(model.getContact().getParameters().vertical_stiffness_N_per_m, 78480, 1e-6);
  EXPECT_NEAR(model.getContact().getParameters().horizontal_stiffness_N_per_m, 7848, 1e-6);
  // Unknown names list the known ones.
  try {
    model.getMuscle("SOLE_r");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("SOL_r"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model.getCoordinate("elbow_r"), std::out_of_range);
  EXPECT_THROW(model.getBody("arm"), std::out_of_range);
}

/** The file's lines with comments and surrounding blanks removed, empty lines dropped. */
std::vector<std::string> yamlContentLines(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(f, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

TEST(ModelBuilder, DefaultWalkerIsTheLiteralOneWithFourNumericsConstants) {
  // gh2010_walker.yaml = gh2010_walker_literal.yaml except its name, the four [numerics] values and the literal
  // model's integrator recommendation.
  const auto def = yamlContentLines(sourcePath("models/gh2010_walker.yaml"));
  const auto lit = yamlContentLines(sourcePath("models/gh2010_walker_literal.yaml"));
  std::vector<std::string> onlyDefault, onlyLiteral;
  std::vector<std::string> d2 = def, l2 = lit;
  std::sort(d2.begin(), d2.end());
  std::sort(l2.begin(), l2.end());
  std::set_difference(d2.begin(), d2.end(), l2.begin(), l2.end(), std::back_inserter(onlyDefault));
  std::set_difference(l2.begin(), l2.end(), d2.begin(), d2.end(), std::back_inserter(onlyLiteral));
  const std::vector<std::string> expectDefault = {"  options: {fiber_damping: 0.1}", "  max_velocity_deg_per_s: 30",
                                                  "  vertical_max_velocity_mps: 3.0", "  horizontal_max_velocity_mps: 0.3",
                                                  "name: gh2010_walker"};
  const std::vector<std::string> expectLiteral = {"  max_velocity_deg_per_s: 1", "  vertical_max_velocity_mps: 0.03",
                                                  "  horizontal_max_velocity_mps: 0.03", "name: gh2010_walker_literal",
                                                  "simulation: {integrator: see2, accuracy: 1.0e-3}"};
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(onlyDefault, sorted(expectDefault));
  EXPECT_EQ(onlyLiteral, sorted(expectLiteral));

  const ModelDescription d = loadModelDescription(sourcePath("models/gh2010_walker.yaml"));
  const ModelDescription l = loadModelDescription(sourcePath("models/gh2010_walker_literal.yaml"));
  EXPECT_FALSE(d.integrator_hint.has_value());
  ASSERT_TRUE(l.integrator_hint.has_value());
  EXPECT_EQ(l.integrator_hint->integrator, IntegratorKind::SemiExplicitEuler2);
  EXPECT_EQ(*l.integrator_hint->accuracy, 1e-3);
  EXPECT_FALSE(l.integrator_hint->fixed_step_s.has_value());
  EXPECT_EQ(d.muscle_set.curves.fiber_damping, 0.1);
  EXPECT_EQ(l.muscle_set.curves.fiber_damping, 0.0);
  EXPECT_EQ(d.contact->vertical_max_velocity_mps, 3.0);
  EXPECT_EQ(l.contact->vertical_max_velocity_mps, 0.03);
  EXPECT_EQ(d.contact->horizontal_max_velocity_mps, 0.3);
  EXPECT_EQ(l.contact->horizontal_max_velocity_mps, 0.03);
  EXPECT_NEAR(d.soft_limits[0].max_velocity_rad_per_s, 30 * SimTK::Pi / 180, 1e-12);
  EXPECT_NEAR(l.soft_limits[0].max_velocity_rad_per_s, SimTK::Pi / 180, 1e-12);
}

TEST(ModelBuilder, MassCenterMatchesSimbody) {
  const MusculoskeletalModel model(loadModelDescription(sourcePath("models/gh2010_walker.yaml")));
  SimTK::State s = model.defaultState();
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] += 0.1 * std::sin(1.0 + i);
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = std::cos(2.0 + i);
  model.getSystem().realize(s, SimTK::Stage::Velocity);
  const MassCenter com(model.getMatter());
  EXPECT_NEAR(com.totalMass_kg(), 80.0, 1e-12);
  EXPECT_LT((com.location(s) - model.getMatter().calcSystemMassCenterLocationInGround(s)).norm(), 1e-14);
  EXPECT_LT((com.velocity(s) - model.getMatter().calcSystemMassCenterVelocityInGround(s)).norm(), 1e-13);
}

TEST(ModelBuilder, Gh2010WalkerStandsOnFlatFeetCarryingBodyWeight) {
  const MusculoskeletalModel model(loadModelDescription(sourcePath("models/gh2010_walker.yaml")));
  SimTK::State s = model.defaultState();
  EXPECT_LT(model.equilibrateMuscles(s), 1e-6);
  model.getSystem().realize(s, SimTK::Stage::Acceleration);
  const double bw = 80 * 9.81;
  for (const std::string p : {"heel_r", "ball_r", "heel_l", "ball_l"}) {
    const auto& o = model.getContact().getOutputs(s, model.getContact().getPointIndex(p));
    EXPECT_TRUE(o.in_contact) << p;
    EXPECT_NEAR(o.penetration_m, 0.0025, 1e-4) << p;  // flat feet at the static penetration
    EXPECT_EQ(o.mode, ContactMode::Stick) << p;
  }
  const double grf = model.getGroundReactionForce(s, "foot_r")[1] + model.getGroundReactionForce(s, "foot_l")[1];
  EXPECT_NEAR(grf, bw, 0.01 * bw);
  EXPECT_NEAR(model.getGroundReactionForce(s, "foot_r")[1], model.getGroundReactionForce(s, "foot_l")[1], 1e-6);
  EXPECT_NEAR(model.getCoordinate("knee_r").angle(model.getMatter(), s), 175 * SimTK::Pi / 180, 1e-12);
}

TEST(ModelBuilder, WalkerCoordinatesFollowTheInnerAngleConventions) {
  const MusculoskeletalModel model(loadModelDescription(sourcePath("models/gh2010_walker.yaml")));
  SimTK::State s = model.defaultState();
  model.setPose(s, {{"hip_r", 150}, {"knee_r", 180}, {"ankle_r", 90}, {"pelvis_tx", 0.0}});
  const SimTK::Vec3 hip = model.getBody("thigh_r").getBodyOriginLocation(s);
  const SimTK::Vec3 knee = model.getBody("shank_r").getBodyOriginLocation(s);
  EXPECT_GT(knee[0], hip[0] + 0.2);  // hip flexion (phi < 180) swings the thigh forward
  model.setPose(s, {{"hip_r", 180}, {"knee_r", 120}});
  const SimTK::Vec3 ankle = model.getBody("foot_r").getBodyOriginLocation(s);
  EXPECT_LT(ankle[0], model.getBody("shank_r").getBodyOriginLocation(s)[0] - 0.3);  // knee flexion: foot back
  EXPECT_THROW(model.setPose(s, {{"hipp_r", 1.0}}), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------------------
// Bad input names file:line and key.

const char* kMinimal = R"(format: bioloco-model/1
gravity_mps2: [0, -9.81, 0]
bodies:
  - name: thigh
    parent: ground
    mobilizer: MOBILIZER
    mass_kg: 1
    com_m: [0, 0, 0]
    inertia_kgm2: [1, 1, 1]
coordinates:
  - {name: hip, body: thigh, q: 0, type: rotational, offset_deg: 180, sign: -1}
)";

std::string minimal(const std::string& mobilizer, const std::string& tail = "") {
  std::string t = kMinimal;
  t.replace(t.find("MOBILIZER"), 9, mobilizer);
  return t + tail;
}

std::string errorOf(const std::string& text) {
  try {
    parseModelDescription(text, "bad.yaml", sourcePath("models"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelBuilder, MinimalDescriptionParses) {
  const ModelDescription d = parseModelDescription(minimal("pin"), "ok.yaml", sourcePath("models"));
  ASSERT_EQ(d.coordinates.size(), 1u);
  EXPECT_NEAR(d.coordinates[0].offset, SimTK::Pi, 1e-15);
  EXPECT_EQ(MusculoskeletalModel(d).getSystem().getMatterSubsystem().getNumMobilities(), 1);
}

TEST(ModelBuilder, UnknownMobilizerTypeNamesFileLineAndKey) {
  const std::string e = errorOf(minimal("hinge"));
  EXPECT_NE(e.find("bad.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies[0].mobilizer"), std::string::npos) << e;
  EXPECT_NE(e.find("hinge"), std::string::npos) << e;
}

TEST(ModelBuilder, UnknownCoordinateInLegMappingNamesFileLineAndKey) {
  const std::string e = errorOf(minimal("pin", R"(muscles:
  set: muscles/gh2010.yaml
  legs:
    - suffix: _r
      joints: {hip: hip, knee: knee_r, ankle: hip}
)"));
  EXPECT_NE(e.find("bad.yaml:16:"), std::string::npos) << e;
  EXPECT_NE(e.find("muscles.legs[0].joints.knee"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown coordinate 'knee_r'"), std::string::npos) << e;
}

TEST(ModelBuilder, MuscleOptionsOverrideTheSetAndAreChecked) {
  const std::string legs = R"(muscles:
  set: muscles/gh2010.yaml
  options: {fiber_damping: 0.2}
  legs:
    - suffix: _r
      joints: {hip: hip, knee: hip, ankle: hip}
)";
  const ModelDescription d = parseModelDescription(minimal("pin", legs), "ok.yaml", sourcePath("models"));
  EXPECT_EQ(d.muscle_set.curves.fiber_damping, 0.2);
  std::string bad = legs;
  bad.replace(bad.find("fiber_damping"), 13, "fiber_dampin");
  const std::string e = errorOf(minimal("pin", bad));
  EXPECT_NE(e.find("bad.yaml:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("fiber_dampin"), std::string::npos) << e;
  EXPECT_NE(e.find("fiber_damping"), std::string::npos) << e;  // the "did you mean" hint
}

TEST(ModelBuilder, UnknownIntegratorInTheSimulationBlockNamesFileLineAndKey) {
  const std::string e = errorOf(minimal("pin", "simulation: {integrator: euler}\n"));
  EXPECT_NE(e.find("bad.yaml:12:"), std::string::npos) << e;
  EXPECT_NE(e.find("simulation.integrator"), std::string::npos) << e;
  EXPECT_NE(e.find("see2"), std::string::npos) << e;
}

TEST(ModelBuilder, MissingKeyNamesFileLineAndKey) {
  std::string text = minimal("pin");
  text.erase(text.find("    mass_kg: 1\n"), 15);
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("bad.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  // Coordinates on a quaternion mobilizer, unknown keys, bad signs.
  EXPECT_NE(errorOf(minimal("ball")).find("qdot = u"), std::string::npos);
  EXPECT_NE(errorOf(minimal("pin", "colour: red\n")).find("unknown key"), std::string::npos);
  std::string sign = minimal("pin");
  sign.replace(sign.find("sign: -1"), 8, "sign: -2");
  EXPECT_NE(errorOf(sign).find("bad.yaml:11:"), std::string::npos) << errorOf(sign);
}

// ---------------------------------------------------------------------------------------------------------
// The GH2010 contact law on a planar box with four contact points.

constexpr double kBoxMass = 10, kG = 9.81, kK = 1e4, kMuSlide = 0.8;

const char* kBox = R"(format: bioloco-model/1
gravity_mps2: [0, -9.81, 0]
bodies:
  - {name: box, parent: ground, mobilizer: planar, mass_kg: 10, com_m: [0, 0, 0], inertia_kgm2: [0.14, 0.14, 0.14]}
coordinates:
  - {name: pitch, body: box, q: 0, type: rotational, sign: 1}
  - {name: x, body: box, q: 1, type: translational, sign: 1}
  - {name: y, body: box, q: 2, type: translational, sign: 1}
contact:
  model: gh2010
  vertical_stiffness_N_per_m: 10000
  vertical_max_velocity_mps: 0.03
  horizontal_stiffness_N_per_m: 1000
  horizontal_max_velocity_mps: 0.03
  stick_friction_coefficient: 0.9
  slide_friction_coefficient: 0.8
  stick_velocity_mps: 0.01
  points:
    - {name: rear_left, body: box, position_m: [-0.2, -0.05, -0.1]}
    - {name: rear_right, body: box, position_m: [-0.2, -0.05, 0.1]}
    - {name: front_left, body: box, position_m: [0.2, -0.05, -0.1]}
    - {name: front_right, body: box, position_m: [0.2, -0.05, 0.1]}
)";

struct Box {
  MusculoskeletalModel model{parseModelDescription(kBox, "box.yaml", ".")};
  const double static_penetration = kBoxMass * kG / (4 * kK);
  /** Box with its contact points `height` above ground (negative: penetrating), moving at vx. */
  SimTK::State state(double height, double vx) const {
    SimTK::State s = model.defaultState();
    model.setPose(s, {{"y", 0.05 + height}});
    model.getCoordinate("x").setAngularVelocity(model.getMatter(), s, vx);
    return s;
  }
  double x(const SimTK::State& s) const { return model.getCoordinate("x").angle(model.getMatter(), s); }
  double vx(const SimTK::State& s) const { return model.getCoordinate("x").angularVelocity(model.getMatter(), s); }
  double bottom(const SimTK::State& s) const { return model.getCoordinate("y").angle(model.getMatter(), s) - 0.05; }
};

TEST(GroundContact, DroppedBoxSettlesAtTheStaticPenetration) {
  Box box;
  SimTK::State s = box.state(0.02, 0.0);
  EXPECT_EQ(box.model.getContact().getContactState(s).mode[0], ContactMode::Airborne);
  SimTK::RungeKuttaMersonIntegrator integ(box.model.getSystem());
  integ.setAccuracy(1e-6);
  SimTK::TimeStepper ts(box.model.getSystem(), integ);
  ts.initialize(s);
  ts.stepTo(1.5);
  const SimTK::State& end = integ.getState();
  EXPECT_NEAR(-box.bottom(end), box.static_penetration, 1e-3 * box.static_penetration);  // mg/(4k)
  EXPECT_NEAR(box.x(end), 0.0, 1e-9);
  box.model.getSystem().realize(end, SimTK::Stage::Acceleration);
  double fy = 0;
  for (const auto& o : box.model.getContact().getOutputs(end)) {
    EXPECT_EQ(o.mode, ContactMode::Stick);
    fy += o.normal_force_N;
  }
  EXPECT_NEAR(fy, kBoxMass * kG, 1e-3 * kBoxMass * kG);
}

TEST(GroundContact, RealizingNeverWritesTheStoredMode) {
  // A realization (as on a trial step) computes the transition but leaves the State's variable alone.
  Box box;
  const GroundContactForce& contact = box.model.getContact();
  SimTK::State s = box.state(-0.001, 0.0);
  GroundContactState airborne = contact.getContactState(s);
  EXPECT_EQ(airborne.mode[0], ContactMode::Stick);  // setPose reset it to the pose
  for (ContactMode& m : airborne.mode) m = ContactMode::Airborne;
  contact.setContactState(s, airborne);
  box.model.getSystem().realize(s, SimTK::Stage::Acceleration);
  EXPECT_EQ(contact.getOutputs(s, 0).mode, ContactMode::Stick);        // touchdown acts at once
  EXPECT_NEAR(contact.getOutputs(s, 0).normal_force_N, kK * 0.001, 1e-9);
  EXPECT_EQ(contact.getContactState(s).mode[0], ContactMode::Airborne);  // stored value unchanged
  EXPECT_THROW(contact.getPointIndex("heel"), std::out_of_range);
}

/** Slides the box from 1 m/s; returns the final state and samples v at 0.03 and 0.09 s. */
SimTK::State slide(const Box& box, SimTK::Integrator& integ, double* v1 = nullptr, double* v2 = nullptr,
                   ContactMode* midMode = nullptr) {
  SimTK::TimeStepper ts(box.model.getSystem(), integ);
  ts.initialize(box.state(-box.static_penetration, 1.0));
  ts.stepTo(0.03);
  if (v1) *v1 = box.vx(integ.getState());
  ts.stepTo(0.09);
  if (v2) *v2 = box.vx(integ.getState());
  if (midMode) *midMode = box.model.getContact().getContactState(integ.getState()).mode[2];
  ts.stepTo(0.4);
  return integ.getState();
}

TEST(GroundContact, SlidingBoxDeceleratesAtMuSlideTimesGAndSticks) {
  Box box;
  SimTK::RungeKuttaMersonIntegrator integ(box.model.getSystem());
  integ.setAccuracy(1e-5);
  double v1 = 0, v2 = 0;
  ContactMode mid = ContactMode::Airborne;
  const SimTK::State end = slide(box, integ, &v1, &v2, &mid);
  EXPECT_EQ(mid, ContactMode::Slide);
  EXPECT_NEAR((v2 - v1) / 0.06, -kMuSlide * kG, 0.01 * kMuSlide * kG);
  EXPECT_NEAR(box.x(end), 1.0 / (2 * kMuSlide * kG), 3e-3);  // v0²/(2 μ g)
  // Stuck: below the re-stick speed. The stick spring's damping k·|Δ|/v_max vanishes at the anchor, so a
  // sub-millimetre oscillation (±0.4 mm, ±6 mm/s here) decays only slowly: a property of the GH2010 law.
  EXPECT_LT(std::abs(box.vx(end)), 0.01);
  for (ContactMode m : box.model.getContact().getContactState(end).mode) EXPECT_EQ(m, ContactMode::Stick);
}

TEST(GroundContact, ContactStateSurvivesALooseIntegratorDeterministically) {
  Box box;
  SimTK::State runs[2];
  for (SimTK::State& r : runs) {
    SimTK::SemiExplicitEuler2Integrator integ(box.model.getSystem());
    integ.setAccuracy(1e-2);
    r = slide(box, integ);
    EXPECT_GT(integ.getNumStepsAttempted(), integ.getNumStepsTaken());  // some steps were rejected
  }
  for (int i = 0; i < runs[0].getNY(); ++i) EXPECT_EQ(runs[0].getY()[i], runs[1].getY()[i]) << i;
  const GroundContactState& a = box.model.getContact().getContactState(runs[0]);
  const GroundContactState& b = box.model.getContact().getContactState(runs[1]);
  EXPECT_EQ(a.mode, b.mode);
  for (std::size_t i = 0; i < a.anchor_m.size(); ++i) EXPECT_EQ(a.anchor_m[i], b.anchor_m[i]);
  EXPECT_NEAR(box.x(runs[0]), 1.0 / (2 * kMuSlide * kG), 5e-3);
}

}  // namespace
}  // namespace bioloco

// ---------------------------------------------------------------------------------------------------------
// The gait: block and the legs' feet (what a gait controller senses; docs/model_format.md).

namespace bioloco {
namespace {

std::string walkerText() { return test::readFile(sourcePath("models/gh2010_walker.yaml")); }

std::string walkerErrorOf(const std::string& text) {
  try {
    parseModelDescription(text, "bad.yaml", sourcePath("models"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::size_t lineOf(const std::string& text, const std::string& what) {
  const auto pos = text.find(what);
  return pos == std::string::npos ? 0 : 1 + std::count(text.begin(), text.begin() + pos, '\n');
}

TEST(ModelBuilder, ShippedWalkersDeclareTheirGaitBodiesAndFeet) {
  for (const char* file : {"models/gh2010_walker.yaml", "models/gh2010_walker_literal.yaml"}) {
    const ModelDescription d = loadModelDescription(sourcePath(file));
    ASSERT_TRUE(d.gait.has_value()) << file;
    EXPECT_EQ(d.gait->trunk_body, "hat");
    EXPECT_EQ(d.gait->theta_base_body, "hat");
    EXPECT_EQ(d.gait->theta_base_station_m, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(d.gait->head_station_m, (std::array<double, 3>{0, 0.7, 0}));
    EXPECT_EQ(d.gait->leg_length_m, 1.0);
    ASSERT_EQ(d.legs.size(), 2u);
    EXPECT_EQ(d.legs[0].foot, "foot_r");
    EXPECT_EQ(d.legs[1].foot, "foot_l");
  }
}

TEST(ModelBuilder, UnknownFootBodyNamesFileLineAndKey) {
  std::string text = walkerText();
  text.replace(text.find("foot: foot_l}"), 13, "foot: toe_l}");
  const std::string e = walkerErrorOf(text);
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(lineOf(text, "foot: toe_l")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'muscles.legs[1].foot'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown body 'toe_l'"), std::string::npos) << e;
}

TEST(ModelBuilder, FootWithoutContactPointsIsAnError) {
  std::string text = walkerText();
  text.replace(text.find("foot: foot_l}"), 13, "foot: shank_l}");
  const std::string e = walkerErrorOf(text);
  EXPECT_NE(e.find("key 'muscles.legs[1].foot'"), std::string::npos) << e;
  EXPECT_NE(e.find("'shank_l' has no contact points"), std::string::npos) << e;
}

TEST(ModelBuilder, GaitBlockNamesFileLineAndKey) {
  std::string text = walkerText();
  text.replace(text.find("trunk_body: hat"), 15, "trunk_body: torso");
  std::string e = walkerErrorOf(text);
  EXPECT_NE(e.find("bad.yaml:" + std::to_string(lineOf(text, "trunk_body: torso")) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'gait.trunk_body': unknown body 'torso'"), std::string::npos) << e;
  text = walkerText();
  text.replace(text.find("leg_length_m: 1.0"), 17, "leg_length_m: 0");
  e = walkerErrorOf(text);
  EXPECT_NE(e.find("key 'gait.leg_length_m'"), std::string::npos) << e;
  text = walkerText();
  text.replace(text.find("  head_station_m: [0, 0.7, 0]\n"), 30, "");
  e = walkerErrorOf(text);
  EXPECT_NE(e.find("missing required key 'head_station_m'"), std::string::npos) << e;
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {
// One MTU's parameters (the Python module's `model.muscles["SOL_r"]`): read as built, set for that MTU only.
TEST(ModelBuilder, OneMtuCanBeChangedWithoutItsTypeOrTheOtherLeg) {
  ModelDescription d = loadModelDescription(test::sourcePath("models/gh2010_walker.yaml"));
  const std::vector<std::string> names = mtuNames(d);
  ASSERT_EQ(names.size(), 16u);
  EXPECT_EQ(names.front(), "SOL_r");
  MusculotendonParameters sol = mtuParameters(d, "SOL_r");
  EXPECT_EQ(sol.name, "SOL_r");
  EXPECT_EQ(sol.max_isometric_force_N, d.muscle_set.get("SOL").max_isometric_force_N);
  sol.max_isometric_force_N *= 0.25;
  setMtuParameters(&d, sol);
  EXPECT_EQ(mtuParameters(d, "SOL_r").max_isometric_force_N, sol.max_isometric_force_N);
  EXPECT_EQ(mtuParameters(d, "SOL_l").max_isometric_force_N, d.muscle_set.get("SOL").max_isometric_force_N);
  const MusculoskeletalModel model(d);
  for (const auto& m : model.getMuscles())
    if (m.getParameters().name == "SOL_r") EXPECT_EQ(m.getParameters().max_isometric_force_N, sol.max_isometric_force_N);
  try {
    mtuParameters(d, "SOLL_r");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no MTU 'SOLL_r' (did you mean 'SOL_r'?)"), std::string::npos) << e.what();
  }
  sol.max_isometric_force_N = -1;
  EXPECT_THROW(setMtuParameters(&d, sol), InputError);
}
}  // namespace
}  // namespace bioloco
