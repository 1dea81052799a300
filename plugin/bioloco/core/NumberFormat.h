#pragma once
/** @file Number formatting for files that must read back exactly (controller files, checkpoints, provenance). */
#include <string>

namespace bioloco {

/** Shortest decimal text of `x` ("%.15g" … "%.17g") that parses back to exactly x. */
std::string formatDoubleExact(double x);

}  // namespace bioloco
