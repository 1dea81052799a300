#include "bioloco/render/CameraPlacement.h"

#include <algorithm>
#include <cmath>

#include "bioloco/core/Units.h"

namespace bioloco {

bool parseCameraMode(const std::string& t, CameraMode* out) {
  if (t == "side") *out = CameraMode::Side;
  else if (t == "follow") *out = CameraMode::Follow;
  else if (t == "front") *out = CameraMode::Front;
  else return false;
  return true;
}

const char* cameraModeName(CameraMode m) {
  switch (m) {
    case CameraMode::Side: return "side";
    case CameraMode::Follow: return "follow";
    case CameraMode::Front: return "front";
  }
  return "?";
}

CameraPlacement placeCamera(CameraMode mode, const SimTK::Vec3& f, double lo, double hi, double aspect, bool parallel) {
  CameraPlacement c;
  const double t = std::tan(c.view_angle_deg / 2 * kRadPerDeg);
  switch (mode) {
    case CameraMode::Side: {
      const double cx = 0.5 * (lo + hi), w = std::max(hi - lo + 1.2, 2.0);
      const double h = std::max(w / aspect, 2.0), d = h / (2 * t);
      c.focal_point = {cx, 0.8, f[2]};
      c.position = {cx, 1.0, f[2] + d};
      if (parallel) c.parallel_half_height_m = 0.5 * h;
      break;
    }
    case CameraMode::Follow: {
      const double d = std::max(3.5 / aspect, 2.1) / (2 * t);
      c.focal_point = {f[0], 0.85, f[2]};
      c.position = {f[0], 1.05, f[2] + d};
      break;
    }
    case CameraMode::Front: {
      if (hi - lo > 1.6) {   // a row of poses across the image (filmstrip)
        const double cz = 0.5 * (lo + hi), w = hi - lo + 1.2;
        const double h = std::max(w / aspect, 2.0), d = h / (2 * t);
        c.focal_point = {f[0], 0.8, cz};
        c.position = {f[0] + d, 1.0, cz};
        if (parallel) c.parallel_half_height_m = 0.5 * h;
      } else {
        const double d = 2.1 / (2 * t) + 0.2;
        c.focal_point = {f[0], 0.85, f[2]};
        c.position = {f[0] + d, 1.25, f[2]};
      }
      break;
    }
  }
  return c;
}

}  // namespace bioloco
