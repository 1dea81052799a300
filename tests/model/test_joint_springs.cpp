// Two model-format additions for the 3D humanoid (docs/model_format.md): a soft limit's own stiffness, and joint
// springs (a Simbody MobilityLinearSpring on a coordinate, e.g. the paper's toe joint, §4.4).
#include <gtest/gtest.h>

#include <string>

#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {
namespace {

std::string pinModel(const std::string& extra) {
  return "format: bioloco-model/1\ngravity_mps2: [0, -9.81, 0]\n"
         "bodies:\n  - {name: link, parent: ground, mobilizer: pin, mass_kg: 1, com_m: [0, -0.5, 0], "
         "inertia_kgm2: [0.1, 0.1, 0.1]}\n"
         "coordinates:\n  - {name: hinge, body: link, q: 0, type: rotational, offset_deg: 90, sign: -1}\n" + extra;
}

TEST(SoftLimitStiffness, ASoftLimitMayHaveItsOwnStiffness) {
  const ModelDescription d = parseModelDescription(
      pinModel("soft_limits:\n  stiffness_Nm_per_deg: 0.3\n  max_velocity_deg_per_s: 30\n  limits:\n"
               "    - {coordinate: hinge, upper_deg: 120}\n"
               "    - {coordinate: hinge, lower_deg: 10, stiffness_Nm_per_deg: 5}\n"),
      "pin.yaml", ".");
  ASSERT_EQ(d.soft_limits.size(), 2u);
  EXPECT_NEAR(d.soft_limits[0].stiffness_Nm_per_rad, 0.3 / kRadPerDeg, 1e-12);  // the block's
  EXPECT_NEAR(d.soft_limits[1].stiffness_Nm_per_rad, 5 / kRadPerDeg, 1e-12);    // its own
  EXPECT_NEAR(d.soft_limits[1].max_velocity_rad_per_s, 30 * kRadPerDeg, 1e-12);
  try {
    parseModelDescription(pinModel("soft_limits:\n  stiffness_Nm_per_deg: 0.3\n  max_velocity_deg_per_s: 30\n"
                                   "  limits:\n    - {coordinate: hinge, lower_deg: 10, stiffness_Nm_per_deg: -1}\n"),
                          "pin.yaml", ".");
    FAIL() << "a negative stiffness accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("soft_limits.limits[0].stiffness_Nm_per_deg"), std::string::npos) << e.what();
  }
}

TEST(JointSprings, AJointSpringPullsTheCoordinateToItsTarget) {
  // φ = 90° − q; spring 12 N·m/rad towards φ₀ = 100°: at φ = 80° the torque on φ is +12·(20° in rad), which on
  // q (= 90° − φ) is the generalized force −12·(20° in rad).
  const MusculoskeletalModel m(parseModelDescription(
      pinModel("joint_springs:\n  - {coordinate: hinge, stiffness_Nm_per_rad: 12, target_deg: 100}\n"), "pin.yaml", "."));
  SimTK::State s = m.defaultState();
  m.setPose(s, {{"hinge", 80}});
  m.getSystem().realize(s, SimTK::Stage::Dynamics);
  EXPECT_NEAR(m.getJointSpringTorque(s, "hinge"), 12 * 20 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(m.getSystem().getMobilityForces(s, SimTK::Stage::Dynamics)[0], -12 * 20 * kRadPerDeg, 1e-12);
  // Bad entries name file, line and key.
  const auto expectError = [](const std::string& extra, const std::string& key, const std::string& words) {
    try {
      parseModelDescription(pinModel(extra), "pin.yaml", ".");
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("pin.yaml:"), std::string::npos) << w;
      EXPECT_NE(w.find(key), std::string::npos) << w;
      EXPECT_NE(w.find(words), std::string::npos) << w;
    }
  };
  expectError("joint_springs:\n  - {coordinate: elbow, stiffness_Nm_per_rad: 1, target_deg: 0}\n",
              "joint_springs[0].coordinate", "unknown coordinate 'elbow'");
  expectError("joint_springs:\n  - {coordinate: hinge, stiffness_Nm_per_rad: 1, target_deg: 0, damping: 1}\n",
              "joint_springs[0]", "damping");
  expectError("joint_springs:\n  - {coordinate: hinge, stiffness_Nm_per_rad: 0, target_deg: 0}\n",
              "joint_springs[0].stiffness_Nm_per_rad", "");
}

}  // namespace
}  // namespace bioloco
