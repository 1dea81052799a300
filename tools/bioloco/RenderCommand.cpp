// bioloco render RESULT_DIR --out gait.ogv|frames/ [--view side|front|both] [--camera side|follow] [--fps 30]
//                [--filmstrip FILE.png]
#include <cstdio>
#include <string>

#include "CommandLine.h"
#include "bioloco/simulation/GaitResult.h"
#ifdef BIOLOCO_WITH_VTK
#include "bioloco/render/GaitRendering.h"
#endif

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco render RESULT_DIR [--out gait.ogv|FRAMES_DIR/] [--filmstrip FILE.png] [options]\n"
    "\n"
    "Renders a result folder of `bioloco simulate` (timeseries.csv, summary.yaml) with VTK, offscreen.\n"
    "  --out PATH            a .ogv path: Ogg/Theora movie (VTK's vtkOggTheoraWriter); otherwise a folder of\n"
    "                        PNG frames frame_00000.png ...\n"
    "  --view VIEW           side (default: the sagittal view from the walker's right) | front (the frontal view:\n"
    "                        ahead of the walker looking back, its right on the image's left) | both (movie and\n"
    "                        frames: side left, front right; filmstrip: the side strip above the front strip)\n"
    "  --camera MODE         side view's camera: follow (default: moving with the COM) | side (fixed, whole walk);\n"
    "                        front = --view front\n"
    "  --fps F               frames per simulated second (default 30)\n"
    "  --size WxH            image size (default 1280x720)\n"
    "  --start S, --end S    time range (default: the whole record)\n"
    "  --filmstrip FILE.png  also (or only) write one image of the poses of the last gait cycle side by side\n"
    "                        (a run without two touch-downs of the right leg: poses evenly spaced over the run)\n"
    "  --poses N             poses in the filmstrip (default 8)\n"
    "  --model PATH          model file (default: summary.yaml's model:)\n"
    "  --no-grf, --no-trail  hide ground reaction force arrows / the COM trail\n"
    "Needs an X display: on a headless machine run `xvfb-run -a bioloco render ...`.\n";

void parseSize(const std::string& s, int* w, int* h) {
  if (std::sscanf(s.c_str(), "%dx%d", w, h) != 2 || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
    throw InputError("--size: expected WxH with 16..8192, got '" + s + "'");
}
}  // namespace

int runRender(int argc, char** argv) {
  CommandLine cl(argc, argv, 1,
                 {"--out", "--view", "--camera", "--fps", "--size", "--start", "--end", "--filmstrip", "--poses", "--model"},
                 {"--help", "--no-grf", "--no-trail"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cl.positional().size() != 1) throw InputError("expected one result folder\n" + std::string(kHelp));
  if (!cl.has("--out") && !cl.has("--filmstrip")) throw InputError("give --out and/or --filmstrip\n" + std::string(kHelp));
#ifndef BIOLOCO_WITH_VTK
  throw InputError("this bioloco was built without VTK: rendering is unavailable (exports still work)");
#else
  RenderOptions o;
  const std::string camera = cl.get("--camera", "follow");
  if (!parseCameraMode(camera, &o.camera)) throw InputError("--camera: expected side, follow or front, got '" + camera + "'");
  const std::string view = cl.get("--view", o.camera == CameraMode::Front ? "front" : "side");
  if (!parseRenderView(view, &o.view)) throw InputError("--view: expected side, front or both, got '" + view + "'");
  o.fps = cl.getDouble("--fps", 30);
  if (!(o.fps > 0) || o.fps > 1000) throw InputError("--fps must be in (0, 1000]");
  if (cl.has("--size")) parseSize(cl.get("--size", ""), &o.width, &o.height);
  o.start_s = cl.getDouble("--start", -1);
  o.end_s = cl.getDouble("--end", -1);
  o.grf_arrows = !cl.has("--no-grf");
  o.com_trail = !cl.has("--no-trail");
  const GaitResult result = loadGaitResult(cl.positional()[0], cl.get("--model", ""));
  if (cl.has("--filmstrip")) {
    FilmstripOptions f;
    f.poses = cl.getInt("--poses", f.poses);
    if (f.poses < 1 || f.poses > 64) throw InputError("--poses must be in 1..64");
    f.width = std::max(480, 240 * f.poses);
    f.view = o.view;
    const PoseTimes t = renderFilmstrip(result, cl.get("--filmstrip", ""), f);
    if (t.gait_cycle)
      std::fprintf(stderr, "[render] filmstrip %s (%s): gait cycle %.3f-%.3f s, %d poses\n",
                   cl.get("--filmstrip", "").c_str(), renderViewName(f.view), t.start_s, t.end_s, f.poses);
    else
      std::fprintf(stderr,
                   "[render] filmstrip %s (%s): note: no complete gait cycle (fewer than two touch-downs of leg %s), "
                   "%d poses evenly spaced over the run %.3f-%.3f s\n",
                   cl.get("--filmstrip", "").c_str(), renderViewName(f.view),
                   result.model.legs.empty() ? "?" : result.model.legs[0].suffix.c_str(), f.poses, t.start_s, t.end_s);
  }
  if (cl.has("--out")) {
    const std::string out = cl.get("--out", "");
    const bool movie = out.size() > 4 && out.compare(out.size() - 4, 4, ".ogv") == 0;
    const RenderStats s = movie ? renderMovie(result, out, o) : renderFrames(result, out, o);
    std::fprintf(stderr, "[render] %s: %d frames %dx%d at %.0f fps, view %s, camera %s, %.1f s wall (%.1f ms/frame)\n",
                 out.c_str(), s.frames, o.width, o.height, o.fps, renderViewName(o.view), cameraModeName(o.camera), s.wall_s,
                 s.frames ? 1000 * s.wall_s / s.frames : 0.0);
  }
  return 0;
#endif
}

}  // namespace bioloco::cli
