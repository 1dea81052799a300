#pragma once
/** @file
 * The metabolic energy model evaluated on a table of muscle states (`bioloco metabolics`, used by
 * validation/opensim_metabolics_crosscheck.py). Input columns are found by name, in any order (extra columns are
 * ignored); SI units, velocity < 0 = shortening:
 *   excitation, activation, normalized_fiber_length, fiber_velocity_mps, active_fiber_force_N,
 *   passive_fiber_force_N, mtu_force_N, force_length, optimal_fiber_length_m,
 *   max_contraction_velocity_lopt_per_s (the MetabolicInputs fields), mass_kg, slow_twitch_fraction.
 * Output: those columns in that order, then activation_heat_W, maintenance_heat_W, shortening_heat_W,
 * work_rate_W, total_W (W, per muscle; MetabolicRates).
 */
#include <string>
#include <vector>

#include "bioloco/io/CsvTable.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"

namespace bioloco {

/** The input columns, in output order. */
const std::vector<std::string>& metabolicStateColumns();
/** The rate columns appended to the output. */
const std::vector<std::string>& metabolicRateColumns();

/** One output row per input row. Throws InputError "SOURCE: missing columns A, B (needed: ...)" listing every
 *  missing input column at once (`source_name` names the input, e.g. its file), and "FILE:LINE: column 'NAME':
 *  …" for a NaN or infinite input, an activation or slow_twitch_fraction outside [0, 1] or a mass_kg ≤ 0 (the
 *  file and line of a table read by CsvTable::read; `source_name` and the row for a table built in code). */
CsvTable metabolicRatesTable(const MetabolicEnergyModel& model, const CsvTable& states,
                             const std::string& source_name = "muscle states");

}  // namespace bioloco
