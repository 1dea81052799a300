#pragma once
/** @file Levenshtein distance, for "did you mean" hints in input errors. */
#include <string>
#include <vector>

namespace bioloco {

/** Number of single-character insertions, deletions and substitutions that turn `a` into `b`. */
std::size_t editDistance(const std::string& a, const std::string& b);

/** The candidate closest to `key` when fewer than `max_distance` edits away (the first of equals), else "". */
std::string closestName(const std::string& key, const std::vector<std::string>& candidates,
                        std::size_t max_distance = 3);
/** " (did you mean 'NAME'?)" for closestName(key, candidates), or "" when none is close. */
std::string didYouMean(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace bioloco
