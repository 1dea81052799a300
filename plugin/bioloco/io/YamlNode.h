#pragma once
/** @file
 * A checked view of a YAML node that knows its file, line, column and key path, so every error names them.
 * Wraps yaml-cpp (kept out of public headers through a pimpl). Line and column numbers are 1-based.
 *
 * Typical use (see io/MuscleSetLoader.cpp):
 * @code
 *   YamlNode root = YamlNode::loadFile("models/muscles/gh2010.yaml");
 *   root.expectKeys({"curves", "muscles"}, {"metabolics"});   // required, optional
 *   double w = root["curves"].getDouble("fl_width", Range::positive());
 * @endcode
 */
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bioloco/io/InputError.h"

namespace bioloco {

/** Accepted interval of a numeric value. */
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false}; }
  bool contains(double x) const { return (min_exclusive ? x > min : x >= min) && x <= max; }
  std::string describe() const;
};

class YamlNode {
 public:
  /** Parses a file; a syntax error becomes an InputError naming file, line and column. */
  static YamlNode loadFile(const std::string& path);
  /** Parses text (`source_name` stands in for the file name in messages). */
  static YamlNode loadString(const std::string& text, const std::string& source_name);

  YamlNode(const YamlNode&);
  YamlNode& operator=(const YamlNode&);
  ~YamlNode();

  bool isMap() const;
  bool isSequence() const;
  bool isScalar() const;
  bool has(const std::string& key) const;
  /** Child by key; throws if missing. */
  YamlNode operator[](const std::string& key) const;
  /** Sequence element. */
  YamlNode operator[](std::size_t index) const;
  std::size_t size() const;
  /** Keys of a map, in file order. */
  std::vector<std::string> keys() const;

  /** Throws on missing required keys and on keys in neither list (with a "did you mean" hint). */
  void expectKeys(std::initializer_list<std::string> required, std::initializer_list<std::string> optional = {}) const;
  void expectKeys(const std::vector<std::string>& required, const std::vector<std::string>& optional) const;

  /** Throws unless this map's `format` key equals `expected` (e.g. "bioloco-model/1"). */
  void expectFormat(const std::string& expected) const;

  /** Scalar conversions of this node; NaN, inf and out-of-range values are errors. */
  double asDouble(Range range = Range::any()) const;
  int asInt(Range range = Range::any()) const;
  bool asBool() const;
  std::string asString() const;
  std::vector<double> asDoubleVector(std::size_t expected_size = 0, Range range = Range::any()) const;

  /** Convenience: required child conversions. */
  double getDouble(const std::string& key, Range range = Range::any()) const;
  int getInt(const std::string& key, Range range = Range::any()) const;
  bool getBool(const std::string& key) const;
  std::string getString(const std::string& key) const;
  /** A string that must be one of `allowed`. */
  std::string getChoice(const std::string& key, const std::vector<std::string>& allowed) const;
  /** Optional child conversions. */
  double getDouble(const std::string& key, double fallback, Range range) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;

  /** The node at a dotted parameter path below this one, e.g. "servos.hip_adduction_r.stance.kp_Nm_per_rad": each
   *  segment is a map key or, in a list, selects the element whose `coordinate:` or `name:` equals it (else a
   *  0-based index). The names of controller components' parameter tables are such paths. InputError naming the
   *  path when it does not exist. */
  YamlNode atPath(const std::string& dotted_path) const;
  /** Replaces the scalar at `dotted_path` (as atPath()) with `value`, written with 17 significant digits (it reads back exactly); this
   *  changes the YAML tree this node belongs to (use it on a tree of your own, e.g. one parsed from dump()). */
  void setScalarAtPath(const std::string& dotted_path, double value);
  /** This node as YAML text, which loadString() reads back to an equal tree. */
  std::string dump() const;

  /** "FILE:LINE:COLUMN" of this node. */
  std::string location() const;
  /** Key path from the document root, e.g. "muscles.SOL.joints[0].r_m". */
  const std::string& path() const;
  const std::string& file() const;
  /** An InputError "FILE:LINE:COL: key 'PATH': message" for this node. */
  InputError error(const std::string& message) const;

 private:
  struct Impl;
  explicit YamlNode(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioloco
