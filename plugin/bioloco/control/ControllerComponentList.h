#pragma once
/** @file
 * A `components:` list kept as its file entries (includes expanded), so that their parameters can be changed by
 * name before the components are made: the optimizer frees component parameters this way (scenario names
 * `components.<component>.<parameter>`, docs/optimizer.md), as the paper optimizes the §4.4 PD gains, targets and
 * balance gains, α_arm and θ_de next to the reflex parameters (Wang et al. 2012 §5).
 *
 * A parameter is named by its component's `name:` (the type when it has none) and its path in the entry, which is
 * the name its parameter table gives it (ControllerComponent::parameterTable(); YamlNode::atPath()), e.g.
 * `out_of_plane` + `servos.hip_adduction_r.swing_balance.c_d_rad_per_m`, or `arms` + `alpha_arm`. Values are in
 * the file's units (degrees for `_deg` keys).
 *
 * A list is a value: copies are independent (each entry is kept as YAML text), so threads can each set and make
 * their own.
 */
#include <string>
#include <vector>

#include "bioloco/control/ControllerComposition.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {

class ControllerComponentList {
 public:
  ControllerComponentList() = default;
  /** Reads a `components:` list (`include` entries expanded); InputError with file:line:column:key. */
  static ControllerComponentList parse(const YamlNode& list, const std::string& base_dir);

  int size() const { return static_cast<int>(entries_.size()); }
  bool empty() const { return entries_.empty(); }
  /** The components' names, in order. */
  std::vector<std::string> names() const;
  /** The value of a parameter (file units); InputError when the component or the path does not exist or is not
   *  a number. */
  double get(const std::string& component, const std::string& path) const;
  /** Sets a parameter (file units); same errors. Its range is checked when the components are made. */
  void set(const std::string& component, const std::string& path, double value);
  /** The recipes of the components as they now are (InputError for a value out of its range). */
  std::vector<ControllerComponentFactory> factories() const;
  /** The entries as a YAML list (a `components:` block, includes expanded), for result files. */
  std::string toYaml() const;

 private:
  struct Entry {
    std::string name;      ///< `name:`, else the type
    std::string yaml;      ///< the entry, as YAML text
    std::string source;    ///< "FILE:LINE:COL" of the original entry, for messages
    std::string base_dir;  ///< for relative paths inside the entry
    /** The recipe parsed from the original entry (its errors name the file's lines), used while nothing is set. */
    ControllerComponentFactory original;
    bool modified = false;
  };
  const Entry& entry(const std::string& component) const;
  Entry& entry(const std::string& component);
  std::vector<Entry> entries_;
};

}  // namespace bioloco
