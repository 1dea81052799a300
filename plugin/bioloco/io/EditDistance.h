#pragma once
/** @file Levenshtein distance, for "did you mean" hints in input errors. */
#include <string>

namespace bioloco {

/** Number of single-character insertions, deletions and substitutions that turn `a` into `b`. */
std::size_t editDistance(const std::string& a, const std::string& b);

}  // namespace bioloco
