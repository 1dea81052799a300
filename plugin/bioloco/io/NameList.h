#pragma once
/** @file Name lists for messages: "no MTU 'X'; known: HFL, GLU, …" (one spelling for every loader and look-up). */
#include <string>
#include <vector>

namespace bioloco {

/** The names of `items`, joined with ", ": `name(item)` gives one item's name (e.g. a body's `.name`). */
template <class Range, class Name>
std::string joinNames(const Range& items, Name name) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += name(item);
  }
  return out;
}

/** `names` joined with ", ". */
inline std::string joinNames(const std::vector<std::string>& names) {
  return joinNames(names, [](const std::string& s) -> const std::string& { return s; });
}

}  // namespace bioloco
