#pragma once
/** @file
 * A Hill-type musculotendon unit (MTU) of a Simbody System (paper §3.1; GH2010): a handle to one MTU of a
 * MusculotendonForceSet, the force element that holds all MTUs of a model.
 *
 * The MTU spans one or more joint coordinates (GH2010 geometry, see JointAttachment) and applies
 * τ_φ = s·r(φ)·F_MTU to each as a mobility force. Its continuous states live in the Simbody State as three
 * Z variables, normalized so that Simbody's error control sees them at comparable scales:
 *   z0 = activation a (dimensionless, in [u_min, 1]),  da/dt = (u − a)/τ;
 *   z1 = normalized fiber length l̃ = l_CE/l_opt,      dl̃/dt = v_CE/l_opt from the inverted force–velocity law;
 *   z2 = metabolic energy E (J) spent by this MTU,     dE/dt = Ė (MetabolicEnergyModel).
 * Integrating E as a state makes it survive integrator step rejection (a trial step never leaves a trace).
 *
 * Excitation u comes from an ExcitationSource (valid at Stage::Velocity); without one u = u_min.
 */
#include <vector>

#include <Simbody.h>

#include "bioloco/core/JointCoordinate.h"
#include "bioloco/muscle/ExcitationSource.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/Musculotendon.h"
#include "bioloco/muscle/MusculotendonForceSet.h"

namespace bioloco {

class MusculotendonForce {
 public:
  /** Creates a set of this one MTU in `forces` (a test bench, a single muscle). `coordinates[i]` is the coordinate
   *  of `parameters.joints[i]`. `excitation` (may be null) must outlive the System; `channel` selects this MTU's
   *  excitation. If parameters.mass_kg ≤ 0 the mass is derived by MetabolicEnergyModel::muscleMass. */
  MusculotendonForce(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                     const MusculotendonParameters& parameters, const MuscleCurveParameters& curves,
                     const MetabolicEnergyModel& metabolics, const std::vector<JointCoordinate>& coordinates,
                     const ExcitationSource* excitation, int channel);
  /** MTU `index` of `set`. */
  MusculotendonForce(const MusculotendonForceSet& set, int index) : set_(set), index_(index) {}

  const MusculotendonParameters& getParameters() const { return set_.getParameters(index_); }
  const MuscleCurveParameters& getCurves() const { return set_.getCurves(); }
  /** Muscle mass used by the metabolic model (kg). */
  double getMass() const { return set_.getMass(index_); }

  double getActivation(const SimTK::State& s) const;
  void setActivation(SimTK::State& s, double a) const { set_.setZ(s, index_, 0, a); }
  double getNormalizedFiberLength(const SimTK::State& s) const { return set_.getZ(s, index_, 1); }
  void setNormalizedFiberLength(SimTK::State& s, double l_tilde) const { set_.setZ(s, index_, 1, l_tilde); }
  /** Metabolic energy spent since the start (J), the integral of Ė. */
  double getMetabolicEnergy(const SimTK::State& s) const { return set_.getZ(s, index_, 2); }
  void setMetabolicEnergy(SimTK::State& s, double joules) const { set_.setZ(s, index_, 2, joules); }
  /** Index in State::getZ() of this MTU's first Z state (a; l̃ and E follow); Stage ≥ Model. For naming state
   *  entries in messages (e.g. the first non-finite one). */
  int getFirstZIndexInState(const SimTK::State& s) const { return set_.getFirstZIndexInState(s, index_); }

  /** MTU length from the joint angles (m). Stage ≥ Position (needs only q). */
  double getMtuLength(const SimTK::State& s) const { return set_.getMtuLength(s, index_); }
  /** dl_MTU/dt (m/s) from joint velocities. */
  double getMtuVelocity(const SimTK::State& s) const { return set_.getMtuVelocity(s, index_); }
  /** All outputs; requires Stage::Velocity. Cached until q, u or z change. */
  const MusculotendonOutputs& getOutputs(const SimTK::State& s) const { return set_.getOutputs(s, index_); }
  /** Convenience: F_MTU (N). */
  double getTendonForce(const SimTK::State& s) const { return getOutputs(s).kin.tendon_force_N; }

  /** The force element that holds this MTU, and its index there. */
  const MusculotendonForceSet& getSet() const { return set_; }
  int getIndexInSet() const { return index_; }

 private:
  MusculotendonForceSet set_;
  int index_ = 0;
};

}  // namespace bioloco
