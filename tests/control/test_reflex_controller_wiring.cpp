// Wiring the reflex controller to a model from what the model file says (control/ReflexControllerWiring.h): the
// gait: block, the legs' feet and joints, the muscle set's roles; and the errors when the model lacks them.
//   ./build/tests/bioloco_tests --gtest_filter='ReflexControllerWiring.*'
#include "bioloco/control/ReflexControllerWiring.h"

#include <gtest/gtest.h>

#include "../support/TestFiles.h"
#include "bioloco/control/ReflexController.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

using test::readFile;
using test::sourcePath;

const ReflexControllerParameters& gh2010() {
  static const ReflexControllerParameters p =
      loadReflexControllerParameters(sourcePath("models/controllers/gh2010_walk.yaml"));
  return p;
}

ModelDescription walker(const std::string& text) {
  return parseModelDescription(text, "walker.yaml", sourcePath("models"));
}

std::string errorOf(const std::string& model_text) {
  try {
    checkReflexControllerFits(walker(model_text), gh2010());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReflexControllerWiring, ShippedWalkersReproduceTheFormerlyInferredWiringBitForBit) {
  // Before the gait: block, the wiring took the trunk as the hip's parent body, Θ's base as the hip joint centre,
  // the head at twice the trunk's COM offset, the leg length as |hip→knee| + |knee→ankle|, the ankle centre as
  // the foot frame's origin and the contact points of the ankle's body (radius ignored). The model files now say
  // so, and must give exactly those numbers (the pinned results depend on them).
  for (const char* file : {"models/gh2010_walker.yaml", "models/gh2010_walker_literal.yaml"}) {
    const ModelDescription desc = loadModelDescription(sourcePath(file));
    const MusculoskeletalModel model(desc);
    const ReflexControllerWiring w = wireReflexController(model, gh2010());
    const SimTK::State s0 = model.defaultState();
    const auto& matter = model.getMatter();
    const SimTK::MobilizedBody& thigh = matter.getMobilizedBody(w.legs[0].hip.mobilizedBodyIndex());
    const SimTK::MobilizedBody& trunk = thigh.getParentMobilizedBody();
    EXPECT_EQ(w.trunk_body, trunk.getMobilizedBodyIndex()) << file;
    EXPECT_EQ(w.trunk_base_body, trunk.getMobilizedBodyIndex());
    EXPECT_EQ(w.trunk_com_station, trunk.getBodyMassCenterStation(s0));
    EXPECT_EQ(w.trunk_base_station, thigh.getInboardFrame(s0).p());
    const SimTK::Vec3 head(desc.gait->head_station_m[0], desc.gait->head_station_m[1], desc.gait->head_station_m[2]);
    EXPECT_EQ(head, 2.0 * trunk.getBodyMassCenterStation(s0));
    const SimTK::MobilizedBody& shank = matter.getMobilizedBody(w.legs[0].knee.mobilizedBodyIndex());
    const SimTK::MobilizedBody& foot = matter.getMobilizedBody(w.legs[0].ankle.mobilizedBodyIndex());
    EXPECT_EQ(w.leg_length_m, shank.getInboardFrame(s0).p().norm() + foot.getInboardFrame(s0).p().norm());
    for (int leg = 0; leg < 2; ++leg) {
      const ReflexLegWiring& L = w.legs[leg];
      const std::string& sfx = desc.legs[leg].suffix;
      EXPECT_EQ(L.ankle_body, L.ankle.mobilizedBodyIndex());
      EXPECT_EQ(L.ankle_station, SimTK::Vec3(0));
      std::vector<SimTK::Vec3> former;
      for (const auto& p : desc.contact_points)
        if (model.getBody(p.body).getMobilizedBodyIndex() == L.ankle_body)
          former.emplace_back(p.position_m[0], p.position_m[1], p.position_m[2]);
      ASSERT_EQ(L.contact_stations.size(), former.size());
      for (std::size_t i = 0; i < former.size(); ++i) {
        EXPECT_EQ(L.contact_stations[i].body, L.ankle_body);
        EXPECT_EQ(L.contact_stations[i].station_m, former[i]);
        EXPECT_EQ(L.contact_stations[i].radius_m, 0.0);
      }
      // Roles resolve to the MTUs of the same name, in the model's channel order.
      for (ReflexRole r : kReflexRoles) {
        const int k = L.role_mtus[static_cast<int>(r)];
        EXPECT_EQ(L.types[k], toString(r));
        EXPECT_EQ(L.channels[k], model.getMuscleChannel(std::string(toString(r)) + sfx));
        EXPECT_EQ(L.mtus[k], &model.getMuscle(std::string(toString(r)) + sfx));
      }
    }
    EXPECT_EQ(w.ground_height_m, 0.0);
  }
}

TEST(ReflexControllerWiring, MissingGaitBlockIsAnInputErrorWhenTheReflexControllerNeedsIt) {
  std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
  const auto from = text.find("gait:\n"), to = text.find("\n\n", from);
  ASSERT_NE(from, std::string::npos);
  text.erase(from, to - from);
  EXPECT_FALSE(walker(text).gait.has_value());  // a model without a gait controller needs none
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("key 'gait': missing"), std::string::npos) << e;
  EXPECT_NE(e.find("leg_length_m"), std::string::npos) << e;  // says what the block holds
}

