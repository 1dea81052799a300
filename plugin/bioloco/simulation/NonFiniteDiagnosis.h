#pragma once
/** @file
 * Why a gait simulation went non-finite: after GaitSimulation::run has met a NaN/inf state or an integrator
 * exception (e.g. Simbody's "Inertia matrix contains a NaN"), this replays the run to find the first state
 * entry that became non-finite and names it (coordinate, body, MTU, soft limit: StateEntryNames). Runs only after
 * a failure and costs about as much as the failed run again; nothing here is on the per-step path.
 */
#include <optional>
#include <string>

#include <Simbody.h>

#include "bioloco/simulation/NonFiniteState.h"
#include "bioloco/simulation/SimulationOptions.h"

namespace bioloco {

class GaitSimulation;

/** The first non-finite number of a failed run. */
struct NonFiniteCause {
  /** Time (s) of the state that holds `entry`: the first state with a non-finite entry, or, when a step failed
   *  while every state was finite, the last finite state (then `entry` is one of its derivatives). */
  double time_s = 0;
  NonFiniteEntry entry;
  /** e.g. "MTU SOL_r (channel 3): normalized fiber length became non-finite at t = 0.125833 s (z[37] = nan; 1 of
   *  141 state entries non-finite)". */
  std::string describe() const;
};

/** Replays `sim` with `options` from its initial state: chunks 1 … failed_chunk − 1 of `chunk_s` each, as
 *  GaitSimulation::run steps them (same integrator, same report times, hence the same steps), then internal step
 *  by internal step through chunk `failed_chunk`, until a state has a non-finite entry or a step throws (then
 *  the last finite state's derivatives are searched). When the replay does not fail, `failed_state` (the run's
 *  state at its failure) is searched instead. None when nothing non-finite is found. */
std::optional<NonFiniteCause> diagnoseNonFiniteRun(const GaitSimulation& sim, const SimulationOptions& options,
                                                   int failed_chunk, double chunk_s,
                                                   const SimTK::State& failed_state);

}  // namespace bioloco
