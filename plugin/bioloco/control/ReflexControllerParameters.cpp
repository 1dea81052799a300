#include "bioloco/control/ReflexControllerParameters.h"

#include <cstdio>

#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

ReflexControllerParameters loadReflexControllerParameters(const std::string& path) {
  return loadControllerSetup(path).parameters;
}
ReflexControllerParameters parseReflexControllerParameters(const std::string& text, const std::string& source) {
  return parseControllerSetup(text, source).parameters;
}

std::string neuralDelayProblem(const ReflexControllerParameters& p, std::string* key) {
  if (!(p.sample_rate_Hz > 0)) return "";  // not loaded from a file (a hand-built test rig): nothing to check
  const double tick_s = 1.0 / p.sample_rate_Hz;
  const std::pair<const char*, double> delays[] = {{"delays_s.hip", p.delay_hip_s},
                                                   {"delays_s.knee", p.delay_knee_s},
                                                   {"delays_s.ankle", p.delay_ankle_s},
                                                   {"delays_s.contact", p.delay_contact_s}};
  for (const auto& [name, d] : delays)
    if (d > 0 && d < tick_s * (1 - 1e-12)) {
      if (key) *key = name;
      char text[256];
      std::snprintf(text, sizeof text,
                    "neural delay %.6g s is shorter than one tick of the delay lines, 1/%.6g s = %.6g s "
                    "(sample_rate_Hz); use 0 (no delay) or a delay >= %.6g s",
                    d, p.sample_rate_Hz, tick_s, tick_s);
      return text;
    }
  return "";
}

}  // namespace bioloco
