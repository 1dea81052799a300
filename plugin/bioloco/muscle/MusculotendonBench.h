#pragma once
/** @file
 * A one-MTU test bench (the in-silico equivalent of a muscle lever system): the MTU pulls a slider of given
 * mass along x, with l_MTU = l_0 + x. The slider can be locked (isometric), or released against a constant
 * external load (isotonic quick release). Used by `bioloco mtu-experiment` and the tests.
 */
#include <memory>

#include <Simbody.h>

#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/ExcitationSource.h"
#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {

class MusculotendonBench {
 public:
  /** `initial_mtu_length_m` is l_0, the MTU length at slider x = 0. A viscous damper of
   *  `slider_damping_Ns_per_m` acts on the slider (quick release uses it to damp the tendon–mass mode). */
  MusculotendonBench(const MusculotendonParameters& muscle, const MuscleCurveParameters& curves,
                     const MetabolicEnergyModelOptions& metabolics, double initial_mtu_length_m,
                     double slider_mass_kg = 0.1, double slider_damping_Ns_per_m = 0.0);

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const MusculotendonForce& mtu() const { return *mtu_; }
  const SimTK::MobilizedBody::Slider& slider() const { return slider_; }
  TimeFunctionExcitation& excitation() { return excitation_; }
  /** Sets the external load on the slider (N, positive lengthens the MTU). Instance-stage change. */
  void setExternalLoad(SimTK::State& s, double load_N) const;
  /** A default state at x = 0, slider locked, a = u_min, l̃ = 1, realized to Model. */
  SimTK::State initialState();

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Slider slider_;
  TimeFunctionExcitation excitation_;
  MetabolicEnergyModel metabolics_;
  std::unique_ptr<MusculotendonForce> mtu_;
  std::unique_ptr<SimTK::Force::MobilityConstantForce> load_;
  std::unique_ptr<SimTK::Force::MobilityLinearDamper> damper_;
};

}  // namespace bioloco
