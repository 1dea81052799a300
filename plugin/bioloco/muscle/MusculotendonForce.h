#pragma once
/** @file
 * A Hill-type musculotendon unit (MTU) as a Simbody force element (paper §3.1; GH2010).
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
#include <memory>
#include <vector>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"

#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/muscle/ExcitationSource.h"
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

class MusculotendonForce : public CustomForceHandle {
 public:
  /** Creates the element in `forces`. `coordinates[i]` is the coordinate of `parameters.joints[i]`.
   *  `excitation` (may be null) must outlive the System; `channel` selects this MTU's excitation.
   *  If parameters.mass_kg ≤ 0 the mass is derived by MetabolicEnergyModel::muscleMass. */
  MusculotendonForce(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                     const MusculotendonParameters& parameters, const MuscleCurveParameters& curves,
                     const MetabolicEnergyModel& metabolics, const std::vector<JointCoordinate>& coordinates,
                     const ExcitationSource* excitation, int channel);

  const MusculotendonParameters& getParameters() const;
  const MuscleCurveParameters& getCurves() const;
  /** Muscle mass used by the metabolic model (kg). */
  double getMass() const;

  double getActivation(const SimTK::State& s) const;
  void setActivation(SimTK::State& s, double a) const;
  double getNormalizedFiberLength(const SimTK::State& s) const;
  void setNormalizedFiberLength(SimTK::State& s, double l_tilde) const;
  /** Metabolic energy spent since the start (J), the integral of Ė. */
  double getMetabolicEnergy(const SimTK::State& s) const;
  void setMetabolicEnergy(SimTK::State& s, double joules) const;
  /** Index in State::getZ() of this MTU's first Z state (a; l̃ and E follow); Stage ≥ Model. For naming state
   *  entries in messages (e.g. the first non-finite one). */
  int getFirstZIndexInState(const SimTK::State& s) const;

  /** MTU length from the joint angles (m). Stage ≥ Position (needs only q). */
  double getMtuLength(const SimTK::State& s) const;
  /** dl_MTU/dt (m/s) from joint velocities. */
  double getMtuVelocity(const SimTK::State& s) const;
  /** All outputs; requires Stage::Velocity. Cached until q, u or z change. */
  const MusculotendonOutputs& getOutputs(const SimTK::State& s) const;
  /** Convenience: F_MTU (N). */
  double getTendonForce(const SimTK::State& s) const { return getOutputs(s).kin.tendon_force_N; }

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
