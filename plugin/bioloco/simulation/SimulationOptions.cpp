#include "bioloco/simulation/SimulationOptions.h"

#include <string>

#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

void checkSimulationOptions(const SimulationOptions& o, const SimulationOptionNames& names) {
  auto inRange = [](const char* option, double v, double lo, double hi, const char* unit) {
    if (!(v >= lo && v <= hi))
      throw InputError(std::string(option) + ": " + formatDoubleExact(v) + " is outside [" + formatDoubleExact(lo) +
                       ", " + formatDoubleExact(hi) + "] " + unit);
  };
  inRange(names.duration, o.duration_s, 1e-3, 1e5, "s");
  inRange(names.accuracy, o.accuracy, 1e-12, 1.0, "(relative)");
  inRange(names.fixed_step, o.fixed_step_s, 1e-6, 0.05, "s");
  if (o.record_interval_s != 0)
    inRange(names.record_interval, o.record_interval_s, 1e-4, o.duration_s, "s (or 0: summary only)");
}

void setIntegratorByName(const std::string& name, SimulationOptions* o, const char* option) {
  if (!parseIntegratorKind(name, &o->integrator))
    throw InputError(std::string(option) + ": unknown '" + name + "' (" + integratorKindNames() + ")");
}

void applyIntegratorHint(const ModelDescription& model, SimulationOptions* o) {
  if (!model.integrator_hint) return;
  o->integrator = model.integrator_hint->integrator;
  if (model.integrator_hint->accuracy) o->accuracy = *model.integrator_hint->accuracy;
  if (model.integrator_hint->fixed_step_s) o->fixed_step_s = *model.integrator_hint->fixed_step_s;
}

}  // namespace bioloco
