// GH2010 soft joint limits (Geyer & Herr 2010).
#include <gtest/gtest.h>

#include "bioloco/model/SoftJointLimitForce.h"

namespace bioloco {
namespace {

SoftJointLimitParameters knee() {
  SoftJointLimitParameters p;
  p.upper_rad = 175 * SimTK::Pi / 180;
  p.stiffness_Nm_per_rad = 0.3 * 180 / SimTK::Pi;  // 0.3 N·m/deg
  p.max_velocity_rad_per_s = SimTK::Pi / 180;      // 1 deg/s
  return p;
}

TEST(SoftJointLimit, ZeroInsideTheRange) {
  SoftJointLimitParameters p = knee();
  p.lower_rad = 70 * SimTK::Pi / 180;
  for (double deg = 71; deg < 175; deg += 5)
    for (double w : {-5.0, 0.0, 5.0}) EXPECT_EQ(SoftJointLimitForce::torque(p, deg * SimTK::Pi / 180, w), 0.0);
}

TEST(SoftJointLimit, PushesBackDampsAndNeverPulls) {
  const SoftJointLimitParameters p = knee();
  const double over = p.upper_rad.value() + 0.1;
  EXPECT_NEAR(SoftJointLimitForce::torque(p, over, 0.0), -p.stiffness_Nm_per_rad * 0.1, 1e-12);
  EXPECT_LT(SoftJointLimitForce::torque(p, over, 1.0), SoftJointLimitForce::torque(p, over, 0.0));  // moving further
  EXPECT_EQ(SoftJointLimitForce::torque(p, over, -1.0), 0.0);  // returning faster than ω_max: no pull
  SoftJointLimitParameters ankle;
  ankle.lower_rad = 70 * SimTK::Pi / 180;
  ankle.stiffness_Nm_per_rad = p.stiffness_Nm_per_rad;
  ankle.max_velocity_rad_per_s = p.max_velocity_rad_per_s;
  EXPECT_GT(SoftJointLimitForce::torque(ankle, ankle.lower_rad.value() - 0.05, 0.0), 0.0);
  EXPECT_EQ(SoftJointLimitForce::torque(ankle, ankle.lower_rad.value() - 0.05, 1.0), 0.0);
}

TEST(SoftJointLimit, ForceElementAppliesTorqueAndIntegratesItsSquare) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
  SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  // φ = π + q: the knee convention of the test leg.
  const JointCoordinate coord("knee", pin, 0, SimTK::Pi, +1);
  SoftJointLimitForce limit(forces, matter, coord, knee());
  system.realizeTopology();
  SimTK::State s = system.getDefaultState();
  coord.setAngle(matter, s, knee().upper_rad.value() + 0.05);
  system.realize(s, SimTK::Stage::Acceleration);
  const double tau = limit.getTorque(s);
  EXPECT_NEAR(tau, -knee().stiffness_Nm_per_rad * 0.05, 1e-12);
  EXPECT_NEAR(system.getMobilityForces(s, SimTK::Stage::Dynamics)[0], tau, 1e-12);
  // Held in place by a lock, ∫τ² dt grows at τ².
  pin.lock(s);
  SimTK::RungeKuttaMersonIntegrator integ(system);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  ts.stepTo(0.5);
  EXPECT_NEAR(limit.getIntegratedSquaredTorque(integ.getState()), tau * tau * 0.5, 1e-9);
}

}  // namespace
}  // namespace bioloco
