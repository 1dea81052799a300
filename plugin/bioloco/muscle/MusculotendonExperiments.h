#pragma once
/** @file
 * Classic muscle experiments run in simulation on the MusculotendonBench, with Simbody's error-controlled
 * integrator: activation step response, isometric twitch, force–length sweep and isotonic quick release
 * (force–velocity). Each returns its time series or sweep points plus the analytic curve values at the same
 * points, so callers can write them out and tests can compare them.
 */
#include <string>
#include <vector>

#include "bioloco/muscle/MetabolicEnergyModel.h"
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

}  // namespace bioloco
