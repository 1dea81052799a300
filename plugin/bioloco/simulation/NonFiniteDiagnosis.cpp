#include "bioloco/simulation/NonFiniteDiagnosis.h"

#include <algorithm>
#include <cstdio>

#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/IntegratorFactory.h"

namespace bioloco {

namespace {

/** The first non-finite entry of `s`, else (for a finite state) of its derivatives; none if all are finite or the
 *  derivatives cannot be computed. */
std::optional<NonFiniteCause> searchState(const SimTK::System& sys, const StateEntryNames& names,
                                          const SimTK::State& s) {
  if (const auto e = findFirstNonFiniteState(names, s)) return NonFiniteCause{s.getTime(), *e};
  SimTK::State copy = s;
  try {
    sys.realize(copy, SimTK::Stage::Acceleration);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (const auto e = findFirstNonFiniteDerivative(names, copy)) return NonFiniteCause{s.getTime(), *e};
  return std::nullopt;
}

}  // namespace

std::string NonFiniteCause::describe() const {
  char t[48];
  std::snprintf(t, sizeof t, "%.6f s", time_s);
  if (entry.vector == "t") return "the time became non-finite after t = " + std::string(t);
  const bool derivative = entry.vector.size() > 1;
  return (derivative ? "the derivative of " + entry.element + " is non-finite at t = "
                     : entry.element + " became non-finite at t = ") +
         t + " (" + entry.details() + ")";
}

std::optional<NonFiniteCause> diagnoseNonFiniteRun(const GaitSimulation& sim, const SimulationOptions& o,
                                                   int failedChunk, double chunk, const SimTK::State& failedState) {
  const MusculoskeletalModel& model = sim.model();
  const SimTK::System& sys = model.getSystem();
  const StateEntryNames names(model, failedState);
  try {
    // The same start and the same stepping as GaitSimulation::run up to the last chunk that ended finite.
    SimTK::State s0 = sim.makeInitialState();
    sys.realize(s0, SimTK::Stage::Velocity);
    auto integ = makeIntegrator(o, sys, sim.controllers().maxStepSize());
    SimTK::TimeStepper stepper(sys, *integ);
    stepper.initialize(s0);
    for (int k = 1; k < failedChunk; ++k) stepper.stepTo(std::min(k * chunk, o.duration_s));
    // Then one internal step at a time (the same steps: interpolation is off, the report time is the same).
    const double end = std::min(failedChunk * chunk, o.duration_s);
    integ->setReturnEveryInternalStep(true);
    while (integ->getTime() < end) {
      try {
        integ->stepTo(end);
      } catch (const std::exception&) {
        // The integrator restored its last good state; a step from it failed.
        if (auto c = searchState(sys, names, integ->getState())) return c;
        break;
      }
      const SimTK::State& s = integ->getState();
      if (!isFiniteState(s)) {
        if (auto c = searchState(sys, names, s)) return c;
        break;
      }
    }
  } catch (const std::exception&) {
    // The replay failed earlier than the run (it should not); fall back on the run's own state.
  }
  return searchState(sys, names, failedState);
}

}  // namespace bioloco
