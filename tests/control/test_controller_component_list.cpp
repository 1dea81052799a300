// A components list kept as file entries: parameters read and set by their parameter-table names (the optimizer's
// `components.<component>.<path>`), includes expanded, copies independent, bad names reported.
#include <gtest/gtest.h>

#include "../support/TestFiles.h"
#include "bioloco/control/ArmSwing.h"
#include "bioloco/control/ControllerComponentList.h"
#include "bioloco/control/JointPdServo.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

ControllerComponentList postureList() {
  const YamlNode list = YamlNode::loadString(
      "components:\n  - {type: include, file: humanoid3d_walk_posture.yaml}\n", "scenario.yaml")["components"];
  return ControllerComponentList::parse(list, test::sourcePath("models/controllers"));
}

TEST(ControllerComponentList, ParametersAreReadAndSetByTheirTableNames) {
  ControllerComponentList l = postureList();
  ASSERT_EQ(l.size(), 2);
  EXPECT_EQ(l.names(), (std::vector<std::string>{"out_of_plane", "arms"}));
  EXPECT_EQ(l.get("arms", "alpha_arm"), -0.25);
  EXPECT_EQ(l.get("out_of_plane", "servos.hip_adduction_r.swing_balance.c_d_rad_per_m"), 0.5);
  EXPECT_EQ(l.get("out_of_plane", "servos.subtalar_l.stance.kp_Nm_per_rad"), 120);
  const ControllerComponentList before = l;
  l.set("arms", "alpha_arm", -0.4);
  l.set("arms", "theta_de_deg", 25);
  l.set("out_of_plane", "servos.hip_adduction_l.swing_balance.c_v_rad_s_per_m", 0.123456789012345678);
  EXPECT_EQ(l.get("arms", "alpha_arm"), -0.4);
  EXPECT_EQ(l.get("out_of_plane", "servos.hip_adduction_l.swing_balance.c_v_rad_s_per_m"), 0.123456789012345678);
  EXPECT_EQ(before.get("arms", "alpha_arm"), -0.25);  // copies are independent
  // The components made from the list carry the new values, in the model's units.
  ControllerDescription d;
  d.components = l.factories();
  const GaitSimulation sim(loadModelDescription(test::sourcePath("models/humanoid3d.yaml")), d);
  const auto& arms = dynamic_cast<const ArmSwing&>(sim.controllers().component(1));
  EXPECT_EQ(arms.parameters().alpha_arm, -0.4);
  EXPECT_NEAR(arms.parameters().theta_de_rad, 25 * SimTK::Pi / 180, 1e-15);
  const auto& servos = dynamic_cast<const JointPdServo&>(sim.controllers().component(0));
  bool found = false;
  for (const auto& s : servos.parameters().servos)
    if (s.coordinate == "hip_adduction_l") found = s.c_v_rad_s_per_m == 0.123456789012345678;
  EXPECT_TRUE(found);
  // toYaml() is a components block that parses back to the same values.
  const ControllerComponentList again = ControllerComponentList::parse(
      YamlNode::loadString("components:\n" + l.toYaml(), "again.yaml")["components"], test::sourcePath("models"));
  EXPECT_EQ(again.get("arms", "alpha_arm"), -0.4);
  EXPECT_EQ(again.get("out_of_plane", "servos.subtalar_l.stance.kp_Nm_per_rad"), 120);
}

TEST(ControllerComponentList, UnknownComponentsAndPathsAreNamed) {
  const ControllerComponentList l = postureList();
  try {
    l.get("legs", "alpha_arm");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out_of_plane, arms"), std::string::npos) << e.what();
  }
  try {
    l.get("arms", "alpha_arms");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_arm"), std::string::npos) << e.what();  // the suggestion
  }
  EXPECT_THROW(l.get("out_of_plane", "servos.knee_r.kp_Nm_per_rad"), InputError);  // no such servo
  EXPECT_THROW(l.get("out_of_plane", "servos"), InputError);                        // not a number
  // Two components with one name cannot be addressed: refused at parse.
  EXPECT_THROW(ControllerComponentList::parse(
                   YamlNode::loadString("components:\n  - {type: include, file: humanoid3d_walk_posture.yaml}\n"
                                        "  - {type: include, file: humanoid3d_walk_posture.yaml}\n", "twice.yaml")
                       ["components"], test::sourcePath("models/controllers")),
               InputError);
}

}  // namespace
}  // namespace bioloco
