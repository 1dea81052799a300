#pragma once
/** @file
 * Base of bioloco's Simbody force elements (MTU, soft limit, ground contact, reflex controller): a
 * SimTK::Force::Custom handle that remembers its implementation. Force::Custom::getImplementation() costs a
 * dynamic_cast per call in Debian's Simbody build, and these handles are read at every realization
 * (docs/benchmarks.md, cost breakdown); the pointer is owned by the force subsystem, so copies of the handle
 * share it.
 */
#include <Simbody.h>

namespace bioloco {

class CustomForceHandle : public SimTK::Force::Custom {
 protected:
  /** Adopts `implementation` into `forces`, as Force::Custom does. */
  CustomForceHandle(SimTK::GeneralForceSubsystem& forces, SimTK::Force::Custom::Implementation* implementation)
      : SimTK::Force::Custom(forces, implementation), implementation_(implementation) {}
  /** The implementation as its concrete type (a static_cast, no look-up). */
  template <class ImplT>
  const ImplT& implementationAs() const {
    return static_cast<const ImplT&>(*implementation_);
  }
  /** The same, writable: for handles that build their element before the topology is realized (e.g. adding MTUs
   *  to a MusculotendonForceSet). */
  template <class ImplT>
  ImplT& updImplementationAs() {
    return static_cast<ImplT&>(*implementation_);
  }

 private:
  SimTK::Force::Custom::Implementation* implementation_;
};

/** A CustomForceHandle for an implementation that needs no handle methods of its own (the component that adds it
 *  keeps what it needs): adopting the implementation into the subsystem is all it does. */
class AnonymousForceHandle : public CustomForceHandle {
 public:
  AnonymousForceHandle(SimTK::GeneralForceSubsystem& forces, SimTK::Force::Custom::Implementation* implementation)
      : CustomForceHandle(forces, implementation) {}
};

}  // namespace bioloco
