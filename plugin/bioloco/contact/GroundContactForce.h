#pragma once
/** @file
 * GH2010's ground contact law (Geyer & Herr 2010) for all contact points of a model, as ONE Simbody
 * force element (one element per point would multiply the per-realization overhead, the Simbody 3.7 sources).
 *
 * Per point, with penetration d = ground_height − (y − radius) of its lowest point and its velocity v:
 *   vertical (d > 0, ẏ < v_gy,max):  F_y = k_gy·d·(1 − ẏ/v_gy,max), else 0;
 *   horizontal, stick (F_y > 0):     F_t = −k_gx·Δ·(1 + (Δ̂·v_t)/v_gx,max), Δ = p_t − anchor;
 *   horizontal, slide:               F_t = −v̂_t·μ_slide·F_y.
 * The tangential quantities are 2-vectors in the ground plane (x, z); in a planar model z stays 0 and the law
 * reduces to GH2010's 1-D form with sgn(Δx)·ẋ.
 * State machine (per point): airborne → stick at touchdown (anchor = touchdown position); stick → slide when
 * |F_t| > μ_stick·F_y; slide → stick when |v_t| < stick_velocity (new anchor); any → airborne when d ≤ 0.
 *
 * **Where the mode lives.** Mode and anchor of every point are one auto-update discrete variable of the State
 * (the Simbody 3.7 sources). Every realization evaluates the forces from (q, u) and the variable's value m₀, taking
 * the transitions at that state first (so a touchdown or a slip acts within the step, without events); the
 * resulting mode g(q, u, m₀) is the variable's update value, which Simbody swaps in only at the start of the
 * next step, i.e. from the accepted end-of-step state. Trial and rejected steps therefore leave no trace, the
 * State can be copied or rolled back, and the force is the same just before and after the swap (g is idempotent)
 * except when a stick spring overloads at |v_t| < stick_velocity, where GH2010's machine itself re-anchors on
 * the next sample. Nothing mutable is kept in C++ members.
 */
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/core/CustomForceHandle.h"

namespace bioloco {

/** Constants of the law, in SI units (from the model YAML; GH2010 values in models/gh2010_walker.yaml). */
struct GroundContactParameters {
  double vertical_stiffness_N_per_m = 0;     ///< k_gy per point (GH2010: BW/0.01 m)
  double vertical_max_velocity_mps = 0;      ///< v_gy,max (GH2010: 0.03 m/s)
  double horizontal_stiffness_N_per_m = 0;   ///< k_gx per point (GH2010: BW/0.1 m)
  double horizontal_max_velocity_mps = 0;    ///< v_gx,max (GH2010: 0.03 m/s)
  double stick_friction_coefficient = 0;     ///< μ_stick (GH2010: 0.9)
  double slide_friction_coefficient = 0;     ///< μ_slide (GH2010: 0.8)
  double stick_velocity_mps = 0;             ///< slide → stick below this tangential speed (GH2010: 0.01 m/s)
  double ground_height_m = 0;                ///< ground plane y (m); the ground normal is +y
};

/** One contact sphere on a body (radius 0 = a point, as in GH2010). */
struct GroundContactPoint {
  std::string name;
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station_m{0};   ///< sphere centre in the body frame (m)
  double radius_m = 0;
};

enum class ContactMode { Airborne = 0, Stick = 1, Slide = 2 };

/** What one point reports (valid from Stage::Velocity). Forces act on the body, expressed in Ground. */
struct GroundContactPointOutputs {
  ContactMode mode = ContactMode::Airborne;  ///< mode after this state's transitions
  bool in_contact = false;                   ///< penetration > 0 (GH2010's ground-contact sensor)
  double penetration_m = 0;                  ///< d ≥ 0
  double normal_force_N = 0;                 ///< F_y ≥ 0
  SimTK::Vec2 tangential_force_N{0};         ///< (F_x, F_z)
  SimTK::Vec2 anchor_m{0};                   ///< stick anchor (x, z) in Ground (meaningful in Stick)
  SimTK::Vec3 location_m{0};                 ///< lowest point of the sphere in Ground (m)
  /** Total force vector (N) in Ground. */
  SimTK::Vec3 force() const { return {tangential_force_N[0], normal_force_N, tangential_force_N[1]}; }
};

/** The discrete state: mode and anchor per point (the value of the auto-update variable). */
struct GroundContactState {
  std::vector<ContactMode> mode;
  std::vector<SimTK::Vec2> anchor_m;
};

class GroundContactForce : public CustomForceHandle {
 public:
  GroundContactForce(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                     const std::vector<GroundContactPoint>& points, const GroundContactParameters& parameters);

  int getNumPoints() const;
  const GroundContactPoint& getPoint(int i) const;
  /** Index of the point called `name`; throws std::out_of_range listing the known names. */
  int getPointIndex(const std::string& name) const;
  const GroundContactParameters& getParameters() const;

  /** Outputs of all points; requires Stage::Velocity; cached until q, u or the contact state change. */
  const std::vector<GroundContactPointOutputs>& getOutputs(const SimTK::State& s) const;
  const GroundContactPointOutputs& getOutputs(const SimTK::State& s, int point) const {
    return getOutputs(s)[point];
  }
  /** Sum of the contact forces (N, in Ground) of the points on `body` (e.g. a foot's GRF); Stage::Velocity. */
  SimTK::Vec3 getBodyForce(const SimTK::State& s, SimTK::MobilizedBodyIndex body) const;
  /** True if any point on `body` is in contact. */
  bool isBodyInContact(const SimTK::State& s, SimTK::MobilizedBodyIndex body) const;

  /** The mode/anchor variable as stored in the State (the value at the start of the current step). */
  const GroundContactState& getContactState(const SimTK::State& s) const;
  /** Overwrites it (e.g. to start a simulation in stick at given anchors); invalidates Stage::Velocity. */
  void setContactState(SimTK::State& s, const GroundContactState& value) const;
  /** Puts every point in the mode its current position implies: Stick anchored where it is if penetrating,
   *  else Airborne. Requires Stage::Position. */
  void resetContactState(SimTK::State& s) const;

  class Impl;

 private:
  const Impl& impl() const;
};

}  // namespace bioloco
