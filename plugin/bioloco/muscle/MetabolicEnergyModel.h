#pragma once
/** @file
 * Metabolic energy rate of a musculotendon unit, Ė = Ȧ + Ṁ + Ṡ + Ẇ (W), and the whole-body basal rate.
 *
 * Source: the paper §5.1 (Anderson 1999 extended by Bhargava et al. 2004); the functions f_A, f_M, g that the
 * paper leaves to its supplement follow Bhargava et al. 2004 (J Biomech 37:81-88). Every point where
 * the paper, SCONE and OpenSim differ is an option here (docs/muscle_model.md), with the paper's reading as the
 * default; MetabolicEnergyModelOptions::opensimBhargava2004() reproduces OpenSim 4.6's
 * Bhargava2004MuscleMetabolicsProbe defaults, and Umberger 2010 is a second model.
 */
#include <string>

namespace bioloco {

/** Which family of heat-rate equations to use. */
enum class MetabolicModelKind {
  /** Anderson 1999 / Bhargava 2004 forms, as the paper §5.1 (default). */
  Bhargava2004,
  /** Umberger et al. 2003 with the 2010 modification (OpenSim Umberger2010MuscleMetabolicsProbe). */
  Umberger2010,
};

/** Options of the metabolic model (Ceres-style options struct). Defaults = the paper's text. */
struct MetabolicEnergyModelOptions {
  MetabolicModelKind kind = MetabolicModelKind::Bhargava2004;
  /** Maintenance heat driven by activation a (paper: Ṁ = m·g(l̃)·f_M(a)) or by excitation u (OpenSim). */
  bool maintenance_uses_excitation = false;
  /** Shortening heat force: total MTU force F_MTU (paper: Ṡ = 0.25·F_MTU·{−v_CE}₊) or active + passive fiber
   *  force F_CE + F_PE (OpenSim). */
  bool shortening_heat_uses_fiber_force = false;
  /** Include negative mechanical work Ẇ = −F_CE·v_CE when lengthening (OpenSim default) or not (paper). */
  bool include_negative_work = false;
  /** Raise the shortening heat so that Ė ≥ 0 for each muscle (OpenSim `forbid_negative_total_power`). */
  bool forbid_negative_total_power = false;
  /** Floor the heat rate Ȧ + Ṁ + Ṡ at 1 W per kg of muscle (OpenSim `enforce_minimum_heat_rate_per_muscle`). */
  bool enforce_minimum_heat_rate = false;
  /** Basal rate per kg body mass (W/kg): paper 1.51 (Anderson 1999); OpenSim 1.2. */
  double basal_rate_W_per_kg = 1.51;
  /** Exponent of body mass in the basal rate (OpenSim basal_exponent, 1). */
  double basal_exponent = 1.0;
  /** Specific tension σ (Pa) for muscle mass m = F0/σ·ρ·l_opt (0.25 MPa, OpenSim/SCONE). */
  double specific_tension_Pa = 0.25e6;
  /** Muscle density ρ (kg/m³), 1059.7 (OpenSim/SCONE). */
  double muscle_density_kg_per_m3 = 1059.7;
  /** Bhargava 2004 constants (W/kg): activation heat slow/fast, maintenance heat slow/fast. */
  double activation_constant_slow = 40.0, activation_constant_fast = 133.0;
  double maintenance_constant_slow = 74.0, maintenance_constant_fast = 111.0;
  /** Shortening heat coefficient (paper 0.25). */
  double shortening_heat_coefficient = 0.25;

  /** The paper's reading (the defaults). */
  static MetabolicEnergyModelOptions paper() { return {}; }
  /** OpenSim 4.6 Bhargava2004MuscleMetabolicsProbe defaults. */
  static MetabolicEnergyModelOptions opensimBhargava2004();
  /** OpenSim 4.6 Umberger2010MuscleMetabolicsProbe defaults. */
  static MetabolicEnergyModelOptions umberger2010();
};

/** Instantaneous inputs of one muscle. Velocities in m/s, negative = shortening; forces in N. */
struct MetabolicInputs {
  double excitation = 0;               ///< u
  double activation = 0;               ///< a
  double normalized_fiber_length = 1;  ///< l̃ = l_CE/l_opt
  double fiber_velocity_mps = 0;       ///< v_CE
  double active_fiber_force_N = 0;     ///< F_CE = a·F0·f_L·f_V
  double passive_fiber_force_N = 0;    ///< F_PE
  double mtu_force_N = 0;              ///< F_MTU (tendon force)
  double force_length = 1;             ///< f_L(l̃) (Umberger's length dependence)
  double optimal_fiber_length_m = 0;   ///< l_opt (Umberger's velocity normalization)
  double max_contraction_velocity_lopt_per_s = 0;  ///< v_max (Umberger)
};

/** Rates of one muscle (W). total = activation + maintenance + shortening + work. */
struct MetabolicRates {
  double activation_heat_W = 0;   ///< Ȧ (Umberger: combined activation + maintenance)
  double maintenance_heat_W = 0;  ///< Ṁ (0 for Umberger, whose Ȧ includes it)
  double shortening_heat_W = 0;   ///< Ṡ
  double work_rate_W = 0;         ///< Ẇ
  double total_W = 0;             ///< Ė
};

/** The metabolic energy model: pure functions of MetabolicInputs. Thread-safe (no mutable state). */
class MetabolicEnergyModel {
 public:
  explicit MetabolicEnergyModel(MetabolicEnergyModelOptions options = {}) : options_(options) {}
  const MetabolicEnergyModelOptions& options() const { return options_; }

  /** Muscle mass m = F0/σ·ρ·l_opt (kg). */
  double muscleMass(double max_isometric_force_N, double optimal_fiber_length_m) const;
  /** Bhargava 2004 f_A(u) (W/kg) for slow-twitch fraction λ. */
  double activationHeatPerKg(double excitation, double slow_twitch_fraction) const;
  /** Bhargava 2004 f_M(x) (W/kg), x = a (paper) or u (OpenSim). */
  double maintenanceHeatPerKg(double x, double slow_twitch_fraction) const;
  /** Bhargava 2004 length factor g(l̃): piecewise linear through (0,.5), (.5,.5), (1,1), (1.5,0). */
  static double lengthFactor(double normalized_fiber_length);
  /** Rates for one muscle of mass `mass_kg` and slow-twitch fraction λ. */
  MetabolicRates rates(const MetabolicInputs& in, double mass_kg, double slow_twitch_fraction) const;
  /** Basal rate Ḃ = basal_rate·M^exponent (W) for body mass M (kg). */
  double basalRate(double body_mass_kg) const;

 private:
  MetabolicRates bhargava(const MetabolicInputs& in, double mass, double lambda) const;
  MetabolicRates umberger(const MetabolicInputs& in, double mass, double lambda) const;
  MetabolicEnergyModelOptions options_;
};

/** Parses "paper" | "opensim_bhargava2004" | "umberger2010" into options; false if unknown. */
bool metabolicPresetFromName(const std::string& name, MetabolicEnergyModelOptions* out);

}  // namespace bioloco
