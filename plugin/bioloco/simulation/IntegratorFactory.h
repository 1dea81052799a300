#pragma once
/** @file The Simbody integrator of a SimulationOptions (kind, accuracy or fixed step, maximum step). */
#include <memory>

#include <Simbody.h>

#include "bioloco/simulation/SimulationOptions.h"

namespace bioloco {

/** A new integrator for `system`: fixed-step kinds step at min(fixed_step_s, max_step_s); error-controlled ones
 *  use `accuracy` and never step beyond `max_step_s` (the controllers' smallest neural delay). Interpolation is
 *  off, so every reported state is a step end (the controllers' delay lines are appended from those). */
std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimulationOptions& options, const SimTK::System& system,
                                                  double max_step_s);

}  // namespace bioloco
