#pragma once
/** @file
 * One gait simulation: a MusculoskeletalModel driven by a ControllerComposition (e.g. the paper's reflex
 * controller; control/ControllerComposition.h), from the controller file's initial state, integrated by one of
 * Simbody's integrators (IntegratorFactory.h), with fall detection (FallDetector.h), optional time-series
 * recording (GaitRecorder.h) and a summary (distance, speed, steps, stride time, cost of transport, effort terms; GaitStatistics.h).
 * Used by `bioloco simulate` and, for each sample, by the optimizer.
 */
#include <memory>
#include <string>
#include <vector>

#include "bioloco/control/ControllerComposition.h"
#include "bioloco/control/GaitInitialState.h"
#include "bioloco/control/ReflexController.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/simulation/SimulationOptions.h"
#include "bioloco/simulation/SimulationSummary.h"

namespace bioloco {

class GaitSimulation {
 public:
  /** Loads a model file and a controller file (a reflex controller or a composition; InputError on bad input)
   *  and builds the controllers into the model. */
  GaitSimulation(const std::string& model_path, const std::string& controller_path);
  /** Same from parsed parameters of one reflex controller (the optimizer). */
  GaitSimulation(const ModelDescription& model, const ReflexControllerParameters& controller,
                 const GaitInitialState& initial);
  /** Same from any controller description (InputError, naming the controller file's key when it has a file, for
   *  an initial state that names a coordinate the model lacks). */
  GaitSimulation(const ModelDescription& model, const ControllerDescription& controllers);
  ~GaitSimulation();

  const MusculoskeletalModel& model() const { return *model_; }
  const ControllerComposition& controllers() const { return *controllers_; }
  /** The reflex controller of the composition (the first `reflex` component); throws std::logic_error when there
   *  is none. */
  const ReflexController& controller() const;
  const GaitInitialState& initialState() const { return initial_; }

  /** The initial State: pose, forward velocity of the root, root height so the lowest contact point is 1 mm
   *  below the ground, equilibrated muscles, initialized controllers. InputError when that puts the whole-body
   *  centre of mass below the ground (an upside-down pose: an angle or offset off by 180°); run() starts here. */
  SimTK::State makeInitialState() const;
  /** Runs; if `timeseries` is given it receives one row per record interval. Never throws for numerical
   *  failure: the summary says unstable (also when a summary number is not finite), and its reason names the
   *  state entry that went non-finite first and when (a replay after the failure: NonFiniteDiagnosis.h). When
   *  `options.stop_requested` becomes true the run ends at the next chunk boundary with status `interrupted` (the
   *  time series and summary then cover the part simulated so far). */
  SimulationSummary run(const SimulationOptions& options, CsvTable* timeseries = nullptr) const;
  /** Columns of the time series (fixed for a model). */
  std::vector<std::string> timeSeriesColumns() const;

 private:
  void build(const ModelDescription& model, const ControllerDescription& controllers);

  GaitInitialState initial_;
  std::unique_ptr<MusculoskeletalModel> model_;        // destroyed after controllers_ (declared first)
  std::unique_ptr<ControllerComposition> controllers_;
};

}  // namespace bioloco
