#include "bioloco/muscle/MusculotendonBench.h"

namespace bioloco {

MusculotendonBench::MusculotendonBench(const MusculotendonParameters& muscle, const MuscleCurveParameters& curves,
                                       const MetabolicEnergyModelOptions& metOptions, double l0, double mass,
                                       double damping)
    : matter_(system_), forces_(system_), metabolics_(metOptions) {
  forces_.setNumberOfThreads(1);
  SimTK::Body::Rigid body(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::UnitInertia(1e-3)));
  slider_ = SimTK::MobilizedBody::Slider(matter_.Ground(), SimTK::Transform(), body, SimTK::Transform());
  // The bench coordinate: φ = x (m); the MTU pulls toward −x with a unit "moment arm", so l = l_0 + x.
  MusculotendonParameters p = muscle;
  JointAttachment a;
  a.joint = "slider";
  a.action_sign = -1;
  a.variable_arm = false;
  a.moment_arm_m = 1.0;
  a.rho = 1.0;
  a.phi_ref_rad = p.referenceLength() - l0;  // l = l_ref + (x − φ_ref) = l_0 + x
  p.joints = {a};
  mtu_ = std::make_unique<MusculotendonForce>(forces_, matter_, p, curves, metabolics_,
                                              std::vector<JointCoordinate>{JointCoordinate("slider", slider_, 0, 0, 1)},
                                              &excitation_, 0);
  load_ = std::make_unique<SimTK::Force::MobilityConstantForce>(forces_, slider_, 0, 0.0);
  if (damping > 0) damper_ = std::make_unique<SimTK::Force::MobilityLinearDamper>(forces_, slider_, 0, damping);
  system_.realizeTopology();
}

void MusculotendonBench::setExternalLoad(SimTK::State& s, double load) const { load_->setForce(s, load); }

SimTK::State MusculotendonBench::initialState() {
  SimTK::State s = system_.getDefaultState();
  system_.realizeModel(s);
  slider_.lock(s, SimTK::Motion::Position);
  system_.realizeModel(s);
  return s;
}

}  // namespace bioloco
