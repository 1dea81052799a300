#include "bioloco/control/ReflexControllerComponent.h"
#include "bioloco/control/ReflexControllerWiring.h"

#include <stdexcept>

#include "bioloco/io/InputError.h"

namespace bioloco {

ReflexControllerComponent::ReflexControllerComponent(MusculoskeletalModel& model,
                                                     const ReflexControllerParameters& parameters) {
  ReflexControllerWiring w;
  try {
    w = wireReflexController(model, parameters);  // InputError naming the file and key when something is missing
  } catch (const std::out_of_range& e) {  // a name the controller needs is not in the model
    throw InputError(model.getDescription().file + ": the reflex controller cannot be wired to this model: " +
                     e.what());
  }
  controller_ = std::make_unique<ReflexController>(model.updForces(), model.getMatter(), w, parameters);
  for (const auto& leg : w.legs)
    for (int ch : leg.channels) channels_.push_back(ch);
}

}  // namespace bioloco
