#pragma once
/** @file
 * OpenSim storage files of a GaitResult (the format OpenSim 4's STOFileAdapter and TimeSeriesTable read:
 * a header of `key=value` lines ended by `endheader`, then a tab-separated column-label line and rows).
 *
 * `.mot` (coordinates): `time` and, per model coordinate, its `clinical_name` (OpenSim gait-model name) with the
 * raw mobilizer q: q = (φ − offset)/sign from the coordinate's map φ = offset + sign·q, in degrees for rotational
 * coordinates (`inDegrees=yes`) and metres for translations. For models/gh2010_walker.yaml this is
 *   pelvis_tilt = −trunk_pitch, hip_flexion = 180 − φ_hip, knee_angle = −(180 − φ_knee) (negative in flexion),
 *   ankle_angle = 90 − φ_ankle (dorsiflexion positive), pelvis_tx/ty unchanged (m).
 * A coordinate without a clinical_name keeps its bioloco name. A free (or ball) root has no rotation coordinate:
 * its recorded quaternion (root_qw ... root_qz) is written as `pelvis_tilt`, `pelvis_list`, `pelvis_rotation`
 * (OpenSim's ground_pelvis joint: body-fixed rotations about z, x, y, degrees), placed before the root's first
 * coordinate (pelvis_tx), as in OpenSim's models. For models/humanoid3d.yaml that is all 30 joint DOFs and the 6
 * pelvis DOFs under Hamner et al. 2010's names (its neck_* columns have no counterpart there).
 *
 * `.sto` (muscle states, `inDegrees=no`): `time` and per MTU `/forceset/NAME/activation`,
 * `/forceset/NAME/fiber_length` (m, lCE/lopt × lopt), `/forceset/NAME/normalized_fiber_length` and
 * `/forceset/NAME/tendon_force` (N), the OpenSim 4 state/output path style.
 *
 * `grf` (ground reactions, an OpenSim ExternalLoads data file, `inDegrees=no`): `time` and per leg (suffix
 * without its underscore, e.g. `r`) `r_ground_force_vx/vy/vz` (N, from grf_r_x_N, grf_r_y_N and grf_r_z_N; 0
 * when a column is absent), `r_ground_force_px/py/pz` (m, the application point: the mean of the foot's
 * contact points on the ground, GaitPoser, in the model's 3-D Ground coordinates) and `r_ground_torque_x/y/z`
 * (0: the contact model applies point forces). In an ExternalForce: force_identifier `r_ground_force_v`,
 * point_identifier `r_ground_force_p`, torque_identifier `r_ground_torque_`, both expressed in ground.
 */
#include <string>

#include "bioloco/simulation/GaitResult.h"

namespace bioloco {

/** OpenSim column names and values of the .mot and .sto tables (also used by tests). */
struct OpenSimTable {
  std::string name;
  bool in_degrees = false;
  std::vector<std::string> columns;   ///< "time" first
  std::vector<std::vector<double>> rows;
  /** The storage-file text. */
  std::string toString() const;
};

OpenSimTable openSimCoordinates(const GaitResult& result);
OpenSimTable openSimMuscleStates(const GaitResult& result);
OpenSimTable openSimGroundReactions(const GaitResult& result);
/** Parses a storage file written by toString() (or OpenSim); throws InputError on malformed text. */
OpenSimTable parseOpenSimStorage(const std::string& text, const std::string& source_name);

/** Writes `result`'s coordinates, muscle states or ground reactions (`format`: "mot" | "sto" | "grf") atomically
 *  to `path`. A NaN or infinite cell in the time series is an InputError naming its row and column (nothing is
 *  written). */
void writeOpenSimFile(const GaitResult& result, const std::string& format, const std::string& path);

}  // namespace bioloco
