#include "CommandLine.h"

namespace bioloco::cli {

CommandLine::CommandLine(int argc, char** argv, int first, const std::set<std::string>& valueOptions,
                         const std::set<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      if (valueOptions.count(a)) {
        if (i + 1 >= argc) throw InputError("option " + a + " needs a value");
        values_[a] = argv[++i];
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else {
        std::string known;
        for (const auto& o : valueOptions) known += " " + o;
        for (const auto& o : flags) known += " " + o;
        throw InputError("unknown option " + a + "; options:" + known);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::string CommandLine::get(const std::string& o, const std::string& fallback) const {
  auto it = values_.find(o);
  return it == values_.end() ? fallback : it->second;
}

std::string CommandLine::require(const std::string& o) const {
  auto it = values_.find(o);
  if (it == values_.end()) throw InputError("missing required option " + o);
  return it->second;
}

double CommandLine::getDouble(const std::string& o, double fallback) const {
  auto it = values_.find(o);
  if (it == values_.end()) return fallback;
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(it->second, &used);
  } catch (...) {
    used = 0;
  }
  if (used != it->second.size() || used == 0) throw InputError("option " + o + ": not a number: " + it->second);
  return x;
}

int CommandLine::getInt(const std::string& o, int fallback) const {
  const double x = getDouble(o, fallback);
  if (x != static_cast<int>(x)) throw InputError("option " + o + ": not an integer");
  return static_cast<int>(x);
}

}  // namespace bioloco::cli
