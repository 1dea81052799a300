#pragma once
/** @file
 * Means of quantities sampled every record/check interval of a gait simulation, for the optimizer's task and
 * effort terms (optimization/GaitObjective.h, paper §5.1): upper-body orientation Θ and Θ², the head point's
 * squared acceleration, Σ τ² of the sagittal muscle torques (hip, knee, ankle of each leg), Σ a² of the MTUs and
 * Σ τ² of the controllers' joint-servo torques (the paper's J_R); for a model with a `gait: heading_body`, the
 * squared heading of that body and the largest lateral COM excursion.
 */
#include <vector>

#include <Simbody.h>

#include "bioloco/control/ControllerComposition.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/simulation/LegMuscleTorques.h"
#include "bioloco/simulation/SimulationSummary.h"

namespace bioloco {

class GaitStatistics {
 public:
  /** The head point is the model's `gait:` block's head station on its trunk body (GH2010 HAT: 0.70 m above the
   *  hip); a model without a gait block samples no head acceleration. */
  GaitStatistics(const MusculoskeletalModel& model, const ControllerComposition& controllers,
                 const SimTK::State& initial);
  /** Adds one sample; realizes `state` to Acceleration. */
  void sample(const SimTK::State& state);
  /** Writes the means into `summary` (unchanged when nothing was sampled). */
  void writeTo(SimulationSummary* summary) const;

 private:
  const MusculoskeletalModel& model_;
  const ControllerComposition& controllers_;
  const SimTK::MobilizedBody* trunk_ = nullptr;
  SimTK::Vec3 headStation_{0};
  LegMuscleTorques muscleTorques_;
  const SimTK::MobilizedBody* headingBody_ = nullptr;
  double lateral0_ = 0;
  double sumLean_ = 0, sumLean2_ = 0, sumHead2_ = 0, sumTau2_ = 0, sumA2_ = 0, sumServo2_ = 0, sumHeading2_ = 0;
  double maxLateral_ = 0;
  long samples_ = 0;
};

}  // namespace bioloco
