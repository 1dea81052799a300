#include "bioloco/simulation/SimulationOptions.h"

#include <algorithm>
#include <string>

#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

void checkSimulationArguments(const SimulationOptions& o, const SimulationOptionNames& names) {
  auto inRange = [](const char* option, double v, double lo, double hi, const char* unit) {
    if (!(v >= lo && v <= hi))
      throw InputError(std::string(option) + ": " + formatDoubleExact(v) + " is outside [" + formatDoubleExact(lo) +
                       ", " + formatDoubleExact(hi) + "] " + unit);
  };
  auto inRangeOf = [&](const char* option, double v, const Range& r, const char* unit) {
    inRange(option, v, r.min, r.max, unit);
  };
  inRangeOf(names.duration, o.duration_s, SimulationSettingRanges::duration_s(), "s");
  if (o.max_wall_time_s != 0)
    inRangeOf(names.max_wall_time, o.max_wall_time_s, SimulationSettingRanges::max_wall_time_s(), "s");
  inRangeOf(names.accuracy, o.accuracy, SimulationSettingRanges::accuracy(), "(relative)");
  inRangeOf(names.fixed_step, o.fixed_step_s, SimulationSettingRanges::fixed_step_s(), "s");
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

void checkSimulationOptions(const SimulationOptions& o) {
  const auto check = [](const char* key, double v, const Range& r) {
    if (!r.contains(v))
      throw InputError(std::string("SimulationOptions::") + key + ": " + formatDoubleExact(v) +
                       " outside the allowed range " + r.describe());
  };
  check("duration_s", o.duration_s, SimulationSettingRanges::duration_s());
  if (isFixedStep(o.integrator)) check("fixed_step_s", o.fixed_step_s, SimulationSettingRanges::fixed_step_s());
  else check("accuracy", o.accuracy, SimulationSettingRanges::accuracy());
  if (o.record_interval_s != 0) check("record_interval_s", o.record_interval_s, Range::closed(1e-4, o.duration_s));
  else check("check_interval_s", o.check_interval_s, SimulationSettingRanges::check_interval_s());
  check("max_wall_time_s", o.max_wall_time_s, Range::nonNegative());
  if (o.max_integrator_steps < 0) check("max_integrator_steps", static_cast<double>(o.max_integrator_steps), Range::nonNegative());
  check("fall_com_height_fraction", o.fall_com_height_fraction, Range::closed(-1e3, 1e3));
  check("fall_knee_height_m", o.fall_knee_height_m, Range::closed(-1e3, 1e3));
}

double fixedStepUsed(const SimulationOptions& o, double max_step_s) { return std::min(o.fixed_step_s, max_step_s); }

}  // namespace bioloco
