// The paper's 3D humanoid (models/humanoid3d.yaml, docs/walker3d.md): 30 joint DOFs on a free pelvis, 70 kg, the
// standing COM height and leg length of a 180 cm male, a mirror-symmetric left side, standing under the PD
// composition; the 3D GH2010 contact on a free box (static penetration, sliding friction in x and z); the toe
// spring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "../support/TestFiles.h"
#include "bioloco/control/ControllerSetup.h"
#include "bioloco/control/ReflexControllerWiring.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

using SimTK::Vec3;

const std::string kModel = "models/humanoid3d.yaml";
const std::string kStand = "models/controllers/humanoid3d_stand_pd.yaml";

ModelDescription humanoid() { return loadModelDescription(test::sourcePath(kModel)); }

/** "foot_r" -> "foot_l" (and "_l" -> "_r"); names without a side suffix stay. */
std::string mirrorName(const std::string& n) {
  if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) return n.substr(0, n.size() - 2) + "_l";
  if (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0) return n.substr(0, n.size() - 2) + "_r";
  return n;
}
bool isRight(const std::string& n) { return n != mirrorName(n) && n.back() == 'r'; }

/** Reflection through the sagittal plane: z -> −z. */
Vec3 mirror(const Vec3& v) { return Vec3(v[0], v[1], -v[2]); }
SimTK::Mat33 mirror(const SimTK::Mat33& R) {
  const SimTK::Mat33 M(1, 0, 0, 0, 1, 0, 0, 0, -1);
  return M * R * M;
}

/** Lowest point of any contact sphere along +y (m). */
double lowestContactHeight(const MusculoskeletalModel& m, const SimTK::State& s) {
  const auto& c = m.getContact();
  double low = 1e30;
  for (int i = 0; i < c.getNumPoints(); ++i) {
    const auto& p = c.getPoint(i);
    low = std::min(low, m.getMatter().getMobilizedBody(p.body).findStationLocationInGround(s, p.station_m)[1] - p.radius_m);
  }
  return low;
}

// ---------------------------------------------------------------------------------------------------------
// Structure and anthropometry.

TEST(Humanoid3d, Has30JointDofsOnAFreePelvisEachWithAnOpenSimName) {
  const ModelDescription d = humanoid();
  const MusculoskeletalModel m(d);
  const SimTK::State s = m.defaultState();
  const SimTK::MobilizedBody& root = m.getRootBody();
  EXPECT_EQ(root.getMobilizedBodyIndex(), m.getBody("pelvis").getMobilizedBodyIndex());
  EXPECT_EQ(root.getNumU(s), 6);  // free: 3 rotations (quaternion) + 3 translations
  int jointDofs = 0;
  for (const auto& b : d.bodies)
    if (b.name != "pelvis") jointDofs += m.getBody(b.name).getNumU(s);
  EXPECT_EQ(jointDofs, 30);
  EXPECT_EQ(s.getNU(), 36);
  // Every joint DOF is a named rotational coordinate with a distinct OpenSim (clinical) name, and the three pelvis
  // translations are pelvis_tx, _ty, _tz.
  std::set<std::pair<std::string, int>> covered;
  std::set<std::string> clinical;
  int rotational = 0;
  for (const auto& c : d.coordinates) {
    EXPECT_FALSE(c.clinical_name.empty()) << c.name;
    EXPECT_TRUE(clinical.insert(c.clinical_name).second) << "duplicate clinical name " << c.clinical_name;
    if (!c.rotational) {
      EXPECT_EQ(c.body, "pelvis");
      continue;
    }
    ++rotational;
    EXPECT_TRUE(covered.insert({c.body, c.q_index}).second) << c.name;
  }
  EXPECT_EQ(rotational, 30);
  EXPECT_EQ(covered.size(), 30u);
  for (const char* n : {"pelvis_tx", "pelvis_ty", "pelvis_tz", "hip_flexion_r", "hip_adduction_r", "hip_rotation_r",
                        "knee_angle_r", "ankle_angle_r", "subtalar_angle_r", "mtp_angle_r", "lumbar_extension",
                        "lumbar_bending", "lumbar_rotation", "arm_flex_l", "arm_add_l", "arm_rot_l", "elbow_flex_l",
                        "pro_sup_l", "neck_extension"})
    EXPECT_TRUE(clinical.count(n)) << n;
  // Mobilizer kinds: gimbal (3), universal (2), pin (1), welded hands.
  EXPECT_EQ(d.findBody("thigh_r")->mobilizer, MobilizerType::Gimbal);
  EXPECT_EQ(d.findBody("trunk")->mobilizer, MobilizerType::Gimbal);
  EXPECT_EQ(d.findBody("head")->mobilizer, MobilizerType::Gimbal);
  EXPECT_EQ(d.findBody("upper_arm_l")->mobilizer, MobilizerType::Gimbal);
  EXPECT_EQ(d.findBody("lower_arm_l")->mobilizer, MobilizerType::Universal);
  EXPECT_EQ(d.findBody("foot_r")->mobilizer, MobilizerType::Universal);
  EXPECT_EQ(d.findBody("shank_r")->mobilizer, MobilizerType::Pin);
  EXPECT_EQ(d.findBody("toes_r")->mobilizer, MobilizerType::Pin);
  EXPECT_EQ(d.findBody("hand_r")->mobilizer, MobilizerType::Weld);
  // 8 GH2010 MTUs per leg on the sagittal inner angles; 12 contact spheres.
  EXPECT_EQ(m.getMuscles().size(), 16u);
  EXPECT_EQ(m.getMuscleChannel("SOL_l"), 8);
  EXPECT_EQ(m.getContact().getNumPoints(), 12);
}

