#pragma once
/** @file
 * The time series of a gait simulation (timeseries.csv): one row per record interval with the columns of
 * ResultColumns.h — time, COM, Θ, the root's pose, every coordinate and its rate, per leg the clinical hip/knee/ankle
 * angles, muscle and soft-limit torques, the foot's ground reaction force and the gait phase, per MTU u, a, F,
 * l̃_CE, v_CE and metabolic rate, and the total contact force. Look-ups are resolved once, at construction.
 */
#include <array>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/control/ControllerComposition.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/simulation/LegMuscleTorques.h"

namespace bioloco {

class GaitRecorder {
 public:
  /** InputError when a leg lacks a hip, knee or ankle joint. */
  GaitRecorder(const MusculoskeletalModel& model, const ControllerComposition& controllers);
  /** Column names, in row order (fixed for a model). */
  std::vector<std::string> columns() const;
  /** One row for `state` (Stage::Dynamics: muscle torques and contact forces are read). */
  std::vector<double> sample(const SimTK::State& state) const;

 private:
  struct Leg {
    std::array<const JointCoordinate*, 3> joints{};   ///< hip, knee, ankle
    std::array<std::vector<int>, 3> limits;           ///< soft limits on each of them
    SimTK::MobilizedBodyIndex foot;
  };
  const MusculoskeletalModel& model_;
  const GaitPhaseSource* phases_;
  LegMuscleTorques muscleTorques_;
  std::vector<Leg> legs_;
};

}  // namespace bioloco
