#pragma once
/** @file
 * How a musculotendon unit spans one joint: moment arm and length contribution as functions of the joint's
 * GH2010 inner angle φ (rad; 180° = straight knee/hip, 90° = neutral ankle, larger φ = extension /
 * plantarflexion). Source: GH2010 (Geyer & Herr 2010) and the paper §3.1 (variable moment arm
 * τ = r·cos(θ − φ_max)·F at knee and ankle, constant at the hip).
 */
#include <cmath>
#include <string>

namespace bioloco {

/** One joint spanned by an MTU.
 *
 * With s = action_sign (+1 if the MTU's torque increases φ: hip/knee extension, ankle plantarflexion; −1
 * otherwise), the torque on φ is τ_φ = s·r(φ)·F_MTU and the MTU length is
 *   l_MTU = l_opt + l_slack − Σ_joints s·ρ·∫_{φ_ref}^{φ} r(φ') dφ',
 * so the MTU shortens whenever its joint moves in its action direction. ρ (GH2010's "ρ") scales the
 * length change only, modelling pennation and non-straight paths. */
struct JointAttachment {
  /** Name of the joint coordinate in the model (e.g. "hip", "knee", "ankle"). */
  std::string joint;
  /** +1: the torque increases the inner angle φ; −1: decreases it. */
  int action_sign = +1;
  /** true: r(φ) = r·cos(φ − φ_max) (knee, ankle); false: constant r (hip). */
  bool variable_arm = false;
  /** Maximum (or constant) moment arm r (m). */
  double moment_arm_m = 0.0;
  /** Inner angle of the maximum moment arm φ_max (rad); used when variable_arm. */
  double phi_max_rad = 0.0;
  /** Inner angle φ_ref (rad) at which the MTU length is l_opt + l_slack (if alone on the joint). */
  double phi_ref_rad = 0.0;
  /** Length-change scale ρ (dimensionless, GH2010). */
  double rho = 1.0;

  /** Moment arm r(φ) (m), always ≥ 0 in the joint's usable range. */
  double momentArm(double phi_rad) const {
    return variable_arm ? moment_arm_m * std::cos(phi_rad - phi_max_rad) : moment_arm_m;
  }
  /** Contribution to l_MTU − (l_opt + l_slack) (m): −s·ρ·∫_{φ_ref}^{φ} r. */
  double lengthChange(double phi_rad) const {
    const double integral =
        variable_arm ? moment_arm_m * (std::sin(phi_rad - phi_max_rad) - std::sin(phi_ref_rad - phi_max_rad))
                     : moment_arm_m * (phi_rad - phi_ref_rad);
    return -action_sign * rho * integral;
  }
  /** d l_MTU / dφ (m/rad) = −s·ρ·r(φ). */
  double lengthDerivative(double phi_rad) const { return -action_sign * rho * momentArm(phi_rad); }
};

}  // namespace bioloco
