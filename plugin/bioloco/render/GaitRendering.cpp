#include "bioloco/render/GaitRendering.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkOggTheoraWriter.h>
#include <vtkSmartPointer.h>

#include "bioloco/export/GaitCycle.h"
#include "bioloco/io/InputError.h"
#include "bioloco/render/DisplayGuard.h"
#include "bioloco/render/PngImage.h"

namespace bioloco {

bool parseRenderView(const std::string& t, RenderView* out) {
  if (t == "side") *out = RenderView::Side;
  else if (t == "front") *out = RenderView::Front;
  else if (t == "both") *out = RenderView::Both;
  else return false;
  return true;
}

const char* renderViewName(RenderView v) {
  switch (v) {
    case RenderView::Side: return "side";
    case RenderView::Front: return "front";
    case RenderView::Both: return "both";
  }
  return "?";
}

namespace {

SceneOptions sceneOptions(const GaitResult& r, int w, int h, bool grf, bool trail) {
  SceneOptions s;
  s.width = w, s.height = h, s.grf_arrows = grf, s.com_trail = trail;
  const auto& g = r.model.gravity_mps2;
  const double gravity = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  s.body_weight_N = r.model.totalMass() * (gravity != 0 ? gravity : 9.81);
  s.ground_height_m = r.model.contact ? r.model.contact->ground_height_m : 0.0;
  // Grid over the walked range: the root body's x and z of the record (older records: pelvis_tx, else the COM),
  // with margins.
  auto first = [&](std::initializer_list<std::string> names) {
    for (const auto& n : names)
      if (r.findColumn(n) >= 0) return r.findColumn(n);
    return -1L;
  };
  const long px = first({columns::rootPosition(GroundAxis::X), columns::coordinate("pelvis_tx", false),
                         columns::comPosition(GroundAxis::X)});
  const long pz = first({columns::rootPosition(GroundAxis::Z), columns::comPosition(GroundAxis::Z)});
  double lo = 0, hi = 0, zlo = 0, zhi = 0;
  for (std::size_t i = 0; i < r.table.rows(); ++i) {
    if (px >= 0) lo = std::min(lo, r.table.at(i, px)), hi = std::max(hi, r.table.at(i, px));
    if (pz >= 0) zlo = std::min(zlo, r.table.at(i, pz)), zhi = std::max(zhi, r.table.at(i, pz));
  }
  s.grid_x_min_m = std::floor(lo) - 3, s.grid_x_max_m = std::ceil(hi) + 4;
  s.grid_z_min_m = std::min(s.grid_z_min_m, std::floor(zlo) - 1.5);
  s.grid_z_max_m = std::max(s.grid_z_max_m, std::ceil(zhi) + 1.5);
  return s;
}

/** Drives a scene over the time range, calling `sink` after each frame is drawn. */
RenderStats animate(const GaitResult& r, const RenderOptions& o, const std::function<void(GaitScene&, int)>& sink) {
  if (!(o.fps > 0) || o.fps > 1000) throw InputError("fps must be in (0, 1000]");
  if (o.width < 16 || o.height < 16) throw InputError("image size must be at least 16 x 16");
  const auto t_start = std::chrono::steady_clock::now();
  PoserOptions po;
  po.leg_separation_m = o.leg_separation_m;
  po.mtu_z_offset_m = 0.04;
  GaitPoser poser(r, po);
  const double t0 = o.start_s >= 0 ? std::max(o.start_s, r.startTime()) : r.startTime();
  const double t1 = o.end_s >= 0 ? std::min(o.end_s, r.endTime()) : r.endTime();
  if (!(t1 >= t0)) throw InputError("empty time range");
  const int n = int(std::floor((t1 - t0) * o.fps + 1e-9)) + 1;
  // Extent of the walk, for the fixed side camera.
  double x_min = 1e300, x_max = -1e300;
  std::vector<SimTK::Vec3> trail;
  for (std::size_t i = 0; i < r.table.rows(); ++i) {
    const double t = r.table.at(i, 0);
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    const BodyPose p = poser.poseOfRow(i);
    x_min = std::min(x_min, p.com[0]), x_max = std::max(x_max, p.com[0]);
  }
  if (x_min > x_max) x_min = x_max = 0;
  RenderWatchdog watchdog(o.watchdog_s, "rendering (first frame: opening the X display)");
  const RenderView view = o.camera == CameraMode::Front && o.view == RenderView::Side ? RenderView::Front : o.view;
  const CameraMode side_camera = o.camera == CameraMode::Front ? CameraMode::Follow : o.camera;
  SceneOptions so = sceneOptions(r, o.width, o.height, o.grf_arrows, o.com_trail);
  so.viewports = view == RenderView::Both ? 2 : 1;
  GaitScene scene(so);
  if (view == RenderView::Both) {
    scene.setViewTitle(0, "side (walker's right)");
    scene.setViewTitle(1, "front (walker's right on the left)");
  }
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k / o.fps;
    const BodyPose p = poser.poseAt(t);
    scene.clearPoses();
    scene.addPose(p);
    if (o.com_trail) {
      trail.push_back(p.com + SimTK::Vec3(0, 0, 0.0));
      scene.setComTrail(trail);
    }
    char label[64];
    std::snprintf(label, sizeof label, "t = %.2f s", t);
    scene.setLabel(label);
    if (view == RenderView::Front) scene.setCamera(CameraMode::Front, p.com, 0, 0);
    else scene.setCamera(side_camera, p.com, x_min, x_max);
    if (view == RenderView::Both) scene.setCamera(CameraMode::Front, p.com, 0, 0, 1);
    sink(scene, k);
    watchdog.pet();
  }
  RenderStats s;
  s.frames = n;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return s;
}

}  // namespace

