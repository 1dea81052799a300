#include "bioloco/control/GaitInitialState.h"

#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

GaitInitialState loadGaitInitialState(const std::string& path) {
  return parseGaitInitialState(YamlNode::loadFile(path));
}

}  // namespace bioloco
