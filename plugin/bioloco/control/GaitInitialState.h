#pragma once
/** @file
 * The initial state of a gait simulation, as a controller file gives it (its `initial_state:` block): the forward
 * velocity of the whole body and the inner angles of named coordinates. It belongs to the controller file because
 * the paper optimizes it together with the controller (§5: 33 initial-state parameters of the 3D humanoid).
 */
#include <map>
#include <string>

namespace bioloco {

/** Initial state of a walker (the `initial_state` block of a controller file). */
struct GaitInitialState {
  double pelvis_vx_mps = 0;                 ///< forward velocity of every body: the root's, along +x (m/s)
  std::map<std::string, double> joints_deg; ///< inner angles of named coordinates (deg)
  /** Height of the lowest contact point above the ground at the start (m): −0.001 (default) starts the supporting
   *  foot 1 mm in the ground, so that it is sensed and loaded rather than grazing it; > 0 drops the model. */
  double contact_clearance_m = -0.001;
};
/** Reads the `initial_state` block of a controller file; unknown coordinates are checked against the model. */
GaitInitialState loadGaitInitialState(const std::string& controller_path);

}  // namespace bioloco
