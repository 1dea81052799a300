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

/** The times a still of `poses` poses shows (a filmstrip). */
struct PoseTimes {
  bool gait_cycle = false;     ///< true: poses of the last complete gait cycle; false: the run has none
  double start_s = 0, end_s = 0;
  std::vector<double> times_s;
};
/** With two or more touch-downs of `leg`: `poses` poses of the last complete cycle [start, end), every
 *  (end − start)/poses from start. Otherwise (a standing run, a fall before the second step) no gait cycle is
 *  invented: `poses` poses evenly spaced over the whole record, its first and last rows included (one pose: the
 *  last row). */
PoseTimes filmstripPoseTimes(const GaitResult& result, int leg, int poses);

}  // namespace bioloco
