#include "bioloco/io/EditDistance.h"

#include <algorithm>
#include <vector>

namespace bioloco {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closestName(const std::string& key, const std::vector<std::string>& candidates, std::size_t max_distance) {
  std::string best;
  std::size_t bestDistance = max_distance;  // suggest only close matches
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(key, c);
    if (d < bestDistance) bestDistance = d, best = c;
  }
  return best;
}

std::string didYouMean(const std::string& key, const std::vector<std::string>& candidates) {
  const std::string best = closestName(key, candidates);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace bioloco
