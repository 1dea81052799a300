#pragma once
/** @file The per-leg state of the reflex controller's phase machine (Wang et al. 2012 §4, Figure 4). */
#include "bioloco/control/GaitPhase.h"

namespace bioloco {

/** One leg's phase-machine state; part of the controller's discrete state in the Simbody State. */
struct ReflexLegState {
  GaitPhase phase = GaitPhase::Swing;
  double phase_start_time_s = 0;   ///< when the current stance or swing began (s)
  double theta_lto_rad = 0;        ///< Θ_lto: the trunk lean Θ held at the start of swing (lift-off), rad (§4.3)
};

}  // namespace bioloco
