#include "bioloco/control/ControllerSetup.h"

#include "bioloco/control/ReflexControllerParameterTable.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {
namespace {

using Kind = ControllerValueKind;

void applyDefaults(const ControllerKeyNode& node, ControllerSetup& s) {
  if (const ControllerParameterDeclaration* d = node.parameter) {
    if (d->required) return;
    if (d->number) d->number(s) = d->toStruct(d->default_value);
    if (d->flag) d->flag(s) = d->default_value != 0;
    return;
  }
  for (const auto& c : node.children) applyDefaults(c, s);
}

void loadLeaf(const YamlNode& map, const ControllerKeyNode& leaf, ControllerSetup& s) {
  const ControllerParameterDeclaration& d = *leaf.parameter;
  const std::string& k = leaf.name;
  const Range range = Range::closed(d.min, d.max);
  switch (d.kind) {
    case Kind::kNumber:
    case Kind::kAngle:
      d.number(s) = d.toStruct(d.required ? map.getDouble(k, range) : map.getDouble(k, d.default_value, range));
      return;
    case Kind::kMuscleValues: {
      const YamlNode n = map[k];
      if (!n.isMap()) throw n.error("expected a map from muscle-set names to numbers, e.g. {SOL: 0.01, TA: 0.01}");
      MuscleValueMap& m = d.muscles(s);
      m = MuscleValueMap();
      m.location = n.location();
      m.key = n.path();
      for (const std::string& muscle : n.keys()) m.set(muscle, n.getDouble(muscle, range), n[muscle].location());
      return;
    }
    case Kind::kCoordinateValues: {
      const YamlNode n = map[k];
      if (!n.isMap()) throw n.error("expected a map from coordinate names to numbers, e.g. {hip_r: 140}");
      auto& m = d.coordinates(s);
      m.clear();
      for (const std::string& name : n.keys()) m[name] = n.getDouble(name, range);
      return;
    }
    case Kind::kChoice:
      d.flag(s) = map.has(k) ? map.getChoice(k, {d.choices[0], d.choices[1]}) == d.choices[1] : d.default_value != 0;
      return;
    case Kind::kFlag:
      d.flag(s) = map.getBool(k, d.default_value != 0);
      return;
  }
}

void checkKeys(const YamlNode& n, const ControllerKeyNode& node, std::vector<std::string> required = {},
               std::vector<std::string> optional = {}) {
  for (const auto& c : node.children) (c.required ? required : optional).push_back(c.name);
  n.expectKeys(required, optional);
}

void loadChildren(const YamlNode& n, const ControllerKeyNode& node, ControllerSetup& s) {
  for (const auto& c : node.children) {
    if (c.parameter) {
      loadLeaf(n, c, s);
    } else if (n.has(c.name)) {
      checkKeys(n[c.name], c);
      loadChildren(n[c.name], c, s);
    } else {
      applyDefaults(c, s);  // an optional block that is absent
    }
  }
}

ControllerSetup parse(const YamlNode& root) {
  const std::vector<std::string>& meta = controllerFileMetadataKeys();  // format (required), name, source, provenance
  checkKeys(root, controllerFileKeyTree(), {meta[0]}, std::vector<std::string>(meta.begin() + 1, meta.end()));
  root.expectFormat("bioloco-controller/1");
  ControllerSetup s;
  s.parameters.name = root.getString("name", "");
  loadChildren(root, controllerFileKeyTree(), s);
  std::string key;
  const std::string delayProblem = neuralDelayProblem(s.parameters, &key);
  if (!delayProblem.empty()) {
    const std::string leaf = key.substr(key.find('.') + 1);
    throw root["delays_s"][leaf].error(delayProblem);
  }
  return s;
}

}  // namespace

GaitInitialState parseGaitInitialState(const YamlNode& root) {
  ControllerSetup s;
  if (!root.isMap() || !root.has("initial_state")) return s.initial_state;
  for (const auto& c : controllerFileKeyTree().children)
    if (c.name == "initial_state") {
      checkKeys(root["initial_state"], c);
      loadChildren(root["initial_state"], c, s);
    }
  return s.initial_state;
}

ControllerSetup loadControllerSetup(const std::string& path) { return parse(YamlNode::loadFile(path)); }
ControllerSetup parseControllerSetup(const YamlNode& root) { return parse(root); }
ControllerSetup parseControllerSetup(const std::string& text, const std::string& source) {
  return parse(YamlNode::loadString(text, source));
}

}  // namespace bioloco
