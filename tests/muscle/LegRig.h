#pragma once
// A planar three-pin leg (thigh, shank, foot) on ground with GH2010 inner-angle coordinates, for tests.
#include <map>
#include <memory>

#include <Simbody.h>

#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco::test {

/** Pins about z. q_hip = hip flexion, q_knee = −knee flexion, q_ankle = dorsiflexion (rad), so the GH2010
 *  inner angles are φ_hip = π − q_hip, φ_knee = π + q_knee, φ_ankle = π/2 − q_ankle. */
struct LegRig {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Pin thigh, shank, foot;
  std::map<std::string, JointCoordinate> coords;
  TimeFunctionExcitation excitation;
  MetabolicEnergyModel metabolics;
  std::vector<std::unique_ptr<MusculotendonForce>> mtus;

  explicit LegRig(const MuscleSet& set) : metabolics(set.metabolics) {
    forces.setNumberOfThreads(1);
    SimTK::Body::Rigid thighBody(SimTK::MassProperties(8.5, SimTK::Vec3(0, -0.2, 0), SimTK::UnitInertia::cylinderAlongY(0.05, 0.25).shiftFromCentroid(SimTK::Vec3(0, -0.2, 0))));
    SimTK::Body::Rigid shankBody(SimTK::MassProperties(3.5, SimTK::Vec3(0, -0.2, 0), SimTK::UnitInertia::cylinderAlongY(0.04, 0.25).shiftFromCentroid(SimTK::Vec3(0, -0.2, 0))));
    SimTK::Body::Rigid footBody(SimTK::MassProperties(1.25, SimTK::Vec3(0.05, 0, 0), SimTK::UnitInertia::brick(0.1, 0.03, 0.04).shiftFromCentroid(SimTK::Vec3(0.05, 0, 0))));
    thigh = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Vec3(0, 1, 0), thighBody, SimTK::Vec3(0));
    shank = SimTK::MobilizedBody::Pin(thigh, SimTK::Vec3(0, -0.5, 0), shankBody, SimTK::Vec3(0));
    foot = SimTK::MobilizedBody::Pin(shank, SimTK::Vec3(0, -0.5, 0), footBody, SimTK::Vec3(0));
    coords["hip"] = JointCoordinate("hip", thigh, 0, SimTK::Pi, -1);
    coords["knee"] = JointCoordinate("knee", shank, 0, SimTK::Pi, +1);
    coords["ankle"] = JointCoordinate("ankle", foot, 0, SimTK::Pi / 2, -1);
    int channel = 0;
    for (const auto& m : set.muscles) {
      std::vector<JointCoordinate> c;
      for (const auto& j : m.joints) c.push_back(coords.at(j.joint));
      mtus.push_back(std::make_unique<MusculotendonForce>(forces, matter, m, set.curves, metabolics, c,
                                                          &excitation, channel++));
    }
    system.realizeTopology();
  }
  const MusculotendonForce& mtu(const std::string& name) const {
    for (const auto& m : mtus)
      if (m->getParameters().name == name) return *m;
    throw std::runtime_error("no MTU " + name);
  }
  /** A state at the given inner angles (deg), realized to Model. */
  SimTK::State stateAt(double hipDeg, double kneeDeg, double ankleDeg) {
    SimTK::State s = system.getDefaultState();
    system.realizeModel(s);
    coords["hip"].setAngle(matter, s, hipDeg * SimTK::Pi / 180);
    coords["knee"].setAngle(matter, s, kneeDeg * SimTK::Pi / 180);
    coords["ankle"].setAngle(matter, s, ankleDeg * SimTK::Pi / 180);
    return s;
  }
};

inline std::string modelPath(const std::string& relative) { return std::string(BIOLOCO_SOURCE_DIR) + "/" + relative; }

}  // namespace bioloco::test
