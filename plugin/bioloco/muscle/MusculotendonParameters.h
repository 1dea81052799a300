#pragma once
/** @file
 * Parameters of one Hill-type musculotendon unit. Values come from the muscle-set YAML file
 * (`models/muscles/gh2010.yaml`: GH2010 Table / Geyer's `nms_model_MechInit.m`, RF from Song & Geyer);
 * nothing here has a literature default baked in.
 */
#include <string>
#include <vector>

#include "bioloco/muscle/JointAttachment.h"

namespace bioloco {

/** One musculotendon unit's physiological and geometric parameters (SI units throughout). */
struct MusculotendonParameters {
  /** Name, e.g. "SOL" or "SOL_r" once instantiated per leg. */
  std::string name;
  /** Maximum isometric force F0 (N). */
  double max_isometric_force_N = 0.0;
  /** Optimal fiber length l_opt (m). */
  double optimal_fiber_length_m = 0.0;
  /** Tendon slack length l_slack (m). */
  double tendon_slack_length_m = 0.0;
  /** Maximum contraction velocity v_max in optimal fiber lengths per second (l_opt/s). */
  double max_contraction_velocity_lopt_per_s = 0.0;
  /** Activation time constant τ (s) of da/dt = (u − a)/τ (GH2010 and the paper: 0.01 s). */
  double activation_time_constant_s = 0.01;
  /** Lower bound of excitation and activation (GH2010 clamps the stimulation to [0.01, 1]). */
  double min_excitation = 0.01;
  /** Fraction of slow-twitch fibers λ ∈ [0, 1] (metabolics; Bhargava 2004). */
  double slow_twitch_fraction = 0.5;
  /** Muscle mass (kg). ≤ 0 means "derive as F0/σ·ρ·l_opt" (see MetabolicEnergyModel::muscleMass). */
  double mass_kg = 0.0;
  /** The joints this MTU spans, in the order given in the file. */
  std::vector<JointAttachment> joints;

  /** l_opt + l_slack (m): the MTU length at every joint's φ_ref. */
  double referenceLength() const { return optimal_fiber_length_m + tendon_slack_length_m; }
};

}  // namespace bioloco
