#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {

MusculotendonForce::MusculotendonForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::SimbodyMatterSubsystem& matter,
                                       const MusculotendonParameters& parameters, const MuscleCurveParameters& curves,
                                       const MetabolicEnergyModel& metabolics,
                                       const std::vector<JointCoordinate>& coordinates,
                                       const ExcitationSource* excitation, int channel)
    : set_(forces, matter, curves, metabolics, excitation), index_(0) {
  set_.add(parameters, coordinates, channel);
}

double MusculotendonForce::getActivation(const SimTK::State& s) const {
  // Without activation dynamics (the ablation option) a = u, which needs the excitation (Stage::Time and later).
  return getCurves().activation_dynamics ? set_.getZ(s, index_, 0) : getOutputs(s).activation;
}

}  // namespace bioloco
