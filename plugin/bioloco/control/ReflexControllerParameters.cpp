#include "bioloco/control/ReflexControllerParameters.h"

#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

ReflexControllerParameters loadReflexControllerParameters(const std::string& path) {
  return loadControllerSetup(path).parameters;
}
ReflexControllerParameters parseReflexControllerParameters(const std::string& text, const std::string& source) {
  return parseControllerSetup(text, source).parameters;
}

}  // namespace bioloco
