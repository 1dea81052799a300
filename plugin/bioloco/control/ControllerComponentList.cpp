#include "bioloco/control/ControllerComponentList.h"

#include "bioloco/io/NameList.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

ControllerComponentList ControllerComponentList::parse(const YamlNode& list, const std::string& base_dir) {
  ControllerComponentList out;
  visitControllerComponentEntries(list, base_dir, [&](const YamlNode& entry, const std::string& dir) {
    Entry e;
    e.original = parseControllerComponent(entry, dir);  // the entry is checked as it stands
    e.name = entry.has("name") ? entry.getString("name") : entry.getString("type");
    for (const Entry& other : out.entries_)
      if (other.name == e.name)
        throw entry.error("two components named '" + e.name + "' (" + other.source + "); give each a distinct 'name:'");
    e.yaml = entry.dump();
    e.source = entry.location();
    e.base_dir = dir;
    out.entries_.push_back(std::move(e));
  });
  return out;
}

std::vector<std::string> ControllerComponentList::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

ControllerComponentList::Entry& ControllerComponentList::entry(const std::string& component) {
  return const_cast<Entry&>(static_cast<const ControllerComponentList&>(*this).entry(component));
}

const ControllerComponentList::Entry& ControllerComponentList::entry(const std::string& component) const {
  for (const Entry& e : entries_)
    if (e.name == component) return e;
  const std::string known = joinNames(entries_, [](const Entry& e) { return e.name; });
  throw InputError("no controller component named '" + component + "'; the components are: " +
                   (known.empty() ? "(none)" : known));
}

double ControllerComponentList::get(const std::string& component, const std::string& path) const {
  const Entry& e = entry(component);
  const YamlNode n = YamlNode::loadString(e.yaml, e.source).atPath(path);
  if (!n.isScalar()) throw InputError(e.source + ": component '" + component + "': '" + path + "' is not a number");
  return n.asDouble();
}

void ControllerComponentList::set(const std::string& component, const std::string& path, double value) {
  Entry& e = entry(component);
  YamlNode n = YamlNode::loadString(e.yaml, e.source);
  n.setScalarAtPath(path, value);
  e.yaml = n.dump();
  e.modified = true;
}

std::vector<ControllerComponentFactory> ControllerComponentList::factories() const {
  std::vector<ControllerComponentFactory> out;
  for (const Entry& e : entries_)
    out.push_back(e.modified ? parseControllerComponent(
                                   YamlNode::loadString(e.yaml, e.source + " (component '" + e.name +
                                                                    "' with values set by name)"),
                                   e.base_dir)
                             : e.original);
  return out;
}

std::string ControllerComponentList::toYaml() const {
  std::string out;
  for (const Entry& e : entries_) {
    // Each entry as a list item: the first line after "- ", the others indented by two.
    std::string item = e.yaml;
    std::string indented = "  - ";
    for (std::size_t i = 0; i < item.size(); ++i) {
      indented += item[i];
      if (item[i] == '\n' && i + 1 < item.size()) indented += "    ";
    }
    out += indented + (indented.back() == '\n' ? "" : "\n");
  }
  return out;
}

}  // namespace bioloco
