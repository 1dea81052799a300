#pragma once
/** @file
 * The gait's heading frame (SIMBICON's "character frame", Yin et al. 2007; Wang et al. 2012 §4.4 measure d and v of
 * the balance law, and the global targets of the out-of-plane servos, in it): ground's up axis y, and the forward
 * axis f = the heading body's x axis projected on the ground plane (x–z), normalized; lateral ℓ = f × y (for
 * f = ground x, ℓ = ground +z, the model's right). Without a heading body (a planar walker) f is ground x exactly,
 * so every projection equals the ground x or z component bit for bit.
 */
#include <cmath>

#include <Simbody.h>

namespace bioloco {

class HeadingFrame {
 public:
  HeadingFrame() = default;  ///< ground x
  explicit HeadingFrame(SimTK::MobilizedBodyIndex body) : body_(body) {}

  bool turnsWithBody() const { return body_.isValid(); }

  /** The unit forward axis f in ground (Stage::Position). Falls back to ground x when the body's x axis is
   *  vertical (|projection| < 1e-9). */
  SimTK::Vec3 forward(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    if (!body_.isValid()) return SimTK::Vec3(1, 0, 0);
    const SimTK::Vec3 x = matter.getMobilizedBody(body_).getBodyRotation(s).x();
    const double n = std::sqrt(x[0] * x[0] + x[2] * x[2]);
    return n < 1e-9 ? SimTK::Vec3(1, 0, 0) : SimTK::Vec3(x[0] / n, 0, x[2] / n);
  }

  /** Ground-to-heading rotation R_GH (columns f, y, ℓ); Stage::Position. */
  SimTK::Rotation rotation(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s) const {
    const SimTK::Vec3 f = forward(matter, s);
    SimTK::Mat33 m;
    m(0, 0) = f[0]; m(0, 1) = 0; m(0, 2) = -f[2];
    m(1, 0) = 0;    m(1, 1) = 1; m(1, 2) = 0;
    m(2, 0) = f[2]; m(2, 1) = 0; m(2, 2) = f[0];
    return SimTK::Rotation(m, true);
  }

  /** Components of a ground vector v along f (forward), y (up) and ℓ (lateral, f × y). */
  static SimTK::Vec3 express(const SimTK::Vec3& f, const SimTK::Vec3& v) {
    return SimTK::Vec3(f[0] * v[0] + f[2] * v[2], v[1], f[0] * v[2] - f[2] * v[0]);
  }

 private:
  SimTK::MobilizedBodyIndex body_;
};

}  // namespace bioloco
