#pragma once
/** @file
 * The standard score of Wang et al. 2012 §6.1 / Table 1: how many human standard deviations a simulated
 * gait-cycle curve is away from the human mean, averaged over the cycle:
 *
 *     score = (1/100) Σ_{i=0..99} |sim(i %) − mean(i %)| / max(sd(i %), sd_floor)
 *
 * Points: the 100 evenly spaced points 0, 1, ..., 99 % of the 101-point curves (100 % is the next cycle's 0 %,
 * so dropping it weights the periodic cycle evenly); no resampling. The paper scores the angles only; we
 * also score the net joint moments per body mass with the same formula.
 *
 * SD floor: the human SD is replaced by `sd_floor` where it is smaller. Defaults 1 deg for angles (inactive for
 * the shipped data: the smallest angle SD is 2.1 deg) and 0.05 N m/kg for moments (the swing-phase ankle
 * moment SD is down to 0.001 N m/kg, which would make a 0.01 N m/kg deviation count as 10 SD; 0.05 N m/kg is
 * the order of inverse-dynamics error, cf. Hamner's 0.05–0.18 N m/kg RMSE against RRA). 0 disables it.
 *
 * No time alignment by default. Optional extras, reported separately: "offset removed" (angles only: the
 * mean of sim − human over 0..99 % is subtracted first, e.g. for Bovi's −20° ankle reference offset) and
 * "aligned" (the simulated cycle circularly shifted by the whole percent s in 0..99 that minimizes the average
 * angle score; moments use the same s).
 */
#include <array>
#include <vector>

#include "bioloco/analysis/HumanReference.h"

namespace bioloco {

struct StandardScoreOptions {
  double angle_sd_floor_deg = 1.0;
  double moment_sd_floor_Nm_per_kg = 0.05;
  bool align = false;  ///< also compute the circular-shift aligned scores
};

/** The score of one curve (sim, mean, sd: ≥ 100 points each); the sim curve is read at (i + shift) mod 100
 *  and has `offset` subtracted. */
double standardScore(const std::vector<double>& sim, const HumanCurve& human, double sd_floor, int shift = 0,
                     double offset = 0.0);

/** Hip, knee, ankle and their mean. */
struct JointScores {
  std::array<double, 3> joint{};
  double average = 0;
};

/** Simulated 101-point mean curves in the reference's units and signs. */
struct SimulatedCurves {
  std::array<std::vector<double>, 3> angle_deg, moment_Nm_per_kg;
};

struct GaitScores {
  JointScores angles, moments, angles_offset_removed;
  bool aligned = false;
  int shift_pct = 0;  ///< aligned: sim(i + shift) is compared with human(i)
  JointScores angles_aligned, moments_aligned;
};

/** Throws InputError naming the joint, the curve and the percent when a simulated curve has a NaN or infinity. */
GaitScores scoreGait(const SimulatedCurves& sim, const HumanReference& ref, const StandardScoreOptions& options = {});

}  // namespace bioloco
