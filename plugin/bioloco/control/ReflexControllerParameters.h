#pragma once
/** @file
 * Parameters of the paper's muscle-reflex controller (Wang et al. 2012 §4.1–4.3, extending Geyer & Herr 2010),
 * named as in the paper. Shared by both legs. Excitations are dimensionless; lengths are normalized by l_opt
 * and forces by F0; gains on angles are per rad (K) and per rad/s (D); angles are in rad (files use degrees).
 * Loaded from a controller YAML file (`format: bioloco-controller/1`, see docs/controller_format.md); the GH2010
 * walking values ship as `models/controllers/gh2010_walk.yaml`.
 */
#include <array>
#include <string>

namespace bioloco {

/** The paper's eight MTU types per leg (§3), in a fixed order used for arrays and excitation channels. */
enum class MuscleType { GLU = 0, HFL, HAM, RF, VAS, GAS, SOL, TA };
constexpr int kNumMuscleTypes = 8;
const char* toString(MuscleType m);
/** Parses "GLU" … "TA"; false if unknown. */
bool parseMuscleType(const std::string& name, MuscleType* out);

/** A muscle-driven PD law u = |{K·(θ − θ_target) + D·θ̇}±| (paper §4.1). */
struct PdLaw {
  double K_per_rad = 0;
  double D_s_per_rad = 0;
  double target_rad = 0;
};

struct ReflexControllerParameters {
  std::string name;  ///< from the file, for provenance

  /** Neural delays (s), paper §4.1: hip muscles 5 ms, knee (VAS) 10 ms, ankle muscles 20 ms, contact 10 ms. */
  double delay_hip_s = 0.005, delay_knee_s = 0.010, delay_ankle_s = 0.020, delay_contact_s = 0.010;
  /** Sampling rate of the delay lines and the phase machine (Hz); the paper's control rate is 2400 Hz. */
  double sample_rate_Hz = 2400;

  // ---- Stance (30 parameters) ----
  std::array<double, kNumMuscleTypes> p{};  ///< stance pre-stimulations p_m
  double G_SOL = 0, G_TA = 0, H_TA = 0, G_SOL_TA = 0, G_GAS = 0, G_VAS = 0;
  double k_theta = 0;             ///< VAS knee over-extension inhibition gain (per rad)
  double theta_k_off_rad = 0;     ///< knee flexion below which (while extending) VAS is inhibited
  PdLaw trunk_HAM, trunk_GLU, trunk_HFL;  ///< upper-body orientation PD (Θ, forward lean +); Θ_d = trunk_HFL.target
  std::array<double, kNumMuscleTypes> s{};  ///< swing-initiation offsets (used for VAS −, RF +, GLU −, HFL +)
  double d_SI = 0;                ///< swing initiation when d̃ > d̃_SI

  // ---- Swing (26 parameters) ----
  std::array<double, kNumMuscleTypes> q{};  ///< swing pre-stimulations q_m
  double G_TA_swing = 0, H_TA_swing = 0;
  double G_HAM = 0;               ///< HAM positive force feedback in swing
  double G_GLU = 0;               ///< GLU positive force feedback in swing
  double G_HFL = 0, H_HFL = 0;    ///< HFL length feedback
  double G_HAM_HFL = 0, H_HAM = 0;  ///< HAM length feedback that suppresses HFL
  double k_Theta = 0;             ///< HFL excitation per rad of Θ_lto − Θ_d
  PdLaw sp_VAS;                   ///< stance preparation knee PD (target: knee flexion)
  PdLaw sp_GLU, sp_HFL;           ///< stance preparation hip PD (target θ_h from the balance law)
  double theta_h0_rad = 0;        ///< hip target base θ_h0 (hip flexion)
  double d_SP = 0;                ///< stance preparation when d̃ < d̃_SP

  // ---- Balance (SIMBICON, Yin et al. 2007) ----
  double c_d = 0;                 ///< θ_h = θ_h0 + c_d·d + c_v·v (rad/m)
  double c_v = 0;                 ///< (rad·s/m)
  /** Hip target frame: false = local hip flexion angle (default), true = global thigh angle (SIMBICON). */
  bool hip_target_global = false;
  /** Stance preparation replaces the GLU/HFL/VAS swing laws (paper's equations, default) or adds to them. */
  bool sp_replaces = true;
};

/** Loads and validates a controller file (InputError with file:line:column:key on bad input). Unknown muscle
 *  names in per-muscle maps are errors that list the known ones. */
ReflexControllerParameters loadReflexControllerParameters(const std::string& path);
ReflexControllerParameters parseReflexControllerParameters(const std::string& yaml_text, const std::string& source);

}  // namespace bioloco
