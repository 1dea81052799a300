#include "bioloco/simulation/SimulationOptions.h"

#include <algorithm>

namespace bioloco {

void applyIntegratorHint(const ModelDescription& model, SimulationOptions* o) {
  if (!model.integrator_hint) return;
  o->integrator = model.integrator_hint->integrator;
  if (model.integrator_hint->accuracy) o->accuracy = *model.integrator_hint->accuracy;
  if (model.integrator_hint->fixed_step_s) o->fixed_step_s = *model.integrator_hint->fixed_step_s;
}

double fixedStepUsed(const SimulationOptions& o, double max_step_s) { return std::min(o.fixed_step_s, max_step_s); }

}  // namespace bioloco
