#pragma once
/** @file
 * Initial fiber–tendon equilibrium of an MTU: the fiber length (and velocity) at which tendon and fiber
 * forces balance for a given activation, MTU length and MTU lengthening velocity.
 *
 * Static stage (always): bracket and bisect the force balance at v_CE = 0,
 *   r(l̃) = f_SE(ε(l̃)) + f_BE(l̃) − a·f_L(l̃) − f_PE(l̃) = 0,
 * over [min, max] normalized fiber lengths on a grid, keeping only stable roots (r decreasing) and choosing the
 * one closest to l_opt. This never fails to return a length: with no root (an MTU stretched far beyond its
 * range) it returns the bound and says so.
 *
 * Velocity stage (option, default on): when the MTU is moving, solve jointly for (l̃, ṽ) the force balance
 * f_SE + f_BE = (a·f_L + f_PE)·f_V(ṽ) (or its additive-PE form) together with equal force rates in tendon and
 * fiber, k_SE·(v_MTU − v_CE) = k_CE·v_CE, a 2×2 bounded nonlinear least-squares problem solved by Ceres
 * (Levenberg–Marquardt with automatic differentiation, started from the static root). This is where Ceres does
 * real work in bioloco: the residual is non-smooth across curve branches and the solve must respect bounds.
 */
#include <string>

#include <Simbody.h>

#include "bioloco/muscle/MuscleCurves.h"
#include "bioloco/muscle/MusculotendonParameters.h"

namespace bioloco {

class MusculotendonForce;

struct MusculotendonEquilibriumOptions {
  /** Also solve the velocity split when v_MTU ≠ 0 (else v_CE = 0). */
  bool velocity_dependent = true;
  /** Search interval for l̃ (dimensionless). */
  double min_normalized_fiber_length = 0.2;
  double max_normalized_fiber_length = 2.0;
  /** Grid points of the bracketing scan. */
  int bracket_samples = 200;
  /** Bisection tolerance on l̃. */
  double length_tolerance = 1e-12;
  /** Ceres iteration limit for the velocity stage. */
  int max_iterations = 100;
};

struct MusculotendonEquilibrium {
  double normalized_fiber_length = 1.0;    ///< l̃
  double normalized_fiber_velocity = 0.0;  ///< ṽ (units of v_max·l_opt)
  double force_residual = 0.0;             ///< |force balance| / F0 at the solution
  bool converged = false;
  std::string message;                     ///< why not converged, or "" when converged
};

MusculotendonEquilibrium solveMusculotendonEquilibrium(const MusculotendonParameters& muscle,
                                                       const MuscleCurveParameters& curves, double activation,
                                                       double mtu_length_m, double mtu_velocity_mps,
                                                       const MusculotendonEquilibriumOptions& options = {});

/** Realizes `state` to Velocity, solves the equilibrium at the MTU's current activation and joint state, and
 *  writes l̃ into the state. Returns the solution. */
MusculotendonEquilibrium equilibrate(const MusculotendonForce& mtu, SimTK::State& state,
                                     const MusculotendonEquilibriumOptions& options = {});

}  // namespace bioloco
