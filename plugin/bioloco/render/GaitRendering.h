#pragma once
/** @file
 * Renders a recorded gait (GaitResult) with a GaitScene: PNG frames, an Ogg/Theora movie (VTK's
 * vtkOggTheoraWriter, module IOOggTheora of Debian's VTK 9.1: no external encoder) or a filmstrip still
 * (poses of one gait cycle side by side). Frames are sampled at `fps` from the time series by linear
 * interpolation. Every output is written atomically (frames one by one, the movie to a temporary file renamed
 * at the end). Needs an X display (DisplayGuard.h); a watchdog ends the process if the display hangs.
 */
#include <string>

#include "bioloco/export/GaitCycle.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/render/GaitScene.h"

namespace bioloco {

/** Which views a picture shows: the sagittal (side) view, the frontal view (camera ahead of the walker looking
 *  back along −x: CameraPlacement.h), or both (movies and frames: side left, front right; filmstrips: the side
 *  strip above the front strip). */
enum class RenderView { Side, Front, Both };
bool parseRenderView(const std::string& text, RenderView* out);
const char* renderViewName(RenderView v);

struct RenderOptions {
  RenderView view = RenderView::Side;
  /** Camera of the side view: follow or side (fixed); `front` is the same as view = Front. */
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
  int poses = 8;              ///< poses over the cycle (or the run)
  int width = 1920, height = 480;   ///< of one strip (view Both: the image is twice as high)
  double spacing_m = 0.75;    ///< distance between neighbouring poses
  int leg = 0;                ///< cycle from this leg's touch-downs
  RenderView view = RenderView::Side;
};
/** One image: the poses of the last complete gait cycle side by side, or, when the run has no complete cycle (a
 *  standing run, a fall before the second step), poses evenly spaced over the whole run, said so in the image's
 *  label (filmstripPoseTimes, export/GaitCycle.h). Side strip: each pose shifted along x so that its COM is at
 *  k·spacing; front strip: shifted along −z (to the image's right) so that its COM is at x = 0, z = −k·spacing.
 *  Returns the times drawn. */
PoseTimes renderFilmstrip(const GaitResult& result, const std::string& png, const FilmstripOptions& options);

}  // namespace bioloco
