#include "bioloco/simulation/NonFiniteState.h"

#include <cmath>
#include <cstdio>

namespace bioloco {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/** The first non-finite entry of (a, b, c) with the names of `names`, counting all of them. */
std::optional<NonFiniteEntry> firstOf(const StateEntryNames& names, const SimTK::Vector& a, const SimTK::Vector& b,
                                      const SimTK::Vector& c, const char* suffix) {
  std::optional<NonFiniteEntry> first;
  int count = 0;
  const SimTK::Vector* vectors[3] = {&a, &b, &c};
  const char* labels[3] = {"q", "u", "z"};
  for (int v = 0; v < 3; ++v)
    for (int i = 0; i < vectors[v]->size(); ++i) {
      const double x = (*vectors[v])[i];
      if (std::isfinite(x)) continue;
      ++count;
      if (first) {
        if (first->others.size() < 3) first->others.push_back(v == 0 ? names.q(i) : v == 1 ? names.u(i) : names.z(i));
        continue;
      }
      first = NonFiniteEntry();
      first->vector = std::string(labels[v]) + suffix;
      first->index = i;
      first->value = x;
      first->element = v == 0 ? names.q(i) : v == 1 ? names.u(i) : names.z(i);
    }
  if (first) {
    first->count = count;
    first->size = a.size() + b.size() + c.size();
  }
  return first;
}

}  // namespace

std::string NonFiniteEntry::describe() const {
  if (vector == "t") return "the time (t = " + number(value) + ")";
  return element + " (" + details() + ")";
}

std::string NonFiniteEntry::details() const {
  const bool derivative = vector.size() > 1;
  std::string also;
  for (const auto& o : others) also += (also.empty() ? "; also " : ", ") + o;
  if (count > 1 + static_cast<int>(others.size())) also += ", ...";
  return vector + "[" + std::to_string(index) + "] = " + number(value) + "; " + std::to_string(count) + " of " +
         std::to_string(size) + (derivative ? " state derivatives" : " state entries") + " non-finite" + also;
}

bool isFiniteState(const SimTK::State& s) {
  if (!std::isfinite(s.getTime())) return false;
  const SimTK::Vector& y = s.getY();
  for (int i = 0; i < s.getNY(); ++i)
    if (!std::isfinite(y[i])) return false;
  return true;
}

std::optional<NonFiniteEntry> findFirstNonFiniteState(const StateEntryNames& names, const SimTK::State& s) {
  if (!std::isfinite(s.getTime())) {
    NonFiniteEntry e;
    e.vector = "t";
    e.value = s.getTime();
    e.count = 1;
    return e;
  }
  return firstOf(names, s.getQ(), s.getU(), s.getZ(), "");
}

std::optional<NonFiniteEntry> findFirstNonFiniteDerivative(const StateEntryNames& names, const SimTK::State& s) {
  return firstOf(names, s.getQDot(), s.getUDot(), s.getZDot(), "dot");
}

}  // namespace bioloco
