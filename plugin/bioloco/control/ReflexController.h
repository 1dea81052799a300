#pragma once
/** @file
 * The paper's muscle-reflex controller (§4.1–4.3; extends Geyer & Herr 2010) as a Simbody component.
 *
 * It is a force element that applies no force: it owns the controller's state in the Simbody State — one
 * auto-update discrete variable holding the delay lines of all sensed signals (DelayLine, 2400 Hz grid) and
 * the per-leg phase machine — and it is the ExcitationSource of the legs' MTUs. The laws themselves are in
 * ReflexLaws.h; what it senses and drives on a model, in ReflexControllerWiring.h. Each accepted integrator step
 * appends the sensed signals (MTU forces and fiber lengths, knee and hip angles, trunk orientation Θ, foot
 * contact, d̃) and advances the phase machine tick by tick; the update is swapped in by Simbody's TimeStepper
 * at the start of the next step, so trial and rejected steps leave no trace.
 *
 * Excitations are a function of time and that discrete state only (every input is delayed by ≥ 5 ms), so they
 * are computed once per realization into a Stage::Time cache entry. This requires the integrator's maximum
 * step to be ≤ the smallest delay (checked: see maxStepSize()).
 */
#include <array>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"

#include "bioloco/control/GaitPhase.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/control/ReflexControllerWiring.h"
#include "bioloco/control/ReflexLegState.h"
#include "bioloco/control/ReflexRole.h"
#include "bioloco/muscle/ExcitationSource.h"

namespace bioloco {

/** The controller's excitations before the MTUs clamp them, in its own order: index = leg·kMaxReflexMtusPerLeg + k,
 *  k the MTU's position in its leg's wiring (the model's order); unused slots are 0. */
using ReflexExcitations = std::array<double, 2 * kMaxReflexMtusPerLeg>;

class ReflexController : public CustomForceHandle {
 public:
  /** Adds the controller to `forces` (wiring: wireReflexController(), or built by hand for a test rig). The
   *  per-muscle parameters are resolved here, once, by the wiring's MTU types: InputError if one is missing. The
   *  excitation source answers the channels given in the wiring. */
  ReflexController(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                   const ReflexControllerWiring& wiring, const ReflexControllerParameters& parameters);

  /** The excitation source to give the MTUs (valid as long as the System lives). */
  const ExcitationSource& excitationSource() const;
  /** Index in getExcitations() of the MTU that fills `role` on `leg`. */
  int excitationIndex(int leg, ReflexRole role) const;

  /** Fills the delay history with the current (constant) signals and sets each leg's phase from its contact:
   *  call after setting the initial pose and equilibrating the muscles. Realizes `state` to Velocity. */
  void initialize(SimTK::State& state) const;
  /** Largest integrator step allowed: the smallest delay (s). */
  double maxStepSize() const;

  const ReflexLegState& getLegState(const SimTK::State& s, int leg) const;
  GaitPhase getPhase(const SimTK::State& s, int leg) const { return getLegState(s, leg).phase; }
  /** Undelayed sensors, for reports: trunk Θ (rad, forward +), d̃ of a leg, foot contact of a leg. */
  double getTrunkLean(const SimTK::State& s) const;
  double getNormalizedComAnkleDistance(const SimTK::State& s, int leg) const;
  bool isFootInContact(const SimTK::State& s, int leg) const;
  /** The excitations in the controller's order (ReflexExcitations), before the MTUs clamp them; Stage::Time. */
  const ReflexExcitations& getExcitations(const SimTK::State& s) const;
  const ReflexControllerParameters& getParameters() const;
  const ReflexControllerWiring& getWiring() const;

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
