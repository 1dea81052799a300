#pragma once
/** @file
 * Unchecked access to typed values stored in a Simbody State (discrete variables and cache entries).
 * `SimTK::Value<T>::downcast` uses dynamic_cast, which profiling showed at ~17 % of a walker simulation's
 * instructions (callgrind, docs/benchmarks.md); every call site here owns the entry and knows its type, so a
 * static_cast is exact and free.
 */
#include <Simbody.h>

namespace bioloco {

template <class T>
const T& stateValue(const SimTK::AbstractValue& v) {
  return static_cast<const SimTK::Value<T>&>(v).get();
}
template <class T>
T& updStateValue(SimTK::AbstractValue& v) {
  return static_cast<SimTK::Value<T>&>(v).upd();
}

}  // namespace bioloco
