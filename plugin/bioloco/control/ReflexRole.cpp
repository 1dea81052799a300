#include "bioloco/control/ReflexRole.h"

namespace bioloco {

const char* toString(ReflexRole role) {
  switch (role) {
    case ReflexRole::SOL: return "SOL";
    case ReflexRole::TA: return "TA";
    case ReflexRole::GAS: return "GAS";
    case ReflexRole::VAS: return "VAS";
    case ReflexRole::HAM: return "HAM";
    case ReflexRole::RF: return "RF";
    case ReflexRole::GLU: return "GLU";
    case ReflexRole::HFL: return "HFL";
  }
  return "?";
}

}  // namespace bioloco