TEST(Humanoid3d, SagittalLegCoordinatesUseTheGh2010InnerAngles) {
  const ModelDescription d = humanoid();
  const MusculoskeletalModel m(d);
  SimTK::State s = m.defaultState();
  const auto& matter = m.getMatter();
  // Raw q (OpenSim's hip_flexion, knee_angle, ankle_angle): 20° hip flexion, 30° knee flexion (knee_angle −30°),
  // 10° plantarflexion (ankle_angle −10°) -> inner angles 160°, 150°, 100°.
  for (const char* side : {"_r", "_l"}) {
    const std::string sd = side;
    const auto& hip = m.getCoordinate("hip" + sd);
    const auto& knee = m.getCoordinate("knee" + sd);
    const auto& ankle = m.getCoordinate("ankle" + sd);
    matter.getMobilizedBody(hip.mobilizedBodyIndex()).setOneQ(s, hip.which(), 20 * kRadPerDeg);
    matter.getMobilizedBody(knee.mobilizedBodyIndex()).setOneQ(s, knee.which(), -30 * kRadPerDeg);
    matter.getMobilizedBody(ankle.mobilizedBodyIndex()).setOneQ(s, ankle.which(), -10 * kRadPerDeg);
    EXPECT_NEAR(hip.angle(matter, s) / kRadPerDeg, 160, 1e-9);
    EXPECT_NEAR(knee.angle(matter, s) / kRadPerDeg, 150, 1e-9);
    EXPECT_NEAR(ankle.angle(matter, s) / kRadPerDeg, 100, 1e-9);
    EXPECT_EQ(d.findCoordinate("hip" + sd)->clinical_name, "hip_flexion" + sd);
    EXPECT_EQ(d.findCoordinate("knee" + sd)->clinical_name, "knee_angle" + sd);
    EXPECT_EQ(d.findCoordinate("ankle" + sd)->clinical_name, "ankle_angle" + sd);
  }
  m.getSystem().realize(s, SimTK::Stage::Position);
  // Hip flexion swings the thigh forward (+x), knee flexion the foot backward, plantarflexion the toes down.
  const Vec3 kneePos = m.getBody("shank_r").getBodyOriginLocation(s), hipPos = m.getBody("thigh_r").getBodyOriginLocation(s);
  EXPECT_GT(kneePos[0], hipPos[0]);
  const SimTK::Rotation shankInThigh = ~m.getBody("thigh_r").getBodyRotation(s) * m.getBody("shank_r").getBodyRotation(s);
  EXPECT_NEAR(shankInThigh.convertRotationToBodyFixedXYZ()[2] / kRadPerDeg, -30, 1e-9);
  // The legs carry the GH2010 limits (inner angles), the toes the paper's spring.
  EXPECT_NEAR(*m.getSoftLimit("knee_r").getParameters().upper_rad / kRadPerDeg, 175, 1e-12);
  EXPECT_NEAR(*m.getSoftLimit("hip_l").getParameters().upper_rad / kRadPerDeg, 230, 1e-12);
  EXPECT_NEAR(*m.getSoftLimit("ankle_l").getParameters().lower_rad / kRadPerDeg, 70, 1e-12);
  EXPECT_NEAR(m.getSoftLimit("ankle_r").getParameters().stiffness_Nm_per_rad, 0.3 / kRadPerDeg, 1e-9);
}

