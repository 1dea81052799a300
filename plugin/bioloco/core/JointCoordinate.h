#pragma once
/** @file
 * A named scalar joint coordinate of a Simbody mobilizer, with the affine map from the mobilizer's q to the
 * GH2010 inner angle φ that muscle geometry and soft limits use: φ = offset + sign·q (rad). The q must have
 * qdot = u for one generalized speed u: every q of Pin, Slider, Universal, Gimbal and Planar mobilizers (u has
 * the q's index), and the three translations q4..q6 of a Free mobilizer (u3..u5; its q0..q3 are a quaternion);
 * no q of a Ball. Source for the inner-angle convention: Geyer & Herr 2010, IEEE TNSRE 18(3), Fig. 1.
 */
#include <string>

#include <Simbody.h>

namespace bioloco {

class JointCoordinate {
 public:
  JointCoordinate() = default;
  /** `which` selects the q of the mobilizer and `which_u` its generalized speed (default: the same index);
   *  φ = offset_rad + sign·q. */
  JointCoordinate(std::string name, const SimTK::MobilizedBody& mobod, int which, double offset_rad, double sign,
                  int which_u = -1)
      : name_(std::move(name)), mobod_(mobod.getMobilizedBodyIndex()), which_(which),
        whichU_(which_u < 0 ? which : which_u), offset_(offset_rad), sign_(sign) {}

  const std::string& name() const { return name_; }
  SimTK::MobilizedBodyIndex mobilizedBodyIndex() const { return mobod_; }
  int which() const { return which_; }
  int whichU() const { return whichU_; }
  double offset() const { return offset_; }
  double sign() const { return sign_; }

  /** Inner angle φ (rad). Requires Stage::Model (q is state). */
  double angle(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    const SimTK::Vector& q = s.getQ();
    return offset_ + sign_ * (q.hasContiguousData() ? q.getContiguousScalarData()[qIndex(matter, s)] : q[qIndex(matter, s)]);
  }
  /** dφ/dt (rad/s). */
  double angularVelocity(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    const SimTK::Vector& u = s.getU();
    return sign_ * (u.hasContiguousData() ? u.getContiguousScalarData()[uIndex(matter, s)] : u[uIndex(matter, s)]);
  }
  /** Sets q so that φ = phi_rad. */
  void setAngle(const SimTK::SimbodyMatterSubsystem& matter, SimTK::State& s, double phi_rad) const {
    matter.getMobilizedBody(mobod_).setOneQ(s, which_, (phi_rad - offset_) / sign_);
  }
  void setAngularVelocity(const SimTK::SimbodyMatterSubsystem& matter, SimTK::State& s, double dphi) const {
    matter.getMobilizedBody(mobod_).setOneU(s, whichU_, dphi / sign_);
  }
  /** Adds a torque τ_φ (N·m, acting to increase φ) as the generalized force sign·τ_φ on the mobilizer. */
  void applyTorque(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, double torque,
                   SimTK::Vector& mobilityForces) const {
    if (mobilityForces.hasContiguousData()) mobilityForces.updContiguousScalarData()[uIndex(matter, s)] += sign_ * torque;
    else mobilityForces[uIndex(matter, s)] += sign_ * torque;
  }

 private:
  std::string name_;
  SimTK::MobilizedBodyIndex mobod_;
  int which_ = 0;
  int whichU_ = 0;
  double offset_ = 0.0;
  double sign_ = 1.0;
  // Global q and u indices of this coordinate, resolved on first use. They are fixed by the System's
  // topology and Model stage (no mobilizer here renumbers its q or u), and looking
  // them up through the MobilizedBody handle costs a dynamic_cast per call in Simbody 3.7 (callgrind).
  int qIndex(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    if (q_ < 0) q_ = matter.getMobilizedBody(mobod_).getFirstQIndex(s) + which_;
    return q_;
  }
  int uIndex(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    if (u_ < 0) u_ = matter.getMobilizedBody(mobod_).getFirstUIndex(s) + whichU_;
    return u_;
  }
  mutable int q_ = -1, u_ = -1;
};

}  // namespace bioloco
