#pragma once
/** @file
 * A ParaView time series of a GaitResult: `NAME.pvd` (a VTK Collection listing one dataset per frame with its
 * time) and `NAME_frames/frame_NNNNN.vtp` (XML PolyData, ASCII), written without VTK so that exports also work in
 * builds without it. Each frame holds, in the model's 3-D Ground coordinates as Simbody gives them (m; a planar
 * model has z = 0 throughout; no drawing aids):
 *   points: segment polyline points, then contact points, then MTU origin/insertion pairs;
 *   Verts: one per contact point; Lines: one polyline per body segment, then one 2-point line per MTU;
 *   PointData: `activation`, `force_N`, `fiber_length_norm` (0 on segment and contact points);
 *   CellData: `kind` (0 contact point, 1 segment, 2 MTU) and `activation`, `force_N` (MTU cells);
 *   FieldData: `TimeValue` (s).
 * Open NAME.pvd in ParaView; color by `activation` and press Play.
 */
#include <string>

#include "bioloco/export/GaitPoser.h"

namespace bioloco {

/** The .vtp text of one pose. */
std::string vtpOfPose(const BodyPose& pose);

/** Writes PATH (a .pvd file) and its frame folder (PATH without .pvd + "_frames/"), one frame per recorded row
 *  (every `stride`-th row), as a set: the frames are written to a staging folder (PATH_frames.tmp.PID) that then
 *  replaces the frame folder, and the .pvd comes last; on failure the staging folder (and, once the old set is
 *  gone, the new frames and .pvd) are removed, so a half-written set is never left. A NaN or infinite cell in
 *  the time series is an InputError naming its row and column, before anything is written. Returns the number
 *  of frames. */
int writeVtpSeries(const GaitResult& result, const std::string& pvd_path, int stride = 1);

}  // namespace bioloco
