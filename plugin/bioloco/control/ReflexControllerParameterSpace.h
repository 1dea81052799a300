#pragma once
/** @file
 * Named access to every number of a controller file: the ReflexControllerParameters plus the walker's initial
 * state, by the dotted keys of ReflexControllerParameterTable (the YAML keys of a controller file,
 * docs/controller_parameters.md): "stance.G_SOL", "stance.p.SOL", "stance.trunk_pd.HAM.K_per_rad",
 * "stance.trunk_pd.HAM.target_deg", "swing.sp_pd.VAS.target_deg", "swing.d_SP", "balance.c_d_rad_per_m",
 * "delays_s.hip", "initial_state.pelvis_vx_mps", "initial_state.joints_deg.hip_r", ...
 *
 * Values are in the units the name states, i.e. the file's units: names ending in `_deg` are in degrees (the
 * struct holds radians), everything else as in the struct. Each name also carries the range the controller
 * loader accepts (the table's), so an optimizer can keep its samples loadable. Per-muscle names
 * ("stance.p.MUSCLE", "swing.q.MUSCLE", "stance.s.MUSCLE") exist for the muscles the setup's maps list, and
 * "initial_state.joints_deg.COORD" for the coordinates its initial state lists.
 *
 * The controller writer, writeControllerYaml(), is in ControllerFileWriter.h (included here).
 */
#include <string>
#include <vector>

#include "bioloco/control/ControllerFileWriter.h"
#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

/** One number of a ControllerSetup. */
struct ControllerParameterInfo {
  std::string name;   ///< dotted name, e.g. "stance.trunk_pd.HAM.target_deg"
  double min, max;    ///< range accepted by the controller loader (file units)
};

/** The named numbers of a ControllerSetup. */
class ReflexControllerParameterSpace {
 public:
  /** All names of `setup`, in file order. */
  static std::vector<ControllerParameterInfo> parameters(const ControllerSetup& setup);
  /** The full name of `name`: itself when it is one, else the number whose paper symbol it is (the table's
   *  `symbol`: "G_SOL" → "stance.G_SOL", "G_TA" → "stance.G_TA", "G_TA (swing)" → "swing.G_TA"), else the one
   *  name that ends in "." + `name` ("p.SOL" → "stance.p.SOL", "hip_r" → "initial_state.joints_deg.hip_r").
   *  InputError as info() when none does, and listing them when several do (e.g. "HAM.K_per_rad"). */
  static std::string resolveName(const ControllerSetup& setup, const std::string& name);
  /** True when `name` names a number of `setup`. */
  static bool has(const ControllerSetup& setup, const std::string& name);
  /** Info of one name; InputError "unknown controller parameter 'X'; did you mean: ..." (close matches, or the
   *  names with the same first component) when it does not exist. */
  static ControllerParameterInfo info(const ControllerSetup& setup, const std::string& name);
  /** Value in file units (degrees for `_deg` names). InputError for unknown names. */
  static double get(const ControllerSetup& setup, const std::string& name);
  /** Sets a value given in file units. InputError for unknown names; no range check (see info()). */
  static void set(ControllerSetup& setup, const std::string& name, double value);
  /** Same, refusing a value outside info()'s range (the loader's) or not finite: InputError "controller
   *  parameter 'NAME': VALUE is outside [MIN, MAX]". */
  static void setInRange(ControllerSetup& setup, const std::string& name, double value);
};

}  // namespace bioloco
