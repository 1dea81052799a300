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
  double pelvis_vx_mps = 0;                 ///< forward velocity of every body (m/s)
  std::map<std::string, double> joints_deg; ///< inner angles of named coordinates (deg)
};
/** Reads the `initial_state` block of a controller file; unknown coordinates are checked against the model. */
GaitInitialState loadGaitInitialState(const std::string& controller_path);

}  // namespace bioloco
