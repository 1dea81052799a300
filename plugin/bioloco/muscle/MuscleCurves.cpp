#include "bioloco/muscle/MuscleCurves.h"

namespace bioloco {

bool parseTendonCurve(const std::string& name, TendonCurve* out) {
  if (name == "gh2010_quadratic") *out = TendonCurve::Gh2010Quadratic;
  else if (name == "thelen2003_exponential") *out = TendonCurve::Thelen2003Exponential;
  else return false;
  return true;
}

std::string toString(TendonCurve c) {
  return c == TendonCurve::Gh2010Quadratic ? "gh2010_quadratic" : "thelen2003_exponential";
}

}  // namespace bioloco
