#include "bioloco/core/NumberFormat.h"

#include <cstdio>
#include <cstdlib>

namespace bioloco {

std::string formatDoubleExact(double x) {
  char buf[64];
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace bioloco
