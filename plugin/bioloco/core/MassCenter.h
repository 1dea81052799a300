#pragma once
/** @file
 * Whole-body centre of mass location (m) and velocity (m/s) in Ground, from the bodies' default mass properties.
 * Equal to SimbodyMatterSubsystem::calcSystemMassCenterLocationInGround / ...VelocityInGround for models whose
 * mass properties are not changed in the State (all bioloco models), at about half the cost: the masses and
 * mass-centre stations are collected once instead of looked up in the State per body and per call (the reflex
 * controller needs both at every realization; docs/benchmarks.md).
 */
#include <vector>

#include <Simbody.h>

namespace bioloco {

class MassCenter {
 public:
  MassCenter() = default;
  /** Collects the default mass properties of every body but Ground (call after all bodies are added). */
  explicit MassCenter(const SimTK::SimbodyMatterSubsystem& matter);

  double totalMass_kg() const { return total_mass_kg_; }
  /** COM location in Ground (m); requires Stage::Position. */
  SimTK::Vec3 location(const SimTK::State& s) const;
  /** COM velocity in Ground (m/s); requires Stage::Velocity. */
  SimTK::Vec3 velocity(const SimTK::State& s) const;

 private:
  struct Body {
    const SimTK::MobilizedBody* body;
    double mass_kg;
    SimTK::Vec3 com_station_m;
  };
  std::vector<Body> bodies_;
  double total_mass_kg_ = 0;
};

}  // namespace bioloco
