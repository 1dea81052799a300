#pragma once
/** @file
 * The interface of anything that drives a model (SCONE's controller tree and Drake's systems in one small shape):
 * what it drives (MTU excitation channels, joint torques), its discrete state (inside the Simbody State, owned by
 * the Simbody force elements the component adds to the model), what it records, and, for a per-leg gait state
 * machine, the gait phases. A simulation takes a ControllerComposition of components (control/ControllerComposition.h).
 *
 * Ownership: a component is created for one MusculoskeletalModel (it adds its Simbody force elements to the model's
 * force subsystem before Topology is realized) and lives as long as that model. All its state is in the State;
 * its C++ members are immutable after construction (several threads may simulate copies of the same System's
 * States only through separate models, so members need no locking).
 */
#include <limits>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/control/GaitPhase.h"
#include "bioloco/muscle/ExcitationSource.h"

namespace bioloco {

/** A per-leg gait state machine (the paper's Fig. 4), as the simulation sees it: steps and strides are counted
 *  from its stance onsets; Θ is the upper-body orientation it senses. */
class GaitPhaseSource {
 public:
  virtual ~GaitPhaseSource() = default;
  virtual int numLegs() const = 0;
  /** Phase of leg `leg` (model leg order) in `state`'s discrete state. */
  virtual GaitPhase phase(const SimTK::State& state, int leg) const = 0;
  /** When the leg's current stance or swing began (s). */
  virtual double phaseStartTime(const SimTK::State& state, int leg) const = 0;
  /** Upper-body orientation Θ (rad, forward lean +), undelayed; Stage::Velocity. */
  virtual double trunkLean(const SimTK::State& state) const = 0;
};

/** One parameter of a component, as its file gives it. */
struct ComponentParameter {
  std::string name;   ///< the file key, e.g. "stance.G_SOL" or "servos.hip_r.kp_Nm_per_rad"
  double value = 0;   ///< in `unit` (the file's unit: degrees for angles)
  std::string unit;   ///< e.g. "1/rad", "deg", "N·m/rad" ("1" = dimensionless)
  double min = -std::numeric_limits<double>::infinity();  ///< range accepted in files
  double max = std::numeric_limits<double>::infinity();
};

class ControllerComponent {
 public:
  virtual ~ControllerComponent() = default;

  /** The component's name (from its file entry) and its type as named in files ("reflex", "joint_pd", ...). */
  virtual const std::string& name() const = 0;
  virtual const char* type() const = 0;

  /** MTU excitation channels (MusculoskeletalModel numbering) this component drives; a channel is driven by at
   *  most one component of a composition. */
  virtual std::vector<int> drivenMuscleChannels() const { return {}; }
  /** Answers those channels (Stage::Time or later); nullptr when the component drives no MTU. */
  virtual const ExcitationSource* excitationSource() const { return nullptr; }
  /** What it senses, one line per signal with its delay (e.g. "F_SOL_r: SOL_r force / F0, 20 ms"), for reports. */
  virtual std::vector<std::string> sensedSignals() const { return {}; }
  /** Its parameter table: every number it reads from its file entry, with the value in use. */
  virtual std::vector<ComponentParameter> parameterTable() const { return {}; }
  /** Coordinates (model names) the component applies joint torques to. */
  virtual std::vector<std::string> drivenCoordinates() const { return {}; }
  /** Σ τ² of the joint torques it applies in `state` (N²·m²), for the paper's J_R (§5.1); Stage::Velocity. */
  virtual double jointTorqueSquared(const SimTK::State& state) const { return 0.0; }

  /** Called once on the initial State (pose, velocities and muscle equilibrium set): fills delay histories and
   *  sets discrete states. May realize the State to Velocity. */
  virtual void initialize(SimTK::State& state) const {}
  /** Largest integrator step the component tolerates (s), e.g. its smallest neural delay. */
  virtual double maxStepSize() const { return std::numeric_limits<double>::infinity(); }
  /** Called by the composition once every component is built, with the composition's gait state machine
   *  (nullptr when none), for components whose laws depend on the gait phase (e.g. PD servos with stance and swing
   *  gains, paper §4.4). */
  virtual void bindGaitPhases(const GaitPhaseSource* phases) {}
  /** The component's gait state machine, if it has one. */
  virtual const GaitPhaseSource* gaitPhases() const { return nullptr; }
};

}  // namespace bioloco
