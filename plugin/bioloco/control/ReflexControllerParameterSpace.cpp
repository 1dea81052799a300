#include "bioloco/control/ReflexControllerParameterSpace.h"

#include <algorithm>

#include "bioloco/io/NameList.h"
#include "bioloco/control/ReflexControllerParameterTable.h"
#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/EditDistance.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

using Kind = ControllerValueKind;
using Decl = ControllerParameterDeclaration;

/** A name resolved to its declaration and, for the per-name maps, the muscle or coordinate. */
struct Resolved {
  const Decl* decl = nullptr;
  std::string entry;
};

bool isNumeric(const Decl& d) { return d.kind == Kind::kNumber || d.kind == Kind::kAngle; }
bool isMap(const Decl& d) { return d.kind == Kind::kMuscleValues || d.kind == Kind::kCoordinateValues; }

bool mapHas(const Decl& d, const ControllerSetup& s, const std::string& entry) {
  auto& setup = const_cast<ControllerSetup&>(s);  // the accessors take a mutable setup; nothing is changed
  if (d.kind == Kind::kMuscleValues) return d.muscles(setup).find(entry) != nullptr;
  return d.coordinates(setup).count(entry) > 0;
}

Resolved resolve(const ControllerSetup& s, const std::string& name) {
  for (const Decl& d : controllerParameterTable()) {
    if (isNumeric(d) && name == d.key) return {&d, ""};
    const std::string prefix = std::string(d.key) + ".";
    if (isMap(d) && name.compare(0, prefix.size(), prefix) == 0 && mapHas(d, s, name.substr(prefix.size())))
      return {&d, name.substr(prefix.size())};
  }
  return {};
}

std::string lastComponent(const std::string& s) {
  const auto dot = s.rfind('.');
  return dot == std::string::npos ? s : s.substr(dot + 1);
}

[[noreturn]] void unknown(const ControllerSetup& setup, const std::string& name) {
  const auto all = ReflexControllerParameterSpace::parameters(setup);
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::size_t limit = std::max<std::size_t>(3, name.size() / 4);
  for (const auto& p : all) {
    // Close to the full name or to its last component (a paper name: "G_SOLL" for "stance.G_SOL").
    std::size_t d = std::min(editDistance(name, p.name), editDistance(name, lastComponent(p.name)));
    // The same last component (e.g. "G_SOL" for "stance.G_SOL") counts as close.
    if (lastComponent(p.name) == lastComponent(name) || lastComponent(p.name) == name) d = std::min<std::size_t>(d, 1);
    if (d <= limit) scored.push_back({d, p.name});
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string msg = "unknown controller parameter '" + name + "'";
  if (!scored.empty()) {
    msg += "; did you mean: ";
    for (std::size_t i = 0; i < scored.size() && i < 6; ++i) msg += (i ? ", " : "") + scored[i].second;
  } else {
    msg += "; names look like stance.G_SOL, stance.p.SOL, stance.trunk_pd.HAM.target_deg, swing.d_SP, "
           "balance.c_d_rad_per_m, initial_state.joints_deg.hip_r (" + std::to_string(all.size()) +
           " in all; docs/controller_parameters.md)";
  }
  throw InputError(msg);
}

Resolved resolveOrThrow(const ControllerSetup& s, const std::string& name) {
  const Resolved r = resolve(s, name);
  if (!r.decl) unknown(s, name);
  return r;
}

}  // namespace

std::vector<ControllerParameterInfo> ReflexControllerParameterSpace::parameters(const ControllerSetup& setup) {
  std::vector<ControllerParameterInfo> out;
  auto& s = const_cast<ControllerSetup&>(setup);  // read only
  for (const Decl& d : controllerParameterTable()) {
    if (isNumeric(d)) out.push_back({d.key, d.min, d.max});
    if (d.kind == Kind::kMuscleValues)
      for (const auto& e : d.muscles(s).entries()) out.push_back({std::string(d.key) + "." + e.muscle, d.min, d.max});
    if (d.kind == Kind::kCoordinateValues)
      for (const auto& [name, v] : d.coordinates(s)) out.push_back({std::string(d.key) + "." + name, d.min, d.max});
  }
  return out;
}

std::string ReflexControllerParameterSpace::resolveName(const ControllerSetup& setup, const std::string& name) {
  if (resolve(setup, name).decl) return name;
  std::vector<std::string> matches;
  for (const Decl& d : controllerParameterTable())  // the paper's symbol of a number (G_TA, "G_TA (swing)")
    if (isNumeric(d) && name == d.symbol) matches.push_back(d.key);
  if (matches.size() == 1) return matches.front();
  for (const auto& p : parameters(setup))
    if (p.name.size() > name.size() && p.name.compare(p.name.size() - name.size(), name.size(), name) == 0 &&
        p.name[p.name.size() - name.size() - 1] == '.')
      matches.push_back(p.name);
  if (matches.size() == 1) return matches.front();
  if (matches.empty()) unknown(setup, name);
  throw InputError("controller parameter '" + name + "' is ambiguous: " + joinNames(matches) + " (give the full name)");
}

bool ReflexControllerParameterSpace::has(const ControllerSetup& setup, const std::string& name) {
  return resolve(setup, name).decl != nullptr;
}

ControllerParameterInfo ReflexControllerParameterSpace::info(const ControllerSetup& setup, const std::string& name) {
  const Resolved r = resolveOrThrow(setup, name);
  return {name, r.decl->min, r.decl->max};
}

double ReflexControllerParameterSpace::get(const ControllerSetup& setup, const std::string& name) {
  const Resolved r = resolveOrThrow(setup, name);
  auto& s = const_cast<ControllerSetup&>(setup);  // read only
  switch (r.decl->kind) {
    case Kind::kMuscleValues: return *r.decl->muscles(s).find(r.entry);
    case Kind::kCoordinateValues: return r.decl->coordinates(s).at(r.entry);
    default: return r.decl->toFile(r.decl->number(s));
  }
}

void ReflexControllerParameterSpace::set(ControllerSetup& setup, const std::string& name, double value) {
  const Resolved r = resolveOrThrow(setup, name);
  switch (r.decl->kind) {
    case Kind::kMuscleValues: r.decl->muscles(setup).set(r.entry, value); return;
    case Kind::kCoordinateValues: r.decl->coordinates(setup)[r.entry] = value; return;
    default: r.decl->number(setup) = r.decl->toStruct(value); return;
  }
}

void ReflexControllerParameterSpace::setInRange(ControllerSetup& setup, const std::string& name, double value) {
  const ControllerParameterInfo i = info(setup, name);
  if (!(value >= i.min && value <= i.max))
    throw InputError("controller parameter '" + name + "': " + formatDoubleExact(value) + " is outside [" +
                     formatDoubleExact(i.min) + ", " + formatDoubleExact(i.max) + "]");
  set(setup, name, value);
}

}  // namespace bioloco