TEST(Humanoid3d, Weighs70KgWithAStandingComAt055StatureAndAnHamnerLegLength) {
  const ModelDescription d = humanoid();
  EXPECT_NEAR(d.totalMass(), 70.0, 1e-6);
  const MusculoskeletalModel m(d);
  SimTK::State s = m.defaultState();
  EXPECT_NEAR(m.getMatter().calcSystemMass(s), 70.0, 1e-6);
  // Standing pose (default_pose): COM height above the floor (the lowest contact point) ≈ 0.55 × 1.80 m.
  m.getSystem().realize(s, SimTK::Stage::Position);
  const double comHeight = m.getCenterOfMass(s)[1] - lowestContactHeight(m, s);
  EXPECT_GT(comHeight, 0.53 * 1.80);
  EXPECT_LT(comHeight, 0.57 * 1.80);
  EXPECT_NEAR(comHeight, 0.9645, 0.001);  // measured: 0.536 × 1.80 m (docs/walker3d.md, "Heights")
  EXPECT_NEAR(m.getCenterOfMass(s)[2], 0.0, 1e-12);  // symmetric
  // Leg length, hip to ankle joint centre with the leg straight (all q = 0): Hamner's thigh (−0.0041, −0.3959) and
  // shank 0.43 m.
  SimTK::State z = m.getSystem().getDefaultState();
  m.getSystem().realize(z, SimTK::Stage::Position);
  for (const char* side : {"_r", "_l"}) {
    const double leg = (m.getBody(std::string("foot") + side).getBodyOriginLocation(z) -
                        m.getBody(std::string("thigh") + side).getBodyOriginLocation(z)).norm();
    EXPECT_GT(leg, 0.82);
    EXPECT_LT(leg, 0.84);
    EXPECT_NEAR(leg, std::sqrt(0.0041 * 0.0041 + 0.8259 * 0.8259), 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Mirror symmetry.

TEST(Humanoid3d, LeftBodiesAreTheMirrorImageOfTheRightOnes) {
  const ModelDescription d = humanoid();
  int pairs = 0;
  for (const auto& r : d.bodies) {
    if (!isRight(r.name)) {
      // A central body lies on the plane of symmetry.
      if (mirrorName(r.name) == r.name) {
        EXPECT_EQ(r.com_m[2], 0.0) << r.name;
        EXPECT_EQ(r.inertia_products_kgm2[1], 0.0) << r.name;  // Ixz
        EXPECT_EQ(r.inertia_products_kgm2[2], 0.0) << r.name;  // Iyz
        EXPECT_EQ(r.parent_frame.position_m[2], 0.0) << r.name;
      }
      continue;
    }
    const BodyDescription* l = d.findBody(mirrorName(r.name));
    ASSERT_NE(l, nullptr) << r.name;
    ++pairs;
    EXPECT_EQ(l->parent, mirrorName(r.parent)) << r.name;
    EXPECT_EQ(l->mobilizer, r.mobilizer) << r.name;
    EXPECT_EQ(l->mass_kg, r.mass_kg) << r.name;
    EXPECT_EQ(l->com_m[0], r.com_m[0]) << r.name;
    EXPECT_EQ(l->com_m[1], r.com_m[1]) << r.name;
    EXPECT_EQ(l->com_m[2], -r.com_m[2]) << r.name;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(l->inertia_moments_kgm2[i], r.inertia_moments_kgm2[i]) << r.name;
    EXPECT_EQ(l->inertia_products_kgm2[0], r.inertia_products_kgm2[0]) << r.name;   // Ixy
    EXPECT_EQ(l->inertia_products_kgm2[1], -r.inertia_products_kgm2[1]) << r.name;  // Ixz
    EXPECT_EQ(l->inertia_products_kgm2[2], -r.inertia_products_kgm2[2]) << r.name;  // Iyz
    EXPECT_EQ(l->parent_frame.position_m[0], r.parent_frame.position_m[0]) << r.name;
    EXPECT_EQ(l->parent_frame.position_m[1], r.parent_frame.position_m[1]) << r.name;
    EXPECT_EQ(l->parent_frame.position_m[2], -r.parent_frame.position_m[2]) << r.name;
    EXPECT_EQ(l->child_frame.position_m[2], -r.child_frame.position_m[2]) << r.name;
    // (The frame rotations differ: the left mobilizer axes are mirrored so that each left coordinate means what the
    // right one does; the next test checks the resulting poses.)
  }
  EXPECT_EQ(pairs, 7);  // upper arm, lower arm, hand, thigh, shank, foot, toes
}

TEST(Humanoid3d, MirroredCoordinateValuesGiveTheMirroredPose) {
  // Any right-side pose, copied to the left coordinates by name, gives the left bodies and contact points the
  // mirror image of the right ones (so each left coordinate means what the right one does), with the central
  // DOFs out of the sagittal plane at 0 and the pelvis upright.
  const ModelDescription d = humanoid();
  const MusculoskeletalModel m(d);
  SimTK::State s = m.defaultState();
  const auto& matter = m.getMatter();
  double v = 7;
  std::map<std::string, double> pose;
  for (const auto& c : d.coordinates)
    if (isRight(c.name)) {
      v = std::fmod(v * 1.7 + 5, 40) - 20;  // a spread of angles in −20..20 deg
      pose[c.name] = (c.offset / kRadPerDeg) + c.sign * v;
      pose[mirrorName(c.name)] = pose[c.name];
    }
  pose["lumbar_extension"] = 4;
  pose["neck_extension"] = -6;
  pose["pelvis_tx"] = 0.3;
  m.setPose(s, pose);
  for (const auto& b : d.bodies) {
    if (!isRight(b.name)) continue;
    const SimTK::Transform Xr = m.getBody(b.name).getBodyTransform(s), Xl = m.getBody(mirrorName(b.name)).getBodyTransform(s);
    const Vec3 dp = Xl.p() - mirror(Xr.p());
    EXPECT_LT(dp.norm(), 1e-12) << b.name;
    const SimTK::Mat33 dR = Xl.R().asMat33() - mirror(Xr.R().asMat33());
    EXPECT_LT(dR.norm(), 1e-12) << b.name;
    const Vec3 comR = m.getBody(b.name).findStationLocationInGround(s, Vec3(b.com_m[0], b.com_m[1], b.com_m[2]));
    const BodyDescription& bl = *d.findBody(mirrorName(b.name));
    const Vec3 comL = m.getBody(bl.name).findStationLocationInGround(s, Vec3(bl.com_m[0], bl.com_m[1], bl.com_m[2]));
    EXPECT_LT((comL - mirror(comR)).norm(), 1e-12) << b.name;
  }
  EXPECT_NEAR(m.getCenterOfMass(s)[2], 0.0, 1e-12);
  // Contact spheres: same radius, mirrored centres.
  const auto& c = m.getContact();
  int pairs = 0;
  for (int i = 0; i < c.getNumPoints(); ++i) {
    const auto& p = c.getPoint(i);
    if (!isRight(p.name)) continue;
    const auto& q = c.getPoint(c.getPointIndex(mirrorName(p.name)));
    ++pairs;
    EXPECT_EQ(q.radius_m, p.radius_m) << p.name;
    const Vec3 gp = matter.getMobilizedBody(p.body).findStationLocationInGround(s, p.station_m);
    const Vec3 gq = matter.getMobilizedBody(q.body).findStationLocationInGround(s, q.station_m);
    EXPECT_LT((gq - mirror(gp)).norm(), 1e-12) << p.name;
  }
  EXPECT_EQ(pairs, 6);
}

TEST(Humanoid3d, LeftMtusAndLimitsActOnTheMirroredCoordinates) {
  const ModelDescription d = humanoid();
  ASSERT_EQ(d.legs.size(), 2u);
  EXPECT_EQ(d.legs[0].suffix, "_r");
  EXPECT_EQ(d.legs[1].suffix, "_l");
  for (const auto& [joint, coord] : d.legs[0].joints) EXPECT_EQ(d.legs[1].joints.at(joint), mirrorName(coord));
  EXPECT_EQ(d.legs[1].muscles, d.legs[0].muscles);
  // Behaviourally: an asymmetric leg pose and its side-swapped copy give each left MTU the length its right twin had.
  const MusculoskeletalModel m(d);
  const std::map<std::string, double> a = {{"hip_r", 150}, {"knee_r", 120}, {"ankle_r", 100},
                                           {"hip_l", 200}, {"knee_l", 170}, {"ankle_l", 80}};
  std::map<std::string, double> b;
  for (const auto& [n, x] : a) b[mirrorName(n)] = x;
  SimTK::State sa = m.defaultState(), sb = m.defaultState();
  m.setPose(sa, a);
  m.setPose(sb, b);
  m.getSystem().realize(sa, SimTK::Stage::Velocity);
  m.getSystem().realize(sb, SimTK::Stage::Velocity);
  for (const auto& mtu : m.getMuscles()) {
    const std::string& n = mtu.getParameters().name;
    if (!isRight(n)) continue;
    const double lr = mtu.getOutputs(sa).kin.mtu_length_m;
    const double ll = m.getMuscle(mirrorName(n)).getOutputs(sb).kin.mtu_length_m;
    EXPECT_NEAR(ll, lr, 1e-12) << n;
    EXPECT_NE(m.getMuscle(mirrorName(n)).getOutputs(sa).kin.mtu_length_m, lr) << n << " (the pose is asymmetric)";
  }
  // Soft limits and springs come in mirrored pairs with equal constants.
  for (const auto& l : m.getSoftLimits()) {
    const std::string& n = l.getCoordinate().name();
    const auto& p = l.getParameters();
    const auto& q = m.getSoftLimit(mirrorName(n)).getParameters();
    EXPECT_EQ(p.lower_rad, q.lower_rad) << n;
    EXPECT_EQ(p.upper_rad, q.upper_rad) << n;
    EXPECT_EQ(p.stiffness_Nm_per_rad, q.stiffness_Nm_per_rad) << n;
  }
  ASSERT_EQ(d.joint_springs.size(), 2u);
  EXPECT_EQ(d.joint_springs[1].coordinate, mirrorName(d.joint_springs[0].coordinate));
}

// ---------------------------------------------------------------------------------------------------------
// Toe spring (paper §4.4: 30 N·m/rad, target 0, no damping).

TEST(Humanoid3d, ToeSpringTorqueIsMinus30TimesTheToeAngle) {
  const ModelDescription d = humanoid();
  const MusculoskeletalModel m(d);
  SimTK::State s = m.defaultState();
  m.setPose(s, {{"pelvis_ty", 2.0}});  // airborne: nothing else acts on the toes
  for (const char* toe : {"mtp_r", "mtp_l"}) {
    const auto& c = m.getCoordinate(toe);
    const auto& body = m.getMatter().getMobilizedBody(c.mobilizedBodyIndex());
    for (double q : {0.2, -0.35}) {
      body.setOneQ(s, c.which(), q);
      body.setOneU(s, c.whichU(), 3.0);  // no damping: the speed does not matter
      m.getSystem().realize(s, SimTK::Stage::Dynamics);
      EXPECT_NEAR(m.getJointSpringTorque(s, toe), -30.0 * q, 1e-12) << toe;
      // It is the toes' only mobility force (gravity acts as body forces; no limit, servo or MTU spans the toes).
      const double total = m.getSystem().getMobilityForces(s, SimTK::Stage::Dynamics)[body.getFirstUIndex(s) + c.whichU()];
      EXPECT_NEAR(total, -30.0 * q, 1e-12) << toe;
    }
    body.setOneQ(s, c.which(), 0.0);
  }
  EXPECT_THROW(m.getJointSpringTorque(s, "knee_r"), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------------------
// Standing under the PD composition.

TEST(Humanoid3d, PdServosHoldItStandingForFiveSeconds) {
  const GaitSimulation sim(test::sourcePath(kModel), test::sourcePath(kStand));
  ASSERT_EQ(sim.controllers().size(), 1);
  EXPECT_STREQ(sim.controllers().component(0).type(), "joint_pd");
  EXPECT_EQ(sim.controllers().component(0).drivenCoordinates().size(), 28u);  // all joint DOFs but the toes
  SimulationOptions o;  // the default integrator: fixed-step semi-explicit Euler at 1/1200 s
  o.duration_s = 5.0;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  ASSERT_EQ(s.status, "ok") << s.reason;
  EXPECT_FALSE(s.fell);
  EXPECT_NEAR(s.simulated_time_s, 5.0, 1e-9);
  const std::size_t x = ts.column("com_x_m"), y = ts.column("com_y_m"), z = ts.column("pelvis_tz_m");
  double maxDrift = 0, maxDy = 0, maxDz = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i) {
    maxDrift = std::max(maxDrift, std::abs(ts.at(i, x) - ts.at(0, x)));
    maxDy = std::max(maxDy, std::abs(ts.at(i, y) - ts.at(0, y)));
    maxDz = std::max(maxDz, std::abs(ts.at(i, z) - ts.at(0, z)));
  }
  EXPECT_LT(maxDrift, 0.05);  // measured 0.026 m: a slow, lightly damped sway (docs/walker3d.md)
  EXPECT_LT(maxDy, 0.01);     // measured 3 mm: the drop into the contact springs
  EXPECT_LT(maxDz, 1e-4);     // symmetric model and pose: no sideways motion
  // At the end the contact carries the body weight: m g = 70 · 9.81 N.
  const std::size_t last = ts.rows() - 1;
  EXPECT_NEAR(ts.at(last, ts.column("grf_total_y_N")), 70 * 9.81, 0.02 * 70 * 9.81);
  EXPECT_NEAR(ts.at(last, ts.column("grf_total_z_N")), 0.0, 1e-3);
  EXPECT_GT(s.servo_torque_squared_mean, 0.0);
  // The paper's J_L counts the sagittal hip, knee and ankle limits only; the forearms rest on their elbow stops.
  EXPECT_GE(s.sagittal_limit_torque_squared_mean, 0.0);
  EXPECT_LT(s.sagittal_limit_torque_squared_mean, s.limit_torque_squared_mean);
  // The pelvis heading stays at 0 and the COM does not drift sideways (the 3D task terms' inputs).
  EXPECT_LT(s.heading_squared_mean_rad2, 1e-10);
  EXPECT_LT(s.lateral_drift_max_m, 1e-4);
}

// ---------------------------------------------------------------------------------------------------------
// GH2010 contact in 3D: a free box on four spheres.

std::string boxModel(double k_N_per_m) {
  return "format: bioloco-model/1\nname: box\ngravity_mps2: [0, -9.81, 0]\n"
         "bodies:\n  - {name: box, parent: ground, mobilizer: free, mass_kg: 10, com_m: [0, 0, 0], "
         "inertia_kgm2: [0.1, 0.2, 0.15]}\n"
         "coordinates:\n"
         "  - {name: box_tx, body: box, q: 4, type: translational, sign: 1}\n"
         "  - {name: box_ty, body: box, q: 5, type: translational, sign: 1}\n"
         "  - {name: box_tz, body: box, q: 6, type: translational, sign: 1}\n"
         "contact:\n  model: gh2010\n  vertical_stiffness_N_per_m: " + std::to_string(k_N_per_m) + "\n"
         "  vertical_max_velocity_mps: 3.0\n  horizontal_stiffness_N_per_m: 5000\n  horizontal_max_velocity_mps: 0.3\n"
         "  stick_friction_coefficient: 0.9\n  slide_friction_coefficient: 0.8\n  stick_velocity_mps: 0.01\n"
         "  points:\n"  // spheres whose lowest points are 1 cm below the COM: friction hardly tips the box
         "    - {name: c1, body: box, position_m: [0.2, 0.01, 0.15], radius_m: 0.02}\n"
         "    - {name: c2, body: box, position_m: [0.2, 0.01, -0.15], radius_m: 0.02}\n"
         "    - {name: c3, body: box, position_m: [-0.2, 0.01, 0.15], radius_m: 0.02}\n"
         "    - {name: c4, body: box, position_m: [-0.2, 0.01, -0.15], radius_m: 0.02}\n";
}

/** The box settled on the ground (from 1 mm into it, 6 s at the default step; GH2010's light vertical damping lets
 *  the 0.2 mm drop ring down at ~1.6 1/s): its state. */
SimTK::State settledBox(const MusculoskeletalModel& m) {
  SimTK::State s = m.defaultState();
  m.setPose(s, {{"box_ty", 0.01 - 0.001}});  // lowest sphere points 1 mm in the ground
  SimTK::SemiExplicitEulerIntegrator integ(m.getSystem(), 1.0 / 1200);
  SimTK::TimeStepper ts(m.getSystem(), integ);
  ts.initialize(s);
  ts.stepTo(6.0);
  return integ.getState();
}

TEST(Contact3d, ABoxRestsAtTheStaticPenetrationMgOverNk) {
  const double k = 20000;
  const MusculoskeletalModel m(parseModelDescription(boxModel(k), "box.yaml", test::sourcePath("tests")));
  const SimTK::State s = settledBox(m);
  m.getSystem().realize(s, SimTK::Stage::Velocity);
  const double penetration = 0 - (m.getCoordinate("box_ty").angle(m.getMatter(), s) - 0.01);
  EXPECT_NEAR(penetration, 10 * 9.81 / (4 * k), 2e-5);  // 1.226 mm
  const auto& out = m.getContact().getOutputs(s);
  double fy = 0;
  for (const auto& p : out) {
    EXPECT_TRUE(p.in_contact);
    EXPECT_NEAR(p.penetration_m, 10 * 9.81 / (4 * k), 2e-5);
    fy += p.normal_force_N;
  }
  EXPECT_NEAR(fy, 10 * 9.81, 0.01);
}

/** Gives the settled box a horizontal velocity `v0` (m/s, Ground x and z) and returns its velocity history. */
std::vector<std::pair<double, SimTK::Vec3>> slide(const MusculoskeletalModel& m, const SimTK::Vec3& v0) {
  SimTK::State s = settledBox(m);
  s.setTime(0);
  m.getBody("box").setUToFitLinearVelocity(s, v0);
  SimTK::SemiExplicitEulerIntegrator integ(m.getSystem(), 1.0 / 1200);
  SimTK::TimeStepper ts(m.getSystem(), integ);
  ts.initialize(s);
  std::vector<std::pair<double, SimTK::Vec3>> out;
  for (int i = 1; i <= 300; ++i) {
    ts.stepTo(i * 0.001);
    const SimTK::State& t = integ.getState();
    m.getSystem().realize(t, SimTK::Stage::Velocity);
    out.emplace_back(t.getTime(), m.getBody("box").getBodyOriginVelocity(t));
  }
  return out;
}

TEST(Contact3d, SlidingFrictionDeceleratesAtMuGInBothHorizontalDirections) {
  const MusculoskeletalModel m(parseModelDescription(boxModel(20000), "box.yaml", test::sourcePath("tests")));
  const double mu = 0.8, g = 9.81;
  for (const SimTK::Vec3& dir : {SimTK::Vec3(1, 0, 0), SimTK::Vec3(0, 0, 1), SimTK::Vec3(-0.6, 0, 0.8)}) {
    const auto h = slide(m, 1.0 * dir);
    // Over 0.02-0.10 s the box slides (it stops after 1/(mu g) = 0.127 s): the speed along dir falls at mu g, and
    // nothing acts across it.
    auto at = [&](double t) { return h[static_cast<std::size_t>(std::lround(t * 1000)) - 1].second; };
    const double v1 = ~at(0.02) * dir, v2 = ~at(0.10) * dir;
    EXPECT_NEAR((v1 - v2) / 0.08, mu * g, 0.01 * mu * g) << dir;
    const SimTK::Vec3 across = at(0.10) - (~at(0.10) * dir) * dir;
    EXPECT_LT(std::hypot(across[0], across[2]), 1e-4) << dir;  // 3e-5 m/s on the diagonal: the box tips slightly
    // It has stopped by 0.2 s (stick again).
    EXPECT_LT(std::hypot(at(0.2)[0], at(0.2)[2]), 0.01) << dir;
  }
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

TEST(Humanoid3d, TheReflexControllerWiresToBothLegsFromTheGaitBlock) {
  const ModelDescription d = loadModelDescription(test::sourcePath("models/humanoid3d.yaml"));
  const MusculoskeletalModel model(d);
  const ControllerSetup c = loadControllerSetup(test::sourcePath("models/controllers/walk_1.25_default.yaml"));
  const ReflexControllerWiring w = wireReflexController(model, c.parameters);
  EXPECT_EQ(w.leg_length_m, 0.8259);
  EXPECT_EQ(w.trunk_body, model.getBody("trunk").getMobilizedBodyIndex());
  EXPECT_EQ(w.trunk_base_body, model.getBody("pelvis").getMobilizedBodyIndex());
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_EQ(w.legs[leg].mtus.size(), 8u);
    ASSERT_FALSE(w.legs[leg].contact_stations.empty());
    for (const auto& p : w.legs[leg].contact_stations) {
      EXPECT_EQ(p.body, model.getBody(leg == 0 ? "foot_r" : "foot_l").getMobilizedBodyIndex());
      EXPECT_GT(p.radius_m, 0.0);  // the heel and ball spheres sense contact with their radius
    }
  }
}

}  // namespace
}  // namespace bioloco
