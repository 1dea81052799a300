#include "bioloco/control/ControllerFileWriter.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "bioloco/control/ReflexControllerParameterTable.h"
#include "bioloco/core/NumberFormat.h"
#include "bioloco/core/Units.h"

namespace bioloco {
namespace {

using Kind = ControllerValueKind;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Degrees whose product with kRadPerDeg is exactly `rad` (the loader computes deg·kRadPerDeg), shortest text first.
std::string formatDegrees(double rad) {
  const double q = rad / kRadPerDeg;
  double c = q;
  for (int k = 0; k < 8; ++k, c = std::nextafter(c, kInf)) {
    const std::string t = formatDoubleExact(c);
    if (std::strtod(t.c_str(), nullptr) * kRadPerDeg == rad) return t;
  }
  c = q;
  for (int k = 0; k < 8; ++k, c = std::nextafter(c, -kInf)) {
    const std::string t = formatDoubleExact(c);
    if (std::strtod(t.c_str(), nullptr) * kRadPerDeg == rad) return t;
  }
  return formatDoubleExact(q);
}

std::string f(double x) { return formatDoubleExact(x); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string scalar(const std::string& v) {
  if (!v.empty()) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (end && *end == '\0' && v.find_first_of("infINFnaNAN") == std::string::npos) return v;
  }
  return quoted(v);
}

void writeProvenance(std::ostringstream& y, const std::vector<ProvenanceEntry>& entries, int indent) {
  for (const auto& e : entries) {
    y << std::string(indent, ' ') << e.key << ":";
    if (e.children.empty()) {
      y << " " << scalar(e.value) << "\n";
    } else {
      y << "\n";
      writeProvenance(y, e.children, indent + 2);
    }
  }
}

/** The file text of one value. */
std::string value(const ControllerParameterDeclaration& d, const ControllerSetup& setup) {
  auto& s = const_cast<ControllerSetup&>(setup);  // the accessors take a mutable setup; nothing is changed
  switch (d.kind) {
    case Kind::kNumber: return f(d.number(s));
    case Kind::kAngle: return formatDegrees(d.number(s));
    case Kind::kMuscleValues: {
      std::string out = "{";
      for (const auto& e : d.muscles(s).entries()) out += (out.size() > 1 ? ", " : "") + e.muscle + ": " + f(e.value);
      return out + "}";
    }
    case Kind::kCoordinateValues: {
      std::string out = "{";
      for (const auto& [name, v] : d.coordinates(s)) out += (out.size() > 1 ? ", " : "") + name + ": " + f(v);
      return out + "}";
    }
    case Kind::kChoice: return d.choices[d.flag(s) ? 1 : 0];
    case Kind::kFlag: return d.flag(s) ? "true" : "false";
  }
  return "";
}

// Maps three levels down (e.g. stance.trunk_pd.HAM, a PD law) are written on one line, as flow maps.
constexpr int kFlowDepth = 3;

void writeNode(std::ostringstream& y, const ControllerKeyNode& node, const ControllerSetup& s, int depth) {
  const std::string indent(2 * (depth - 1), ' ');
  if (node.parameter) {
    const ControllerParameterDeclaration& d = *node.parameter;
    if (d.omit_when_default && d.number && d.number(const_cast<ControllerSetup&>(s)) == d.toStruct(d.default_value))
      return;  // (the accessor only reads here)
    y << indent << node.name << ": " << value(d, s) << "\n";
  } else if (depth >= kFlowDepth) {
    y << indent << node.name << ": {";
    for (std::size_t i = 0; i < node.children.size(); ++i)
      y << (i ? ", " : "") << node.children[i].name << ": " << value(*node.children[i].parameter, s);
    y << "}\n";
  } else {
    y << indent << node.name << ":\n";
    for (const auto& c : node.children) writeNode(y, c, s, depth + 1);
  }
}

}  // namespace

std::string writeControllerYaml(const ControllerSetup& setup, const std::vector<ProvenanceEntry>& provenance,
                                const std::string& comment) {
  std::ostringstream y;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) y << "# " << line << "\n";
  }
  y << "format: bioloco-controller/1\n";
  y << "name: " << quoted(setup.parameters.name) << "\n";
  if (!provenance.empty()) {
    y << "provenance:\n";
    writeProvenance(y, provenance, 2);
  }
  const ControllerFileSection* section = nullptr;
  for (const auto& top : controllerFileKeyTree().children) {
    const ControllerFileSection* here = nullptr;
    for (const auto& sec : controllerFileSections())
      if ((top.parameter ? std::string() : top.name) == sec.key) here = &sec;
    if (here != section && here && here->blank_line_before) y << "\n";
    section = here;
    writeNode(y, top, setup, 1);
  }
  return y.str();
}

}  // namespace bioloco
