#pragma once
/** @file
 * The paper's muscle-reflex controller (§4.1–4.3; extends Geyer & Herr 2010) as a Simbody component.
 *
 * It is a force element that applies no force: it owns the controller's state in the Simbody State — one
 * auto-update discrete variable holding the delay lines of all sensed signals (DelayLine, 2400 Hz grid) and
 * the per-leg phase machine — and it is the ExcitationSource of the 16 MTUs. The laws themselves are in
 * ReflexLaws.h. Each accepted integrator step
 * appends the sensed signals (MTU forces and fiber lengths, knee and hip angles, trunk orientation Θ, foot
 * contact, d̃) and advances the phase machine tick by tick; the update is swapped in by Simbody's TimeStepper
 * at the start of the next step, so trial and rejected steps leave no trace.
 *
 * Excitations are a function of time and that discrete state only (every input is delayed by ≥ 5 ms), so they
 * are computed once per realization into a Stage::Time cache entry. This requires the integrator's maximum
 * step to be ≤ the smallest delay (checked: see maxStepSize()).
 */
#include <array>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"

#include "bioloco/control/GaitPhase.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/control/ReflexLegState.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/muscle/ExcitationSource.h"
#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {

/** What the controller senses and drives on one leg. */
struct ReflexLegWiring {
  /** The leg's MTUs by MuscleType order (GLU, HFL, HAM, RF, VAS, GAS, SOL, TA); not owned. */
  std::array<const MusculotendonForce*, kNumMuscleTypes> mtus{};
  /** The excitation channel each of those MTUs reads (the model's numbering). */
  std::array<int, kNumMuscleTypes> channels{};
  /** Sagittal coordinates (GH2010 inner angles). */
  JointCoordinate hip, knee, ankle;
  /** The ankle joint centre, on the foot body, for d̃. */
  SimTK::MobilizedBodyIndex ankle_body;
  SimTK::Vec3 ankle_station;
  /** Foot contact stations (e.g. heel and ball); the foot is in contact when any is at or below the ground. */
  std::vector<std::pair<SimTK::MobilizedBodyIndex, SimTK::Vec3>> contact_stations;
  /** Radius of the contact geometry at those stations (m): contact when height ≤ radius. */
  double contact_radius_m = 0;
};

/** The model as the controller sees it. */
struct ReflexControllerWiring {
  std::array<ReflexLegWiring, 2> legs;  ///< [0] right, [1] left
  /** Upper body Θ: the vector from `trunk_base` (pelvis COM or hip centre) to the upper-body COM. */
  SimTK::MobilizedBodyIndex trunk_body, trunk_base_body;
  SimTK::Vec3 trunk_com_station, trunk_base_station;
  /** Leg length for d̃ = (x_COM − x_ankle)/leg length (m). */
  double leg_length_m = 1.0;
  /** Ground height (m) for contact sensing. */
  double ground_height_m = 0.0;
};

class ReflexController : public CustomForceHandle {
 public:
  /** Adds the controller to `forces`. The excitation source answers the channels given in the wiring; the
   *  controller's own order (getExcitations) is leg-major, MuscleType order: index = leg·8 + type. */
  ReflexController(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                   const ReflexControllerWiring& wiring, const ReflexControllerParameters& parameters);

  /** The excitation source to give the MTUs (valid as long as the System lives). */
  const ExcitationSource& excitationSource() const;
  /** Index of (leg, muscle) in getExcitations(). */
  static int channel(int leg, MuscleType m) { return leg * kNumMuscleTypes + static_cast<int>(m); }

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
  /** The 16 excitations in the controller's order (leg·8 + type), before the MTUs clamp them; Stage::Time. */
  const std::array<double, 2 * kNumMuscleTypes>& getExcitations(const SimTK::State& s) const;
  const ReflexControllerParameters& getParameters() const;

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
