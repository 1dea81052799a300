#include "bioloco/simulation/IntegratorFactory.h"

#include <algorithm>

namespace bioloco {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimulationOptions& o, const SimTK::System& sys,
                                                  double maxStep) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (o.integrator) {
    case IntegratorKind::RungeKuttaMerson: integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys); break;
    case IntegratorKind::RungeKutta3: integ = std::make_unique<SimTK::RungeKutta3Integrator>(sys); break;
    case IntegratorKind::SemiExplicitEuler2: integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(sys); break;
    case IntegratorKind::CPodesBdf:
      integ = std::make_unique<SimTK::CPodesIntegrator>(sys, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
      break;
    case IntegratorKind::FixedRungeKutta2: integ = std::make_unique<SimTK::RungeKutta2Integrator>(sys); break;
    case IntegratorKind::FixedSemiExplicitEuler:
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(sys, o.fixed_step_s);
      break;
  }
  if (isFixedStep(o.integrator)) {
    integ->setFixedStepSize(fixedStepUsed(o, maxStep));
  } else {
    integ->setAccuracy(o.accuracy);
    integ->setMaximumStepSize(maxStep);
  }
  integ->setAllowInterpolation(false);
  return integ;
}

}  // namespace bioloco
