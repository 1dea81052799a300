#pragma once
/** @file
 * Parameters of the paper's muscle-reflex controller (Wang et al. 2012 §4.1–4.3, extending Geyer & Herr 2010),
 * named as in the paper. Shared by both legs. Excitations are dimensionless; lengths are normalized by l_opt
 * and forces by F0; gains on angles are per rad (K) and per rad/s (D); angles are in rad (files use degrees).
 *
 * Loaded from a controller YAML file (`format: bioloco-controller/1`). Every key, its paper symbol, unit, range,
 * default and source is declared once, in ReflexControllerParameterTable.cpp; docs/controller_parameters.md is
 * generated from that table. The members below hold no literature values: the loader fills them from the file
 * (and the table's defaults for optional keys). The GH2010 walking values ship as
 * `models/controllers/gh2010_walk.yaml`.
 */
#include <string>

#include "bioloco/control/MuscleValueMap.h"

namespace bioloco {

/** A muscle-driven PD law u = |{K·(θ − θ_target) + D·θ̇}±| (paper §4.1). */
struct PdLaw {
  double K_per_rad = 0;    ///< K (1/rad)
  double D_s_per_rad = 0;  ///< D (s/rad)
  double target_rad = 0;   ///< θ_target (rad)
};

struct ReflexControllerParameters {
  std::string name;  ///< from the file, for provenance

  /** Neural delays Δt (s), paper §4.1: hip muscles and Θ, knee (VAS), ankle muscles, ground contact. */
  double delay_hip_s = 0, delay_knee_s = 0, delay_ankle_s = 0, delay_contact_s = 0;
  /** Sampling rate of the delay lines and the phase machine (Hz); the paper's control rate is 2400 Hz. */
  double sample_rate_Hz = 0;

  // ---- Stance (§4.2; 30 parameters) ----
  MuscleValueMap p;               ///< stance pre-stimulations p_m, by muscle-set name
  double G_SOL = 0, G_TA = 0, H_TA = 0, G_SOL_TA = 0, G_GAS = 0, G_VAS = 0;
  double k_theta = 0;             ///< VAS knee over-extension inhibition gain k_θ (1/rad)
  double theta_k_off_rad = 0;     ///< θ_k^off: knee flexion below which (while extending) VAS is inhibited
  PdLaw trunk_HAM, trunk_GLU, trunk_HFL;  ///< upper-body orientation PD (Θ, forward lean +); Θ_d = trunk_HFL.target
  MuscleValueMap s;               ///< swing-initiation offsets s_m (the laws use VAS −, RF +, GLU −, HFL +)
  double d_SI = 0;                ///< swing initiation when d̃ > d̃_SI

  // ---- Swing (§4.3; 26 parameters) ----
  MuscleValueMap q;               ///< swing pre-stimulations q_m, by muscle-set name
  double G_TA_swing = 0, H_TA_swing = 0;
  double G_HAM = 0;               ///< HAM positive force feedback in swing
  double G_GLU = 0;               ///< GLU positive force feedback in swing
  double G_HFL = 0, H_HFL = 0;    ///< HFL length feedback
  double G_HAM_HFL = 0, H_HAM = 0;  ///< HAM length feedback that suppresses HFL
  double k_Theta = 0;             ///< k_Θ: HFL excitation per rad of Θ_lto − Θ_d
  PdLaw sp_VAS;                   ///< stance preparation knee PD (target: knee flexion)
  PdLaw sp_GLU, sp_HFL;           ///< stance preparation hip PD (target θ_h from the balance law)
  double theta_h0_rad = 0;        ///< hip target base θ_h0 (hip flexion)
  double d_SP = 0;                ///< stance preparation when d̃ < d̃_SP

  // ---- Balance (SIMBICON, Yin et al. 2007) ----
  double c_d = 0;                 ///< θ_h = θ_h0 + c_d·d + c_v·v (rad/m)
  double c_v = 0;                 ///< (rad·s/m)
  /** Hip target frame: false = local hip flexion angle, true = global thigh angle (SIMBICON). */
  bool hip_target_global = false;
  /** Stance preparation replaces the GLU/HFL/VAS swing laws (the paper's equations) or adds to them. */
  bool sp_replaces = false;
};

/** Loads and validates a controller file (InputError with file:line:column:key on bad input). The muscle names
 *  of the per-muscle maps are checked against a model when the controller is wired (ReflexControllerWiring.h). */
ReflexControllerParameters loadReflexControllerParameters(const std::string& path);
ReflexControllerParameters parseReflexControllerParameters(const std::string& yaml_text, const std::string& source);

/** The neural-delay rule (bounded cost): a delay is 0 (none) or at least one tick of the delay lines,
 *  1/sample_rate_Hz (1/2400 s by default). The integrator's step is capped at the smallest positive delay
 *  (ReflexController::maxStepSize), so a shorter delay would shrink every step without bound; a delay that is no
 *  multiple of the tick is realized exactly by linear interpolation between ticks (DelayLine.h). Returns "" when
 *  `p` follows the rule, else a message for the first delay that does not; `*key` (if given) receives its file
 *  key, e.g. "delays_s.hip". Checked by the controller loader (with FILE:LINE:COLUMN) and again when a controller
 *  is built (an optimizer sample, which then fails with that message). */
std::string neuralDelayProblem(const ReflexControllerParameters& p, std::string* key = nullptr);

}  // namespace bioloco
