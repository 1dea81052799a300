#pragma once
/** @file
 * Contraction dynamics of a Hill-type MTU as a pure function (no Simbody state): given activation a,
 * normalized fiber length l̃ and MTU length, the force balance F_SE + F_BE = F_CE + F_PE gives f_V and, by
 * inverting the force–velocity law, the fiber velocity. Source: GH2010 mdl (Geyer & Herr 2010);
 * the paper §3.1. Used by MusculotendonForce (the Simbody element) and by the equilibrium solver.
 */
#include "bioloco/muscle/MuscleCurves.h"
#include "bioloco/muscle/MusculotendonParameters.h"

namespace bioloco {

/** Everything the contraction dynamics computes for one MTU at one instant. Forces in N, lengths in m,
 *  velocities in m/s (negative = shortening); normalized quantities are marked. */
struct MusculotendonKinematics {
  double mtu_length_m = 0;
  double fiber_length_m = 0;
  double normalized_fiber_length = 0;   ///< l̃ = l_CE/l_opt
  double tendon_strain = 0;             ///< ε = (l_SE − l_slack)/l_slack
  double fiber_velocity_mps = 0;        ///< v_CE (m/s), < 0 shortening
  double normalized_fiber_velocity = 0; ///< ṽ = v_CE/(v_max·l_opt)
  double force_length = 0;              ///< f_L(l̃)
  double force_velocity = 0;            ///< f_V from the force balance (after regularization)
  double active_fiber_force_N = 0;      ///< F_CE = a·F0·f_L·f_V
  double passive_fiber_force_N = 0;     ///< F_PE = F0·f_PE (·f_V if pe_scaled_by_fv)
  double buffer_force_N = 0;            ///< F_BE = F0·f_BE
  double damping_force_N = 0;           ///< F0·β·ṽ (fiber damping; 0 unless the option is set)
  double tendon_force_N = 0;            ///< F_MTU = F_SE = F0·f_SE
  bool fv_regularized = false;          ///< the denominator floor or the f_V clamps were active
};

/** Computes contraction dynamics. All inputs finite; a is clamped to [min_excitation, 1] and l̃ to > 0. */
MusculotendonKinematics computeContraction(const MusculotendonParameters& muscle,
                                           const MuscleCurveParameters& curves, double activation,
                                           double normalized_fiber_length, double mtu_length_m);

}  // namespace bioloco
