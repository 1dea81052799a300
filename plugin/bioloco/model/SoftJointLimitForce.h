#pragma once
/** @file
 * GH2010 soft joint limit on one joint coordinate, as its own Simbody force element, so that its torque can
 * be reported apart from muscle torques (the paper's J_L, §5.1, penalizes its square).
 *
 * In inner-angle terms (φ, see JointCoordinate), with stiffness k and velocity scale ω_max
 * (Geyer & Herr 2010):
 *   above the upper limit: τ = −k·(φ − φ_up)·(1 + φ̇/ω_max), applied only while φ̇ > −ω_max;
 *   below the lower limit: τ =  k·(φ_low − φ)·(1 − φ̇/ω_max), applied only while φ̇ <  ω_max;
 * so the limit pushes back and damps, but never pulls. One Z state holds ∫τ² dt (N²·m²·s) for J_L.
 */
#include <optional>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"

#include "bioloco/core/JointCoordinate.h"

namespace bioloco {

/** Parameters of one soft limit (inner angles in rad). */
struct SoftJointLimitParameters {
  std::optional<double> lower_rad;      ///< φ_low, none = no lower limit
  std::optional<double> upper_rad;      ///< φ_up, none = no upper limit
  double stiffness_Nm_per_rad = 0.0;    ///< k (GH2010: 0.3 N·m/deg = 17.19 N·m/rad)
  double max_velocity_rad_per_s = 0.0;  ///< ω_max (GH2010: 1°/s = 0.01745 rad/s)
};

class SoftJointLimitForce : public CustomForceHandle {
 public:
  SoftJointLimitForce(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                      const JointCoordinate& coordinate, const SoftJointLimitParameters& parameters);
  /** Limit torque on φ (N·m); Stage ≥ Velocity. */
  double getTorque(const SimTK::State& s) const;
  /** ∫τ² dt since the start (N²·m²·s). */
  double getIntegratedSquaredTorque(const SimTK::State& s) const;
  void setIntegratedSquaredTorque(SimTK::State& s, double value) const;
  /** Index in State::getZ() of the ∫τ² state; Stage ≥ Model (for naming state entries in messages). */
  int getZIndexInState(const SimTK::State& s) const;
  const JointCoordinate& getCoordinate() const;
  const SoftJointLimitParameters& getParameters() const;

  /** The torque law as a pure function (for tests and reports). */
  static double torque(const SoftJointLimitParameters& p, double phi_rad, double phidot_rad_per_s);

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
