#pragma once
/** @file The per-leg high-level control states of the paper's Figure 4. */

namespace bioloco {

/** Stance and swing follow (delayed) ground contact; swing initiation is a sub-state of stance entered when
 *  d̃ > d̃_SI or the other leg touches down; stance preparation is a sub-state of swing entered when d̃ < d̃_SP. */
enum class GaitPhase { Stance = 0, SwingInitiation = 1, Swing = 2, StancePreparation = 3 };

inline bool isStance(GaitPhase p) { return p == GaitPhase::Stance || p == GaitPhase::SwingInitiation; }
inline const char* toString(GaitPhase p) {
  switch (p) {
    case GaitPhase::Stance: return "stance";
    case GaitPhase::SwingInitiation: return "swing_initiation";
    case GaitPhase::Swing: return "swing";
    case GaitPhase::StancePreparation: return "stance_preparation";
  }
  return "?";
}

}  // namespace bioloco
