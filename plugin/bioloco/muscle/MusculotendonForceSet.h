#pragma once
/** @file
 * All MTUs of a model as one Simbody force element (issue "Simulation speed": one Simbody hook per stage instead
 * of one per MTU). Each MTU is the Hill-type unit of paper §3.1 / GH2010 described in MusculotendonForce.h; the set
 * keeps their parameters contiguously, allocates their 3·N Z states as one block (MTU i: a, l̃, E at 3i, 3i+1,
 * 3i+2) and their outputs as one lazy cache entry, and applies all their joint torques in one calcForce, in the
 * order the MTUs were added (the same sums as N separate elements created in that order).
 *
 * Users normally see the MTUs through MusculotendonForce handles (MusculoskeletalModel::getMuscles()).
 */
#include <vector>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/muscle/ExcitationSource.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/Musculotendon.h"

namespace bioloco {

/** Everything an MTU reports at one instant (stage: Dynamics, computed lazily from Velocity). */
struct MusculotendonOutputs {
  double excitation = 0;          ///< u after clamping
  double activation = 0;          ///< a
  MusculotendonKinematics kin;    ///< lengths, velocities, forces
  double mtu_velocity_mps = 0;    ///< dl_MTU/dt from joint velocities
  MetabolicRates metabolic;       ///< Ȧ, Ṁ, Ṡ, Ẇ, Ė (W)
  std::vector<double> joint_torques_Nm;  ///< τ_φ per attachment, in the order of the parameters' joints
  std::vector<double> moment_arms_m;     ///< r(φ) per attachment
};

class MusculotendonForceSet : public CustomForceHandle {
 public:
  /** Creates an empty set in `forces`. `curves` and `metabolics` are shared by all its MTUs; `excitation` (may be
   *  null: u = u_min) must outlive the System. */
  MusculotendonForceSet(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                        const MuscleCurveParameters& curves, const MetabolicEnergyModel& metabolics,
                        const ExcitationSource* excitation);

  /** Adds an MTU (before the System's topology is realized) and returns its index. `coordinates[i]` is the
   *  coordinate of `parameters.joints[i]`; `channel` selects its excitation. If parameters.mass_kg ≤ 0 the mass is
   *  derived by MetabolicEnergyModel::muscleMass. */
  int add(const MusculotendonParameters& parameters, const std::vector<JointCoordinate>& coordinates, int channel);
  int size() const;

  const MusculotendonParameters& getParameters(int i) const;
  const MuscleCurveParameters& getCurves() const;
  double getMass(int i) const;  ///< kg
  /** State k of MTU i (k = 0: a, 1: l̃, 2: E in J); Stage ≥ Model. */
  double getZ(const SimTK::State& s, int i, int k) const;
  void setZ(SimTK::State& s, int i, int k, double value) const;
  /** Index in State::getZ() of MTU i's first state (a; l̃ and E follow); Stage ≥ Model. */
  int getFirstZIndexInState(const SimTK::State& s, int i) const;
  /** MTU length from the joint angles (m); Stage ≥ Position. */
  double getMtuLength(const SimTK::State& s, int i) const;
  /** dl_MTU/dt (m/s) from joint velocities; Stage ≥ Velocity. */
  double getMtuVelocity(const SimTK::State& s, int i) const;
  /** MTU i's outputs; requires Stage::Velocity. All MTUs' outputs are computed together and cached until q, u or z
   *  change. */
  const MusculotendonOutputs& getOutputs(const SimTK::State& s, int i) const;

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
