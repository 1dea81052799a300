#pragma once
/** @file
 * A muscle set: the element-law constants and options shared by all MTUs, the metabolic model options, and
 * the parameters of each MTU type, as loaded from a muscle-set YAML file (format in docs/muscle_model.md and the commented
 * shipped example `models/muscles/gh2010.yaml`).
 */
#include <string>
#include <vector>

#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MuscleCurves.h"
#include "bioloco/muscle/MusculotendonParameters.h"

namespace bioloco {

struct MuscleSet {
  /** Name and citation text from the file. */
  std::string name, source;
  MuscleCurveParameters curves;
  MetabolicEnergyModelOptions metabolics;
  std::vector<MusculotendonParameters> muscles;

  /** The MTU called `name`, or nullptr. */
  const MusculotendonParameters* find(const std::string& name) const;
  /** The MTU called `name`; throws InputError listing the known names if absent. */
  const MusculotendonParameters& get(const std::string& name) const;
};

/** Loads and validates a muscle-set file. Unknown or missing keys, wrong types and out-of-range values throw
 *  InputError naming file, line, column and key. */
MuscleSet loadMuscleSet(const std::string& path);
/** Same, from text (tests). */
MuscleSet parseMuscleSet(const std::string& yaml_text, const std::string& source_name);

/** Checks one MTU's numbers against the ranges the muscle-set loader accepts (F0, l_opt, l_slack, v_max, τ, minimum
 *  excitation, slow-twitch fraction, mass); InputError "WHERE: FIELD VALUE is outside RANGE" otherwise. For
 *  parameters set in code (ModelDescription's setMtuParameters, the Python module's `model.muscles[...]`). */
void checkMusculotendonParameters(const MusculotendonParameters& parameters, const std::string& where);

class YamlNode;
/** Applies an `options:` block (fl_exponent, pe_scaled_by_fv, tendon_curve, fiber_damping, activation_dynamics;
 *  all optional) to
 *  `curves`: the muscle-set file's own block, and a model file's `muscles: options:` override. */
void applyMuscleOptions(const YamlNode& options, MuscleCurveParameters* curves);

}  // namespace bioloco
