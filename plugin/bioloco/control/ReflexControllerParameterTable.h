#pragma once
/** @file
 * The one declaration of every key of a controller file (`format: bioloco-controller/1`): its dotted key, the
 * paper's symbol, unit, accepted range, default (optional keys), source (Wang et al. 2012 section, GH2010
 * origin) and the ControllerSetup member it fills. The loader (ControllerSetup.h), the writer
 * (ControllerFileWriter.h), the optimizer's parameter space (ReflexControllerParameterSpace.h) and the generated
 * docs/controller_parameters.md (ControllerParameterDocs.h) are all derived from it, so a range or a key exists
 * once. Table order is file order.
 */
#include <map>
#include <string>
#include <vector>

#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

/** What a controller-file key holds and how it maps onto a ControllerSetup. */
enum class ControllerValueKind {
  kNumber,            ///< a number, the same in file and struct
  kAngle,             ///< degrees in the file (the key ends in `_deg`), radians in the struct: rad = deg·kRadPerDeg
  kMuscleValues,      ///< a map muscle-set name → number (MuscleValueMap), checked against the model when wired
  kCoordinateValues,  ///< a map coordinate name → number (initial_state.joints_deg), checked by the simulation
  kChoice,            ///< one of two words; the struct's bool is true for the second
  kFlag,              ///< true | false
};

/** One key of a controller file. */
struct ControllerParameterDeclaration {
  const char* key = "";       ///< dotted key in the file, e.g. "stance.G_SOL"; also the parameter-space name
  const char* symbol = "";    ///< the paper's symbol, e.g. "G_SOL"
  const char* unit = "";      ///< unit of the value in the file ("1" = dimensionless)
  ControllerValueKind kind = ControllerValueKind::kNumber;
  double min = 0, max = 0;    ///< accepted range in file units (maps: of each value); numbers and maps only
  bool required = true;       ///< required in its block (an optional block may still be absent as a whole)
  double default_value = 0;   ///< file units, for an optional key (kChoice: 0 first, 1 second; kFlag: 0/1)
  /** An optional number the writer leaves out while it has its default (keys added after files were shipped, so
   *  that those files still round-trip to the same text). */
  bool omit_when_default = false;
  const char* choices[2] = {"", ""};  ///< kChoice: the two words
  const char* source = "";    ///< Wang et al. 2012 section / equation and the Geyer & Herr 2010 origin
  const char* meaning = "";
  /** The member it fills, one per kind group (the others are null). */
  double& (*number)(ControllerSetup&) = nullptr;                           ///< kNumber, kAngle (radians)
  MuscleValueMap& (*muscles)(ControllerSetup&) = nullptr;                  ///< kMuscleValues
  std::map<std::string, double>& (*coordinates)(ControllerSetup&) = nullptr;  ///< kCoordinateValues
  bool& (*flag)(ControllerSetup&) = nullptr;                               ///< kChoice, kFlag

  /** The struct value of a file value (kAngle: deg → rad), and back. */
  double toStruct(double file_value) const;
  double toFile(double struct_value) const;
};

/** A top-level block of a controller file ("" holds the top-level numbers such as sample_rate_Hz). */
struct ControllerFileSection {
  const char* key = "";
  const char* title = "";          ///< heading in docs/controller_parameters.md
  bool optional = false;           ///< the whole block may be absent
  bool blank_line_before = false;  ///< file layout (the writer)
};

/** The declarations, in file order. */
const std::vector<ControllerParameterDeclaration>& controllerParameterTable();
/** The top-level blocks, in file order; every declaration's first key component names one ("" for none). */
const std::vector<ControllerFileSection>& controllerFileSections();
/** The block of a declaration (by its first key component). */
const ControllerFileSection& controllerFileSectionOf(const ControllerParameterDeclaration& d);
/** Keys a controller file may hold besides the table's: `format` (required), `name`, `source`, `provenance`. */
const std::vector<std::string>& controllerFileMetadataKeys();

/** The table as the file's tree of keys: maps (children in file order) and leaves (one declaration each). */
struct ControllerKeyNode {
  std::string name;   ///< last key component ("" for the root)
  std::string path;   ///< dotted key
  const ControllerParameterDeclaration* parameter = nullptr;  ///< leaves only
  std::vector<ControllerKeyNode> children;                    ///< maps only
  bool required = false;  ///< whether its parent map must hold it
};
const ControllerKeyNode& controllerFileKeyTree();

}  // namespace bioloco