TEST(ReflexControllerWiring, LegWithoutFootIsAnInputErrorAtTheLeg) {
  std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
  text.replace(text.find(", foot: foot_l}"), 15, "}");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("walker.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'muscles.legs[1].foot': missing"), std::string::npos) << e;
}

TEST(ReflexControllerWiring, TheReflexLawsCoupleExactlyTwoLegs) {
  std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
  const std::string left = "    - {suffix: _l, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}, foot: foot_l}\n";
  const auto pos = text.find(left);
  ASSERT_NE(pos, std::string::npos);
  text.insert(pos + left.size(), "    - {suffix: _x, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}, foot: foot_l}\n");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("key 'muscles.legs': the reflex controller couples exactly two legs"), std::string::npos) << e;
  EXPECT_NE(e.find("this model has 3"), std::string::npos) << e;
}

TEST(ReflexControllerWiring, ALegWithoutARoleNamesTheMissingMtu) {
  std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
  text.replace(text.find("foot: foot_r}"), 13, "foot: foot_r, muscles: [SOL, TA, GAS, VAS, HAM, GLU, HFL]}");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("key 'muscles.legs[0].muscles'"), std::string::npos) << e;
  EXPECT_NE(e.find("the reflex laws need the MTUs RF_r ("), std::string::npos) << e;
}

TEST(ReflexControllerWiring, ContactSensingUsesEachContactPointsRadius) {
  // The walker in its default pose, lifted 3 cm: the heel and ball centres are ~2.75 cm above the ground. With
  // point contacts (radius 0) the feet are in the air; with 5 cm spheres they touch (height ≤ ground + radius).
  for (const double radius : {0.0, 0.05}) {
    std::string text = readFile(sourcePath("models/gh2010_walker.yaml"));
    for (const char* point : {"heel_r", "ball_r", "heel_l", "ball_l"}) {
      const std::string key = std::string("{name: ") + point + ", body: ";
      const auto at = text.find(key);
      ASSERT_NE(at, std::string::npos);
      text.insert(text.find('}', at), ", radius_m: " + std::to_string(radius));
    }
    const ModelDescription desc = walker(text);
    MusculoskeletalModel model(desc);
    const ReflexControllerWiring w = wireReflexController(model, gh2010());
    EXPECT_EQ(w.legs[0].contact_stations[0].radius_m, radius);
    ReflexController controller(model.updForces(), model.getMatter(), w, gh2010());
    model.updSystem().realizeTopology();
    SimTK::State s = model.defaultState();
    model.setPose(s, {{"pelvis_ty", desc.default_pose.at("pelvis_ty") + 0.03}});
    model.getSystem().realize(s, SimTK::Stage::Position);
    const double heel = model.getBody("foot_r").findStationLocationInGround(s, SimTK::Vec3(-0.04, 0, 0))[1];
    ASSERT_GT(heel, 0.02);
    ASSERT_LT(heel, 0.03);
    EXPECT_EQ(controller.isFootInContact(s, 0), radius > 0) << radius;
    EXPECT_EQ(controller.isFootInContact(s, 1), radius > 0) << radius;
  }
}

}  // namespace
}  // namespace bioloco
