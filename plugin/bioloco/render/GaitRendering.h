#pragma once
/** @file
 * Renders a recorded gait (GaitResult) with a GaitScene: PNG frames, an Ogg/Theora movie (VTK's
 * vtkOggTheoraWriter, module IOOggTheora of Debian's VTK 9.1: no external encoder) or a filmstrip still
 * (poses of one gait cycle side by side). Frames are sampled at `fps` from the time series by linear
 * interpolation. Every output is written atomically (frames one by one, the movie to a temporary file renamed
 * at the end). Needs an X display (DisplayGuard.h); a watchdog ends the process if the display hangs.
 */
#include <string>

#include "bioloco/simulation/GaitResult.h"
#include "bioloco/render/GaitScene.h"

namespace bioloco {

struct RenderOptions {
  CameraMode camera = CameraMode::Follow;
  double fps = 30;
  int width = 1280, height = 720;
  double start_s = -1, end_s = -1;   ///< time range (< 0: the record's)
  bool grf_arrows = true, com_trail = true;
  double leg_separation_m = 0.2;     ///< drawing aid for a planar model: legs at z = ±0.1 m (PoserOptions)
  double watchdog_s = 60;            ///< no frame in this long: the X server is taken as hung
};

struct RenderStats {
  int frames = 0;
  double wall_s = 0;
};

/** Writes DIR/frame_00000.png ... */
RenderStats renderFrames(const GaitResult& result, const std::string& dir, const RenderOptions& options);
/** Writes an Ogg/Theora movie (.ogv). */
RenderStats renderMovie(const GaitResult& result, const std::string& path, const RenderOptions& options);

struct FilmstripOptions {
  int poses = 8;              ///< poses over the cycle
  int width = 1920, height = 480;
  double spacing_m = 0.75;    ///< distance between neighbouring poses
  int leg = 0;                ///< cycle from this leg's touch-downs
};
/** One image: the poses of the last complete gait cycle (export/GaitCycle.h) side by side, each shifted so its
 *  COM is at k·spacing. Returns the cycle [start, end) drawn. */
std::pair<double, double> renderFilmstrip(const GaitResult& result, const std::string& png,
                                          const FilmstripOptions& options);

}  // namespace bioloco
