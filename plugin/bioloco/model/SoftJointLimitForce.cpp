#include "bioloco/model/SoftJointLimitForce.h"

namespace bioloco {

using SimTK::State;

class SoftJointLimitForce::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::GeneralForceSubsystem& f, const SimTK::SimbodyMatterSubsystem& m, const JointCoordinate& c,
       const SoftJointLimitParameters& p)
      : forces_(f), matter_(m), coord_(c), p_(p) {}

  void realizeTopology(State& s) const override { z_ = forces_.allocateZ(s, SimTK::Vector(1, 0.0)); }

  double torqueAt(const State& s) const {
    return torque(p_, coord_.angle(matter_, s), coord_.angularVelocity(matter_, s));
  }

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    const double tau = torqueAt(s);
    if (tau != 0.0) coord_.applyTorque(matter_, s, tau, mobilityForces);
    forces_.updZDot(s)[z_] = tau * tau;
  }
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  JointCoordinate coord_;
  SoftJointLimitParameters p_;
  mutable SimTK::ZIndex z_;
};

double SoftJointLimitForce::torque(const SoftJointLimitParameters& p, double phi, double phidot) {
  const double w = p.max_velocity_rad_per_s;
  if (p.upper_rad && phi > *p.upper_rad) {
    const double factor = 1.0 + phidot / w;
    return factor > 0.0 ? -p.stiffness_Nm_per_rad * (phi - *p.upper_rad) * factor : 0.0;
  }
  if (p.lower_rad && phi < *p.lower_rad) {
    const double factor = 1.0 - phidot / w;
    return factor > 0.0 ? p.stiffness_Nm_per_rad * (*p.lower_rad - phi) * factor : 0.0;
  }
  return 0.0;
}

SoftJointLimitForce::SoftJointLimitForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::SimbodyMatterSubsystem& matter,
                                         const JointCoordinate& coordinate, const SoftJointLimitParameters& p)
    : CustomForceHandle(forces, new Impl(forces, matter, coordinate, p)) {}

const SoftJointLimitForce::Impl& SoftJointLimitForce::impl() const { return implementationAs<Impl>(); }

double SoftJointLimitForce::getTorque(const State& s) const { return impl().torqueAt(s); }
double SoftJointLimitForce::getIntegratedSquaredTorque(const State& s) const {
  return impl().forces_.getZ(s)[impl().z_];
}
void SoftJointLimitForce::setIntegratedSquaredTorque(State& s, double v) const {
  impl().forces_.updZ(s)[impl().z_] = v;
}
int SoftJointLimitForce::getZIndexInState(const State& s) const {
  return s.getZStart(impl().forces_.getMySubsystemIndex()) + impl().z_;
}
const JointCoordinate& SoftJointLimitForce::getCoordinate() const { return impl().coord_; }
const SoftJointLimitParameters& SoftJointLimitForce::getParameters() const { return impl().p_; }

}  // namespace bioloco
