#include "bioloco/export/SegmentShapes.h"

#include <algorithm>
#include <cmath>

#include "bioloco/core/Units.h"

namespace bioloco {

namespace {

SimTK::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

constexpr double kMinJointDistance_m = 0.01;   // a child joint closer than this to the proximal one is "at" it
constexpr double kEllipsoidMargin_m = 0.03;    // branching bodies: semi-axes beyond their joints

/** Radius r of a capsule of cylinder length L and volume V (π·r²·L + 4/3·π·r³ = V), clamped to [1 cm, L/4]. */
double capsuleRadius(double L, double V) {
  double lo = 0.01, hi = std::max(0.01, 0.25 * L);
  auto vol = [L](double r) { return kPi * r * r * L + 4.0 / 3.0 * kPi * r * r * r; };
  if (vol(lo) >= V) return lo;
  if (vol(hi) <= V) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (vol(mid) < V ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/** A rotation whose y axis is `u` (unit or not; a zero vector gives the identity). */
SimTK::Rotation alongY(const SimTK::Vec3& u) {
  if (u.norm() < 1e-12) return SimTK::Rotation();
  return SimTK::Rotation(SimTK::UnitVec3(u), SimTK::YAxis);
}

}  // namespace

double SegmentShape::volume_m3() const {
  const SimTK::Vec3& h = half_size_m;
  switch (kind) {
    case Kind::Capsule: return kPi * h[0] * h[0] * 2 * h[1] + 4.0 / 3.0 * kPi * h[0] * h[0] * h[0];
    case Kind::Ellipsoid: return 4.0 / 3.0 * kPi * h[0] * h[1] * h[2];
    case Kind::Box: return 8 * h[0] * h[1] * h[2];
  }
  return 0;
}

double SegmentShape::length_m() const {
  return kind == Kind::Capsule ? 2 * (half_size_m[1] + half_size_m[0]) : 2 * half_size_m[1];
}

const char* segmentShapeKindName(SegmentShape::Kind k) {
  switch (k) {
    case SegmentShape::Kind::Capsule: return "capsule";
    case SegmentShape::Kind::Ellipsoid: return "ellipsoid";
    case SegmentShape::Kind::Box: return "box";
  }
  return "?";
}

std::vector<SegmentShape> segmentShapes(const ModelDescription& d) {
  std::vector<SegmentShape> out;
  for (const auto& b : d.bodies) {
    const SimTK::Vec3 j0 = vec(b.child_frame.position_m);   // proximal joint (0 for a root without M offset)
    const double V = std::max(b.mass_kg, 1e-3) / kDrawingDensity_kg_per_m3;
    std::vector<SimTK::Vec3> distal;
    for (const auto& c : d.bodies)
      if (c.parent == b.name && (vec(c.parent_frame.position_m) - j0).norm() >= kMinJointDistance_m)
        distal.push_back(vec(c.parent_frame.position_m));
    bool has_contacts = false;
    SimTK::Vec3 lo = j0, hi = j0;
    auto grow = [&](const SimTK::Vec3& p, double r) {
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k] - r), hi[k] = std::max(hi[k], p[k] + r);
    };
    for (const auto& p : distal) grow(p, 0);
    for (const auto& cp : d.contact_points)
      if (cp.body == b.name) grow(vec(cp.position_m), cp.radius_m), has_contacts = true;

    SegmentShape s;
    if (has_contacts) {
      s.kind = SegmentShape::Kind::Box;
      SimTK::Vec3 h = 0.5 * (hi - lo);
      const double least = 0.25 * std::max({h[0], h[1], h[2]});
      for (int k = 0; k < 3; ++k) {
        if (h[k] >= least) continue;
        if (k == 1) hi[1] = lo[1] + 2 * least;   // upwards: the sole stays on the contact points
        else lo[k] -= least - h[k], hi[k] += least - h[k];
        h[k] = least;
      }
      s.frame = SimTK::Transform(SimTK::Rotation(), 0.5 * (lo + hi));
      s.half_size_m = h;
    } else if (distal.size() >= 2) {
      s.kind = SegmentShape::Kind::Ellipsoid;
      SimTK::Vec3 h = 0.5 * (hi - lo);
      int small = 0, large = 0;
      for (int k = 1; k < 3; ++k)
        if (h[k] > h[large]) large = k;
      h[large] += kEllipsoidMargin_m;
      for (int k = 1; k < 3; ++k)
        if (h[k] < h[small]) small = k;
      const int o1 = (small + 1) % 3, o2 = (small + 2) % 3;
      const double from_mass = V / (4.0 / 3.0 * kPi * h[o1] * h[o2]);
      h[small] = std::clamp(from_mass, h[small], std::max(h[small], std::min(h[o1], h[o2])));
      s.frame = SimTK::Transform(SimTK::Rotation(), 0.5 * (lo + hi));
      s.half_size_m = h;
    } else if (distal.size() == 1 || (b.parent == "ground" && (vec(b.com_m) - j0).norm() >= kMinJointDistance_m)) {
      // One distal joint; or a root without one (a planar model's HAT: its hips at its origin) up to twice its COM.
      const SimTK::Vec3 end = distal.size() == 1 ? distal[0] : j0 + 2.0 * (vec(b.com_m) - j0);
      s.kind = SegmentShape::Kind::Capsule;
      const SimTK::Vec3 axis = end - j0;
      const double L = axis.norm();
      const double r = capsuleRadius(L, V);
      s.frame = SimTK::Transform(alongY(axis), 0.5 * (j0 + end));
      s.half_size_m = SimTK::Vec3(r, 0.5 * L, r);
    } else {
      s.kind = SegmentShape::Kind::Ellipsoid;
      const SimTK::Vec3 com = vec(b.com_m), axis = com - j0;
      const double a = axis.norm();
      if (a < kMinJointDistance_m) {
        const double r = std::cbrt(3 * V / (4 * kPi));
        s.frame = SimTK::Transform(SimTK::Rotation(), com);
        s.half_size_m = SimTK::Vec3(r);
      } else {
        const double eq = std::min(a, std::sqrt(3 * V / (4 * kPi * a)));
        s.frame = SimTK::Transform(alongY(axis), com);
        s.half_size_m = SimTK::Vec3(eq, a, eq);
      }
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace bioloco
