#pragma once
/** @file
 * Classic muscle experiments run in simulation on the MusculotendonBench, with Simbody's error-controlled
 * integrator: activation step response, isometric twitch, force–length sweep and isotonic quick release
 * (force–velocity). Each returns its time series or sweep points plus the analytic curve values at the same
 * points, so callers can write them out and tests can compare them. The battery of `bioloco mtu-experiment`
 * (every experiment on every MTU of a muscle set, as CSV tables and a summary.yaml) is at the end.
 */
#include <functional>
#include <string>
#include <vector>

#include "bioloco/io/CsvTable.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/MuscleCurves.h"
#include "bioloco/muscle/MusculotendonParameters.h"

namespace bioloco {

struct ExperimentOptions {
  /** Integrator accuracy (RungeKuttaMerson, relative). */
  double accuracy = 1e-6;
  /** Sample interval of recorded time series (s). */
  double sample_interval_s = 0.0005;
};

/** A sample of an isometric time series. */
struct IsometricSample {
  double time_s, excitation, activation, normalized_fiber_length, tendon_force_N, metabolic_rate_W;
};

/** Step of excitation from u_min to 1 at t = step_time_s, MTU held at `mtu_length_m`. Also reports the time
 *  from the step to 63.2 % of the activation rise (the time constant). */
struct StepResponse {
  std::vector<IsometricSample> samples;
  double time_to_63_percent_s = 0;
};
StepResponse runActivationStep(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                               const MetabolicEnergyModelOptions& met, double mtu_length_m, double step_time_s,
                               double duration_s, const ExperimentOptions& o = {});

/** Isometric twitch: excitation 1 for `pulse_s` starting at 0.05 s, at the MTU length where the passive
 *  muscle sits at l̃ = 1 (l_MTU = l_opt + l_slack). */
struct TwitchResult {
  std::vector<IsometricSample> samples;
  double peak_force_N = 0, time_to_peak_s = 0, half_relaxation_s = 0;
};
TwitchResult runTwitch(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                       const MetabolicEnergyModelOptions& met, double pulse_s, double duration_s,
                       const ExperimentOptions& o = {});

/** One point of the force–length sweep: the MTU is held at the length where the analytic equilibrium has the
 *  target fiber length, the fiber starts at l̃ = 1 and the simulation runs until it settles. */
struct ForceLengthPoint {
  double activation, target_normalized_fiber_length, mtu_length_m;
  double simulated_normalized_fiber_length, simulated_force_N;
  double analytic_force_N;  ///< F0·(a·f_L + f_PE − f_BE) at the simulated l̃
};
std::vector<ForceLengthPoint> runForceLengthSweep(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                                                  const MetabolicEnergyModelOptions& met, double activation,
                                                  const std::vector<double>& target_lengths,
                                                  const ExperimentOptions& o = {});

/** One quick release: fully active muscle held at l̃ ≈ 1, released against a constant load F_L; the slider
 *  velocity (= fiber velocity once the tendon force is steady) is measured `measure_delay_s` after release. */
struct QuickReleasePoint {
  double load_N;
  double measured_velocity_mps;           ///< slider velocity (m/s), < 0 shortening
  double measured_normalized_velocity;    ///< ṽ from the slider velocity
  double normalized_fiber_length;         ///< l̃ at the measurement
  double tendon_force_N;                  ///< F_MTU at the measurement
  double analytic_force_N;                ///< F0·[(a·f_L + f_PE)·f_V(ṽ) − f_BE] (or the additive form)
};
std::vector<QuickReleasePoint> runQuickRelease(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                                               const MetabolicEnergyModelOptions& met,
                                               const std::vector<double>& load_fractions, double measure_delay_s,
                                               const ExperimentOptions& o = {});

/** The MTU length at which a muscle of activation a has its equilibrium fiber length l̃ (static, v = 0). */
double mtuLengthForFiberLength(const MusculotendonParameters& m, const MuscleCurveParameters& c, double activation,
                               double normalized_fiber_length);

/** Target fiber lengths l̃ of the battery's force–length sweep: 0.5, 0.6, ..., 1.6. */
std::vector<double> defaultBatteryFiberLengths();

/** Options of the experiment battery (Ceres style); defaults are those of `bioloco mtu-experiment`. */
struct ExperimentBatteryOptions {
  /** MTU names of the set to run; empty: every MTU, in file order. */
  std::vector<std::string> muscles;
  /** Activation step at `step_time_s` (s), recorded for `step_duration_s` (s), at the reference length. */
  double step_time_s = 0.05, step_duration_s = 0.15;
  /** Twitch: pulse length and recorded duration (s). */
  double twitch_pulse_s = 0.01, twitch_duration_s = 0.4;
  /** Force–length sweep targets l̃, run at a = 1 and at the MTU's minimum excitation. */
  std::vector<double> fiber_lengths = defaultBatteryFiberLengths();
  /** Quick-release loads as fractions of F0, and the measurement delay after release (s). */
  std::vector<double> load_fractions = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.05, 1.15, 1.25, 1.35};
  double quick_release_delay_s = 0.01;
  ExperimentOptions experiment;
  /** Called before each MTU (its parameters, 1-based index, count), e.g. to print progress. */
  std::function<void(const MusculotendonParameters&, int, int)> progress;
};

/** The battery's results: one table per experiment (column `muscle` = the MTU's 0-based index in the run) and
 *  the summary.yaml text (per MTU: index, mass, activation time constant, twitch figures and the largest
 *  force–length and force–velocity deviations from the analytic curves, N and fraction of F0). */
struct ExperimentBattery {
  CsvTable activation_step{{"muscle"}}, twitch{{"muscle"}}, force_length{{"muscle"}}, force_velocity{{"muscle"}};
  std::string summary_yaml;
  double wall_time_s = 0;
};

/** Runs the battery on `set` (`set_name`, e.g. its file, is written into the summary); InputError for an unknown
 *  MTU name. */
ExperimentBattery runExperimentBattery(const MuscleSet& set, const std::string& set_name,
                                       const ExperimentBatteryOptions& options = {});
/** Writes DIR/activation_step.csv, twitch.csv, force_length.csv, force_velocity.csv and summary.yaml, each
 *  atomically (DIR is created). */
void writeExperimentBattery(const ExperimentBattery& battery, const std::string& dir);

}  // namespace bioloco
