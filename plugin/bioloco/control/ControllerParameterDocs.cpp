#include "bioloco/control/ControllerParameterDocs.h"

#include <cmath>
#include <sstream>

#include "bioloco/control/ReflexControllerParameterTable.h"
#include "bioloco/core/NumberFormat.h"

namespace bioloco {
namespace {

using Kind = ControllerValueKind;

std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
  return formatDoubleExact(x);
}

std::string range(const ControllerParameterDeclaration& d) {
  switch (d.kind) {
    case Kind::kChoice: return std::string("`") + d.choices[0] + "` \\| `" + d.choices[1] + "`";
    case Kind::kFlag: return "`true` \\| `false`";
    default: break;
  }
  const std::string r = "[" + number(d.min) + ", " + number(d.max) + (std::isinf(d.max) ? ")" : "]");
  if (d.kind == Kind::kMuscleValues) return "{muscle: " + r + "}";
  if (d.kind == Kind::kCoordinateValues) return "{coordinate: " + r + "}";
  return r;
}

std::string fallback(const ControllerParameterDeclaration& d, const ControllerFileSection& s) {
  if (d.required) return s.optional ? "required in the block" : "required";
  switch (d.kind) {
    case Kind::kChoice: return std::string("`") + d.choices[d.default_value != 0 ? 1 : 0] + "`";
    case Kind::kFlag: return d.default_value != 0 ? "`true`" : "`false`";
    default: return number(d.default_value);
  }
}

std::string cell(const std::string& s) { return s.empty() ? "–" : s; }

}  // namespace

std::string controllerParametersMarkdown() {
  std::ostringstream md;
  md << "# Controller file parameters (`bioloco-controller/1`)\n\n"
        "<!-- Generated from plugin/bioloco/control/ReflexControllerParameterTable.cpp by "
        "controllerParametersMarkdown(); do not edit. Regenerate:\n"
        "     BIOLOCO_DOCS_WRITE=1 ./build/tests/bioloco_tests --gtest_filter='ControllerParameterDocs.*' -->\n\n"
        "A controller file holds the parameters of the paper's muscle-reflex controller (Wang et al. 2012 §4.1–4.3, "
        "extending\nGeyer & Herr 2010, \"GH2010\") and the walker's initial state; "
        "`models/controllers/gh2010_walk.yaml` is the commented\nexample with GH2010's values. Each key below is "
        "declared once, in `plugin/bioloco/control/ReflexControllerParameterTable.cpp`:\nthe loader "
        "(`loadControllerSetup`), the writer (`writeControllerYaml`, which keeps this layout), the optimizer's\n"
        "parameter names (`ReflexControllerParameterSpace`: the dotted keys, in file units) and this page follow it.\n\n"
        "Besides these keys a file has `format: bioloco-controller/1` and may have `name`, `source` (free text) and "
        "a free-form\n`provenance:` map. Unknown or missing keys, wrong types and values out of range are "
        "`InputError`s naming\n`FILE:LINE:COLUMN: key 'KEY'`. Keys ending in `_deg` are degrees in the file and "
        "radians in code. Excitations,\nforces F̃ = F/F0 and lengths l̃ = l_CE/l_opt are dimensionless (unit "
        "`1`); d̃ is in leg lengths.\n\n"
        "The per-muscle maps (`stance.p`, `swing.q`, `stance.s`) are keyed by the MTU type names of the model's "
        "muscle set\n(`models/muscles/gh2010.yaml`: SOL, TA, GAS, VAS, HAM, GLU, HFL, RF). They are checked when the "
        "controller is wired\nto a model (`control/ReflexControllerWiring.h`): a name the muscle set lacks is an "
        "error at its place in the\nfile, `stance.p` and `swing.q` must give every MTU type the model's legs use, "
        "and `stance.s` VAS, RF, GLU and HFL.\nThe laws themselves are in `control/ReflexLaws.h`.\n";
  for (const ControllerFileSection& s : controllerFileSections()) {
    md << "\n## " << s.title << (s.key[0] ? std::string(": `") + s.key + "`" + (s.optional ? " (optional block)" : "") : "")
       << "\n\n| key | symbol | unit | range | default | source | meaning |\n|---|---|---|---|---|---|---|\n";
    for (const ControllerParameterDeclaration& d : controllerParameterTable()) {
      if (&controllerFileSectionOf(d) != &s) continue;
      md << "| `" << d.key << "` | " << cell(d.symbol) << " | " << cell(d.unit) << " | " << range(d) << " | "
         << fallback(d, s) << " | " << d.source << " | " << d.meaning << " |\n";
    }
  }
  return md.str();
}

}  // namespace bioloco
