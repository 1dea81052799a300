#pragma once
/** @file
 * Numbers keyed by the MTU type names of a model's muscle set, e.g. a controller file's stance pre-stimulations
 * `stance.p: {SOL: 0.01, TA: 0.01, ...}` (Wang et al. 2012 §4.2 p_m, §4.3 q_m, s_m). A controller file is read
 * without its model, so the names are checked when the controller is wired to a model
 * (ReflexControllerWiring.h); each entry therefore remembers where it was read ("FILE:LINE:COLUMN"), so that
 * an unknown name is still reported at its place in the file.
 */
#include <string>
#include <vector>

namespace bioloco {

class MuscleValueMap {
 public:
  struct Entry {
    std::string muscle;    ///< muscle-set name, e.g. "SOL"
    double value = 0;      ///< in the unit of the map's key (excitations: dimensionless)
    std::string location;  ///< "FILE:LINE:COLUMN" of the value in its file; empty when set in code
  };

  /** Entries in file order (then in the order set() added them). */
  const std::vector<Entry>& entries() const { return entries_; }
  bool empty() const { return entries_.empty(); }
  /** The value for `muscle`, or nullptr. */
  const double* find(const std::string& muscle) const;
  double* find(const std::string& muscle);
  /** Sets the value for `muscle`, appending an entry (with `location`) when it is new. */
  void set(const std::string& muscle, double value, const std::string& location = "");
  /** The value for `muscle`; InputError "LOCATION: key 'KEY': no value for muscle 'X' (`why`)" if absent. */
  double require(const std::string& muscle, const std::string& why) const;

  /** Where the map itself was read ("FILE:LINE:COLUMN") and its dotted key ("stance.p"); empty when built in
   *  code. Errors about a muscle the map lacks point here. */
  std::string location, key;

  /** Same muscles with the same values (order and locations aside). */
  bool operator==(const MuscleValueMap& other) const;
  bool operator!=(const MuscleValueMap& other) const { return !(*this == other); }

 private:
  std::vector<Entry> entries_;
};

}  // namespace bioloco
