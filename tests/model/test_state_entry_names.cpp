// StateEntryNames: every q, u and z entry of a model's State is named after its coordinate, body, MTU or limit.
#include <gtest/gtest.h>

#include "../support/TestFiles.h"
#include "bioloco/model/StateEntryNames.h"

namespace bioloco {
namespace {

TEST(StateEntryNames, NamesCoordinatesMusclesAndLimitsOfTheWalker) {
  const MusculoskeletalModel model(loadModelDescription(test::sourcePath("models/gh2010_walker.yaml")));
  const SimTK::State s = model.defaultState();
  const StateEntryNames names(model, s);
  ASSERT_EQ(names.numQ(), s.getNQ());
  ASSERT_EQ(names.numU(), s.getNU());
  ASSERT_EQ(names.numZ(), s.getNZ());
  // A coordinate's q and u, at the indices JointCoordinate reads.
  const JointCoordinate& knee = model.getCoordinate("knee_r");
  const auto& body = model.getMatter().getMobilizedBody(knee.mobilizedBodyIndex());
  EXPECT_EQ(names.q(body.getFirstQIndex(s) + knee.which()), "coordinate knee_r");
  EXPECT_EQ(names.u(body.getFirstUIndex(s) + knee.whichU()), "speed of coordinate knee_r");
  // An MTU's three Z states, by channel.
  const int channel = model.getMuscleChannel("SOL_r");
  const int z = model.getMuscle("SOL_r").getFirstZIndexInState(s);
  const std::string mtu = "MTU SOL_r (channel " + std::to_string(channel) + "): ";
  EXPECT_EQ(names.z(z), mtu + "activation");
  EXPECT_EQ(names.z(z + 1), mtu + "normalized fiber length");
  EXPECT_EQ(names.z(z + 2), mtu + "metabolic energy");
  // The value at that index is the MTU's own state.
  EXPECT_EQ(s.getZ()[z + 1], model.getMuscle("SOL_r").getNormalizedFiberLength(s));
  const SoftJointLimitForce& limit = model.getSoftLimit("ankle_l");
  EXPECT_EQ(names.z(limit.getZIndexInState(s)), "soft joint limit of ankle_l: integral of torque squared");
  // Nothing is left unnamed.
  for (int i = 0; i < names.numQ(); ++i) EXPECT_FALSE(names.q(i).empty()) << i;
  for (int i = 0; i < names.numU(); ++i) EXPECT_FALSE(names.u(i).empty()) << i;
  for (int i = 0; i < names.numZ(); ++i) EXPECT_FALSE(names.z(i).empty()) << i;
}

TEST(StateEntryNames, NamesMobilizerEntriesWithoutACoordinateByTheirBody) {
  // The 3-D humanoid's free pelvis: its quaternion q0..q3 and angular speeds u0..u2 have no coordinate.
  const MusculoskeletalModel model(loadModelDescription(test::sourcePath("models/humanoid3d.yaml")));
  const SimTK::State s = model.defaultState();
  const StateEntryNames names(model, s);
  const auto& root = model.getRootBody();
  const std::string rootName = model.getDescription().bodies.front().name;
  EXPECT_EQ(names.q(root.getFirstQIndex(s)), "body " + rootName + ", mobilizer q 0");
  EXPECT_EQ(names.u(root.getFirstUIndex(s)), "body " + rootName + ", mobilizer u 0");
}

}  // namespace
}  // namespace bioloco
