#pragma once
/** @file
 * The input through which a controller drives muscles (the paper's Figure 2: controller → u → MTU).
 */
#include <memory>
#include <vector>

#include <Simbody.h>

namespace bioloco {

/** Supplies neural excitations u (dimensionless) by channel. Implementations must be pure functions of the
 *  State valid at Stage::Velocity (they may read q, u, z, time and discrete variables, and cache results),
 *  because MTUs read them while Simbody realizes Stage::Dynamics. The MTU clamps u to [u_min, 1]. */
class ExcitationSource {
 public:
  virtual ~ExcitationSource() = default;
  virtual double getExcitation(const SimTK::State& state, int channel) const = 0;
};

/** Excitations given as functions of time, one SimTK::Function per channel (owned). Used by the MTU
 *  experiments (twitch, force–length, quick release) and tests. A channel without a function gives 0. */
class TimeFunctionExcitation : public ExcitationSource {
 public:
  /** Takes ownership of `f` (a 1-argument function of time in s). */
  void setFunction(int channel, SimTK::Function* f);
  double getExcitation(const SimTK::State& state, int channel) const override;

 private:
  std::vector<std::unique_ptr<SimTK::Function>> owned_;
};

}  // namespace bioloco
