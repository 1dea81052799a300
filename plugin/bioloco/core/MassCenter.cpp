#include "bioloco/core/MassCenter.h"

namespace bioloco {

MassCenter::MassCenter(const SimTK::SimbodyMatterSubsystem& matter) {
  for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
    const SimTK::MassProperties& mp = mb.getDefaultMassProperties();
    if (mp.getMass() <= 0) continue;
    bodies_.push_back({&mb, mp.getMass(), mp.getMassCenter()});
    total_mass_kg_ += mp.getMass();
  }
}

SimTK::Vec3 MassCenter::location(const SimTK::State& s) const {
  SimTK::Vec3 sum(0);
  for (const Body& b : bodies_) sum += b.mass_kg * b.body->findStationLocationInGround(s, b.com_station_m);
  return total_mass_kg_ > 0 ? sum / total_mass_kg_ : sum;
}

SimTK::Vec3 MassCenter::velocity(const SimTK::State& s) const {
  SimTK::Vec3 sum(0);
  for (const Body& b : bodies_) sum += b.mass_kg * b.body->findStationVelocityInGround(s, b.com_station_m);
  return total_mass_kg_ > 0 ? sum / total_mass_kg_ : sum;
}

}  // namespace bioloco