RenderStats renderFrames(const GaitResult& r, const std::string& dir, const RenderOptions& o) {
  requireDisplay();
  std::filesystem::create_directories(dir);
  return animate(r, o, [&](GaitScene& scene, int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    scene.writePng((std::filesystem::path(dir) / name).string());
  });
}

RenderStats renderMovie(const GaitResult& r, const std::string& path, const RenderOptions& o) {
  requireDisplay();
  namespace fs = std::filesystem;
  const fs::path out(path);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  const fs::path tmp = out.parent_path() / ("." + out.filename().string() + ".partial.ogv");
  // Theora encodes frames in 16-pixel blocks: keep the size even (the writer pads the rest).
  RenderOptions even = o;
  even.width -= even.width % 2, even.height -= even.height % 2;
  auto writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
  writer->SetFileName(tmp.c_str());
  writer->SetRate(std::max(1, int(std::lround(o.fps))));
  writer->SetQuality(2);   // 0 low .. 2 high
  writer->SetSubsampling(0);
  bool started = false;
  RenderStats s;
  try {
    s = animate(r, even, [&](GaitScene& scene, int) {
      vtkImageData* img = scene.capture();
      writer->SetInputData(img);
      if (!started) writer->Start(), started = true;
      writer->Write();
      if (writer->GetError()) throw std::runtime_error("vtkOggTheoraWriter failed writing " + tmp.string());
    });
    if (started) writer->End();
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, out);
  return s;
}

PoseTimes renderFilmstrip(const GaitResult& r, const std::string& png, const FilmstripOptions& o) {
  requireDisplay();
  if (o.poses < 1) throw InputError("filmstrip needs at least one pose");
  const PoseTimes times = filmstripPoseTimes(r, o.leg, o.poses);
  PoserOptions po;
  po.leg_separation_m = 0.2;
  po.mtu_z_offset_m = 0.04;
  GaitPoser poser(r, po);
  std::vector<BodyPose> poses;
  for (double t : times.times_s) poses.push_back(poser.poseAt(t));
  RenderWatchdog watchdog(60, "rendering the filmstrip (opening the X display)");
  char what[160];
  if (times.gait_cycle)
    std::snprintf(what, sizeof what, "gait cycle %.2f-%.2f s (%d poses, every %.0f ms", times.start_s, times.end_s,
                  o.poses, (times.end_s - times.start_s) / o.poses * 1000);
  else
    std::snprintf(what, sizeof what, "no complete gait cycle: %d poses evenly spaced over %.2f-%.2f s (every %.0f ms",
                  o.poses, times.start_s, times.end_s,
                  o.poses > 1 ? (times.end_s - times.start_s) / (o.poses - 1) * 1000 : 0.0);
  const double s = o.spacing_m, span = (o.poses - 1) * s;
  auto strip = [&](bool front) {
    SceneOptions so = sceneOptions(r, o.width, o.height, true, false);
    so.time_label = true;
    if (front) {
      so.grid_x_min_m = -1.5, so.grid_x_max_m = 1.5;
      so.grid_z_min_m = -span - 1.5, so.grid_z_max_m = 1.5;
    } else {
      so.grid_x_min_m = -1.5, so.grid_x_max_m = s * o.poses + 1.0;
    }
    GaitScene scene(so);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const BodyPose& p = poses[k];
      scene.addPose(p, front ? SimTK::Vec3(-p.com[0], 0, -double(k) * s - p.com[2])
                             : SimTK::Vec3(double(k) * s - p.com[0], 0, 0));
    }
    char label[256];
    std::snprintf(label, sizeof label, "%s; %s)", what,
                  front ? "front view, walker's right on the left, right side light" : "side view, right side light, left dark");
    scene.setLabel(label);
    if (front) scene.setCamera(CameraMode::Front, SimTK::Vec3(0, 0, -0.5 * span), -span - 0.2, 0.2, 0, true);
    else scene.setCamera(CameraMode::Side, SimTK::Vec3(0), -0.2, span + 0.2, 0, true);
    RgbImage img;
    img.width = scene.width(), img.height = scene.height(), img.rgb = scene.captureRgb();
    watchdog.pet();
    return img;
  };
  if (o.view == RenderView::Both) writePng(png, stackVertically(strip(false), strip(true)));
  else writePng(png, strip(o.view == RenderView::Front));
  return times;
}

}  // namespace bioloco
