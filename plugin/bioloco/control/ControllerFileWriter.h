#pragma once
/** @file
 * Writes a complete controller file (`format: bioloco-controller/1`) in the layout of the shipped
 * `models/controllers/gh2010_walk.yaml`, key by key from ReflexControllerParameterTable, so that
 * loadControllerSetup() reads it back to identical values: doubles are written with up to 17 significant digits
 * (the shortest text that round-trips) and degree values are chosen so that deg·π/180 reproduces the radians bit
 * for bit. An optional free-form `provenance:` block records where the values came from (the optimizer's run).
 */
#include <string>
#include <vector>

#include "bioloco/control/ControllerSetup.h"

namespace bioloco {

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
