#pragma once
/** @file
 * Finding the non-finite numbers (NaN, ±inf) of a SimTK::State: a cheap all-finite check for the simulation
 * loop, and, after a failure, the first non-finite entry of q, u, z (in that order) or of their derivatives,
 * named by StateEntryNames (coordinate, body, MTU, soft limit).
 */
#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/model/StateEntryNames.h"

namespace bioloco {

/** One non-finite entry of a State. */
struct NonFiniteEntry {
  std::string vector;   ///< "t", "q", "u", "z", or for derivatives "qdot", "udot", "zdot"
  int index = -1;       ///< entry of that vector (−1 for "t")
  double value = 0;     ///< NaN or ±inf
  std::string element;  ///< what the entry belongs to, e.g. "MTU SOL_r (channel 3): normalized fiber length"
  int count = 0;        ///< non-finite entries of q, u and z together (of their derivatives for a "…dot" entry)
  int size = 0;         ///< entries of q, u and z together
  std::vector<std::string> others;  ///< what the next non-finite entries belong to (at most 3)
  /** e.g. "MTU SOL_r (channel 3): normalized fiber length (z[37] = nan; 1 of 72 state entries non-finite)". */
  std::string describe() const;
  /** The part in parentheses: "z[37] = nan; 2 of 72 state entries non-finite; also MTU GAS_r (channel 4): …". */
  std::string details() const;
};

/** Whether the time and every entry of y = (q, u, z) are finite. No allocation (the simulation loop's check). */
bool isFiniteState(const SimTK::State& state);

/** The first non-finite entry of q, u, z (in that order; the time before them), or none. */
std::optional<NonFiniteEntry> findFirstNonFiniteState(const StateEntryNames& names, const SimTK::State& state);

/** The first non-finite entry of qdot, udot, zdot (in that order), or none; `state` must be realized to
 *  Stage::Acceleration. */
std::optional<NonFiniteEntry> findFirstNonFiniteDerivative(const StateEntryNames& names, const SimTK::State& state);

}  // namespace bioloco
