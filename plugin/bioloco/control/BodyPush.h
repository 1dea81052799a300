#pragma once
/** @file
 * External pushes on a body (the paper's §6 push experiments: 100 N for 0.4 s on the torso while walking, 50 N
 * while running): a force of constant magnitude in a horizontal direction, applied at a body station during
 * scheduled intervals. A controller component (type `push` in composition and scenario files) that drives nothing
 * but the push itself; the force is a function of time only (no state).
 *
 * File entry:
 *   - type: push
 *     body: hat                      # the pushed body
 *     station_m: [0, 0.35, 0]        # point of application in the body frame (default: the body's COM)
 *     force_N: 100
 *     duration_s: 0.4
 *     pushes: [{start_s: 3.0, direction_deg: 0}, {start_s: 6.5, direction_deg: 180}]   # and/or:
 *     random: {seed: 1, first_s: 2, last_s: 10, interval_s: [2, 4], directions_deg: [0, 180]}
 * Directions are angles in the ground plane from +x (forward) towards +z (the walker's right): 0 pushes forward,
 * 180 backward, ±90 sideways (which a planar model cannot feel). `random` draws start times first_s + Σ U(interval)
 * up to last_s and a direction uniformly from the list, with a 64-bit Mersenne twister seeded by `seed`, so every
 * evaluation of an optimization sees the same pushes.
 */
#include <cstdint>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

/** One push: from start_s for the component's duration, in a ground-plane direction. */
struct Push {
  double start_s = 0;
  double direction_rad = 0;  ///< from +x towards +z
};

struct BodyPushParameters {
  std::string name = "push";
  std::string body;
  bool at_com = true;               ///< apply at the body's COM (no `station_m` given)
  SimTK::Vec3 station_m{0};
  double force_N = 0;
  double duration_s = 0;
  std::vector<Push> pushes;         ///< explicit and drawn pushes, sorted by start
  std::string where;                ///< "FILE:LINE:COL: key 'PATH'" of the body, for errors at wiring time
};

/** Parses a `type: push` entry (explicit pushes and the `random` schedule resolved here; InputError with
 *  file:line:column:key). */
BodyPushParameters parseBodyPushParameters(const YamlNode& entry);

class BodyPush : public ControllerComponent {
 public:
  /** Adds the push force element to `model`; InputError when the body is not in the model. */
  BodyPush(MusculoskeletalModel& model, const BodyPushParameters& parameters);
  BodyPush(const BodyPush&) = delete;
  BodyPush& operator=(const BodyPush&) = delete;

  const std::string& name() const override { return parameters_.name; }
  const char* type() const override { return "push"; }
  /** The push force (N, Ground) at time t: zero between pushes. */
  SimTK::Vec3 force(double t) const;
  const BodyPushParameters& parameters() const { return parameters_; }

 private:
  class Impl;
  BodyPushParameters parameters_;
};

}  // namespace bioloco
