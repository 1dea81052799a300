#pragma once
/** @file
 * Heel strikes (touch-downs) of one leg in a recorded time series: the one detector of bioloco, used for gait
 * cycles (analysis/GaitCycles.h), the last gait cycle of a result (export/GaitCycle.h) and, as the reference
 * definition, by tools/plot_gait_cycle.py.
 *
 * From the vertical GRF (`grf_r_y_N`, ResultColumns.h): a strike is where the force rises through
 * `grf_threshold_N` (Hamner 2013's 20 N, the force-plate definition of the human data), its time linearly
 * interpolated between the two samples, after the foot was unloaded (below the threshold) for at least
 * `min_unloaded_s`, counted from the first unloaded sample (from the first sample if the record starts unloaded).
 * From the controller's phase (`phase_r`): the first sample of stance (GaitPhase 0 or 1) after a sample of swing
 * (2 or 3); this lags contact by the 10 ms sensor delay.
 */
#include <string>
#include <vector>

#include "bioloco/io/CsvTable.h"

namespace bioloco {

/** Where strikes are read from. */
enum class StrikeSource { Grf, Phase };

struct HeelStrikeOptions {
  StrikeSource source = StrikeSource::Grf;
  double grf_threshold_N = 20.0;  ///< vertical GRF threshold (N)
  double min_unloaded_s = 0.1;    ///< time below the threshold before a strike counts (s)
};

/** Strike times (s) from samples of the vertical GRF (`time_s` increasing, same length as `vertical_grf_N`). */
std::vector<double> heelStrikesFromGrf(const std::vector<double>& time_s, const std::vector<double>& vertical_grf_N,
                                       double grf_threshold_N = 20.0, double min_unloaded_s = 0.1);
/** Strike times (s) from samples of the leg's phase (GaitPhase numbers). */
std::vector<double> heelStrikesFromPhase(const std::vector<double>& time_s, const std::vector<double>& phase);

/** Strikes of the leg with column suffix `leg_suffix` ("_r") in a time series (columns time_s and
 *  grf{suffix}_y_N or phase{suffix}); throws InputError naming a missing column. */
std::vector<double> findHeelStrikes(const CsvTable& timeseries, const std::string& leg_suffix,
                                    const HeelStrikeOptions& options = {});

}  // namespace bioloco
