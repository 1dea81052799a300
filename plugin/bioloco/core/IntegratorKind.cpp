#include "bioloco/core/IntegratorKind.h"

namespace bioloco {

bool parseIntegratorKind(const std::string& n, IntegratorKind* out) {
  if (n == "rkm") *out = IntegratorKind::RungeKuttaMerson;
  else if (n == "rk3") *out = IntegratorKind::RungeKutta3;
  else if (n == "see2") *out = IntegratorKind::SemiExplicitEuler2;
  else if (n == "cpodes") *out = IntegratorKind::CPodesBdf;
  else if (n == "fixed_rk2") *out = IntegratorKind::FixedRungeKutta2;
  else if (n == "fixed_see") *out = IntegratorKind::FixedSemiExplicitEuler;
  else return false;
  return true;
}

std::string toString(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::RungeKuttaMerson: return "rkm";
    case IntegratorKind::RungeKutta3: return "rk3";
    case IntegratorKind::SemiExplicitEuler2: return "see2";
    case IntegratorKind::CPodesBdf: return "cpodes";
    case IntegratorKind::FixedRungeKutta2: return "fixed_rk2";
    case IntegratorKind::FixedSemiExplicitEuler: return "fixed_see";
  }
  return "?";
}

const char* integratorKindNames() { return "rkm, rk3, see2, cpodes, fixed_rk2, fixed_see"; }

}  // namespace bioloco
