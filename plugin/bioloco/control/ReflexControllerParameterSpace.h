#pragma once
/** @file
 * Named access to every scalar of a reflex controller file: the ReflexControllerParameters plus the walker's
 * initial state, by dotted paper-style names that follow the YAML keys of a controller file
 * (models/controllers/gh2010_walk.yaml): "stance.G_SOL", "stance.p.SOL", "stance.trunk_pd.HAM.K_per_rad",
 * "stance.trunk_pd.HAM.target_deg", "swing.sp_pd.VAS.target_deg", "swing.d_SP", "balance.c_d_rad_per_m",
 * "delays_s.hip", "initial_state.pelvis_vx_mps", "initial_state.joints_deg.hip_r", ...
 *
 * Values are in the units the name states, i.e. the file's units: names ending in `_deg` are in degrees (the
 * struct holds radians), everything else as in the struct. Each name also carries the range the controller
 * loader accepts, so an optimizer can keep its samples loadable.
 *
 * writeControllerYaml() saves a complete controller file (format bioloco-controller/1) that
 * loadReflexControllerParameters() and loadGaitInitialState() read back to identical values (doubles written
 * with up to 17 significant digits; degree values chosen so that deg·π/180 reproduces the radians bit for bit),
 * with an optional free-form `provenance:` block.
 */
#include <string>
#include <utility>
#include <vector>

#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/core/NumberFormat.h"
#include "bioloco/control/GaitInitialState.h"

namespace bioloco {

/** Everything a controller file holds: the parameters and the initial state. */
struct ControllerSetup {
  ReflexControllerParameters parameters;
  GaitInitialState initial_state;
};
/** Loads both parts of a controller file (InputError on bad input). */
ControllerSetup loadControllerSetup(const std::string& controller_path);

/** One scalar of a ControllerSetup. */
struct ControllerParameterInfo {
  std::string name;   ///< dotted name, e.g. "stance.trunk_pd.HAM.target_deg"
  double min, max;    ///< range accepted by the controller loader (file units)
};

/** The named scalars of a ControllerSetup. The list of names is fixed except for
 *  "initial_state.joints_deg.COORD", which exist for the coordinates the setup's initial state lists. */
class ReflexControllerParameterSpace {
 public:
  /** All names of `setup`, in file order. */
  static std::vector<ControllerParameterInfo> parameters(const ControllerSetup& setup);
  /** True when `name` names a scalar of `setup`. */
  static bool has(const ControllerSetup& setup, const std::string& name);
  /** Info of one name; InputError "unknown controller parameter 'X'; did you mean: ..." (close matches, or the
   *  names with the same first component) when it does not exist. */
  static ControllerParameterInfo info(const ControllerSetup& setup, const std::string& name);
  /** Value in file units (degrees for `_deg` names). InputError for unknown names. */
  static double get(const ControllerSetup& setup, const std::string& name);
  /** Sets a value given in file units. InputError for unknown names; no range check (see info()). */
  static void set(ControllerSetup& setup, const std::string& name, double value);
};

/** A free-form provenance tree: a scalar (value, children empty) or a map (children). Scalars are written as
 *  given when they are plain numbers / words, otherwise double-quoted. */
struct ProvenanceEntry {
  std::string key;
  std::string value;
  std::vector<ProvenanceEntry> children;
};

/** The text of a complete controller file for `setup` (header comment `comment`, may be empty, one `#` line
 *  per line), with a `provenance:` block when `provenance` is non-empty. */
std::string writeControllerYaml(const ControllerSetup& setup, const std::vector<ProvenanceEntry>& provenance = {},
                                const std::string& comment = "");

}  // namespace bioloco
