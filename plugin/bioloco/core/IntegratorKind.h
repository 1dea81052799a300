#pragma once
/** @file
 * The Simbody integrators bioloco offers, by name (`--integrator`, scenario and model files). Trade-offs measured
 * in docs/benchmarks.md (integrator table).
 */
#include <string>

namespace bioloco {

enum class IntegratorKind {
  RungeKuttaMerson,        ///< rkm: 4th/5th order, error-controlled
  RungeKutta3,             ///< rk3: 3rd order, error-controlled
  SemiExplicitEuler2,      ///< see2: semi-explicit Euler with error control (Simbody SemiExplicitEuler2)
  CPodesBdf,               ///< cpodes: implicit BDF with Newton iterations (stiff systems)
  FixedRungeKutta2,        ///< fixed_rk2: explicit midpoint at a fixed step
  FixedSemiExplicitEuler,  ///< fixed_see: semi-explicit Euler at a fixed step (the paper's scheme)
};
/** rkm | rk3 | see2 | cpodes | fixed_rk2 | fixed_see; false for anything else. */
bool parseIntegratorKind(const std::string& name, IntegratorKind* out);
std::string toString(IntegratorKind k);
/** "rkm, rk3, see2, cpodes, fixed_rk2, fixed_see" (for error messages). */
const char* integratorKindNames();
inline bool isFixedStep(IntegratorKind k) {
  return k == IntegratorKind::FixedRungeKutta2 || k == IntegratorKind::FixedSemiExplicitEuler;
}

}  // namespace bioloco
