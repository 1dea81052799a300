#pragma once
/** @file
 * Stiffness of a Simbody system at one State: the Jacobian J = ∂ẏ/∂y of the continuous state y = (q, u, z) by
 * central differences (discrete states held at their values), its eigenvalues λ, and which state components
 * dominate the eigenvector of each fast mode. An explicit integrator is stable only for steps h ≲ 2/|λ|max
 * (semi-explicit Euler, real λ), whatever its accuracy setting, so |λ|max says which element sets the step.
 * Used by `tools/bench/stiffness_modes` and the tests that keep the default walker non-stiff
 * (docs/benchmarks.md, "Stiffness").
 */
#include <string>
#include <vector>

#include <Simbody.h>

namespace bioloco {

class GaitSimulation;

/** One eigenmode. λ in 1/s. */
struct StiffnessMode {
  double real_per_s = 0, imag_per_s = 0;
  double magnitude_per_s = 0;                 ///< |λ|
  /** The state components with the largest eigenvector entries, largest first, with |v_i|/|v_max| ∈ (0, 1]. */
  std::vector<std::pair<std::string, double>> dominant;
};

struct StiffnessAnalysisOptions {
  /** Relative central-difference step: h_i = step·max(1, |y_i|). */
  double relative_step = 1e-7;
  int num_modes = 8;           ///< modes reported, fastest first
  int num_dominant = 4;        ///< components listed per mode
};

/** Names of the continuous state components of a gait simulation's model: "q:BODY.i", "u:BODY.i",
 *  "a:MTU", "lce:MTU", "E:MTU", other z as "zK". */
std::vector<std::string> continuousStateNames(const GaitSimulation& sim, const SimTK::State& state);

/** The fastest modes of `system` at `state` (which is copied; Stage::Acceleration is realized on copies). */
std::vector<StiffnessMode> analyzeStiffness(const SimTK::System& system, const SimTK::State& state,
                                            const std::vector<std::string>& names,
                                            const StiffnessAnalysisOptions& options = {});

/** The modes at one instant of a walk. */
struct StiffnessAtInstant {
  double time_s = 0;
  int phase[2] = {0, 0};          ///< GaitPhase of the first two legs (as int; 0 without a gait state machine)
  long long integrator_steps = 0; ///< steps taken to get there
  std::vector<StiffnessMode> modes;
};
/** Walks the simulation's initial state with SemiExplicitEuler2 at 1e-3 (an integrator that copes with stiff
 *  models) and analyzes the state at each of `times` (s, increasing). */
std::vector<StiffnessAtInstant> analyzeStiffnessAlongWalk(const GaitSimulation& sim, std::vector<double> times,
                                                          const StiffnessAnalysisOptions& options = {});

}  // namespace bioloco
