#include "bioloco/control/ReflexControllerComponent.h"
#include "bioloco/control/ReflexControllerParameterTable.h"
#include "bioloco/control/ReflexControllerWiring.h"
#include "bioloco/control/ControllerSetup.h"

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

std::vector<std::string> ReflexControllerComponent::sensedSignals() const {
  const ReflexControllerParameters& p = controller_->getParameters();
  auto ms = [](double s) { return std::to_string(static_cast<int>(s * 1000 + 0.5)) + " ms"; };
  std::vector<std::string> out;
  for (const char* leg : {"leg 0", "leg 1"}) {
    const std::string L = leg;
    out.push_back(L + ": F_HAM, F_GLU, l_HFL, l_HAM, hip flexion and rate, d̃ (hip delay " + ms(p.delay_hip_s) + ")");
    out.push_back(L + ": F_VAS, knee flexion and rate (knee delay " + ms(p.delay_knee_s) + ")");
    out.push_back(L + ": F_SOL, F_GAS, l_TA (ankle delay " + ms(p.delay_ankle_s) + ")");
    out.push_back(L + ": foot contact (contact delay " + ms(p.delay_contact_s) + ")");
  }
  out.push_back("trunk Θ and its rate, COM forward velocity (hip delay " + ms(p.delay_hip_s) + ")");
  return out;
}

std::vector<ComponentParameter> ReflexControllerComponent::parameterTable() const {
  ControllerSetup setup;
  setup.parameters = controller_->getParameters();
  std::vector<ComponentParameter> out;
  for (const ControllerParameterDeclaration& d : controllerParameterTable()) {
    if (std::string(d.key).rfind("initial_state.", 0) == 0) continue;  // the simulation's, not the controller's
    if (d.number) {
      out.push_back({d.key, d.toFile(d.number(setup)), d.unit, d.min, d.max});
    } else if (d.muscles) {
      for (const auto& e : d.muscles(setup).entries())
        out.push_back({std::string(d.key) + "." + e.muscle, e.value, d.unit, d.min, d.max});
    }
  }
  return out;
}

}  // namespace bioloco
