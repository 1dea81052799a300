#pragma once
/** @file Finding a gait cycle in a recorded result, from the heel strikes of one leg (simulation/HeelStrikes.h). */
#include <utility>
#include <vector>

#include "bioloco/simulation/GaitResult.h"

namespace bioloco {

/** Touch-downs (s) of leg `leg` (index into the model's legs): its vertical GRF (column grf{suffix}_y_N) rising
 *  through `threshold_N` after at least `min_swing_s` below it, the time linearly interpolated
 *  (heelStrikesFromGrf). Empty when the leg or the column is absent. */
std::vector<double> findTouchDowns(const GaitResult& result, int leg, double threshold_N = 20.0,
                                   double min_swing_s = 0.1);

/** [start, end) of the last complete gait cycle (between the last two touch-downs of `leg`); when there are
 *  fewer than two touch-downs, the last `fallback_s` seconds of the record (or all of it). */
std::pair<double, double> lastGaitCycle(const GaitResult& result, int leg = 0, double fallback_s = 1.2);

}  // namespace bioloco
