#pragma once
/** @file
 * Everything a controller file (`format: bioloco-controller/1`) holds: the reflex controller's parameters and the
 * walker's initial state. Its keys are declared once in ReflexControllerParameterTable.h, and the loader here,
 * the writer (ControllerFileWriter.h), the optimizer's parameter space (ReflexControllerParameterSpace.h) and
 * docs/controller_parameters.md all follow that table.
 */
#include <string>

#include "bioloco/control/GaitInitialState.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {

/** Everything a controller file holds: the parameters and the initial state. */
struct ControllerSetup {
  ReflexControllerParameters parameters;
  GaitInitialState initial_state;
};

/** Loads both parts of a controller file: unknown or missing keys, wrong types and out-of-range values throw
 *  InputError naming file, line, column and key. */
ControllerSetup loadControllerSetup(const std::string& controller_path);
/** Same, from text; `source_name` stands in for the file name in messages. */
ControllerSetup parseControllerSetup(const std::string& yaml_text, const std::string& source_name);
/** Same, from a parsed file. */
ControllerSetup parseControllerSetup(const YamlNode& root);
/** The `initial_state:` block of any controller file (a reflex controller or a composition), with the table's
 *  keys, ranges and defaults; the default initial state when the block is absent. */
GaitInitialState parseGaitInitialState(const YamlNode& root);

}  // namespace bioloco
