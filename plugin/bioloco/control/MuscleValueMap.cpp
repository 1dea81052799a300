#include "bioloco/control/MuscleValueMap.h"

#include "bioloco/io/NameList.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

const double* MuscleValueMap::find(const std::string& muscle) const {
  for (const Entry& e : entries_)
    if (e.muscle == muscle) return &e.value;
  return nullptr;
}

double* MuscleValueMap::find(const std::string& muscle) {
  for (Entry& e : entries_)
    if (e.muscle == muscle) return &e.value;
  return nullptr;
}

void MuscleValueMap::set(const std::string& muscle, double value, const std::string& where) {
  if (double* v = find(muscle)) {
    *v = value;
    return;
  }
  entries_.push_back({muscle, value, where});
}

double MuscleValueMap::require(const std::string& muscle, const std::string& why) const {
  if (const double* v = find(muscle)) return *v;
  const std::string listed = joinNames(entries_, [](const Entry& e) { return e.muscle; });
  throw InputError((location.empty() ? std::string("controller") : location) + ": key '" +
                   (key.empty() ? std::string("?") : key) + "': no value for muscle '" + muscle + "' (" + why +
                   "); listed: " + (listed.empty() ? "none" : listed));
}

bool MuscleValueMap::operator==(const MuscleValueMap& other) const {
  if (entries_.size() != other.entries_.size()) return false;
  for (const Entry& e : entries_) {
    const double* v = other.find(e.muscle);
    if (!v || !(*v == e.value)) return false;
  }
  return true;
}

}  // namespace bioloco
