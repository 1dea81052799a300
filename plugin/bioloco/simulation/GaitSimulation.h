#pragma once
/** @file
 * One gait simulation: a MusculoskeletalModel driven by a ReflexController, from the controller file's initial
 * state, integrated by one of Simbody's integrators, with fall detection, optional time-series recording and a
 * summary (distance, speed, steps, stride time, cost of transport, effort terms, speed). Used by
 * `bioloco simulate` and, for each sample, by the optimizer.
 */
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bioloco/control/GaitInitialState.h"
#include "bioloco/control/ReflexController.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/core/IntegratorKind.h"

namespace bioloco {



/** Options (Ceres style); defaults chosen from docs/benchmarks.md. */
struct SimulationOptions {
  double duration_s = 10.0;
  /** Semi-explicit Euler at a fixed 1/1200 s step: the fastest stable choice for the default (non-stiff) walker,
   *  like the paper's fixed-step scheme (docs/benchmarks.md, integrator table). A stiff model (e.g.
   *  gh2010_walker_literal.yaml) needs an error-controlled integrator instead: SemiExplicitEuler2 at 1e-3. */
  IntegratorKind integrator = IntegratorKind::FixedSemiExplicitEuler;
  /** Relative accuracy of the error-controlled integrators. */
  double accuracy = 1e-3;
  /** Step of the fixed-step integrators (s). The paper uses 1/2400 s; the default walker is stable and within
   *  ~3 % of a tight reference's mean speed at 1/1200 s (docs/benchmarks.md). */
  double fixed_step_s = 1.0 / 1200;
  /** Time-series sample interval (s); 0 records nothing. */
  double record_interval_s = 0.01;
  /** Integrator chunk length (s): fall and NaN checks happen at this rate when not recording. */
  double check_interval_s = 0.01;
  /** A fall: the whole-body COM below this fraction of its initial height (SCONE: 0.85 of initial COM height
   *  for its GaitMeasure; bioloco uses 0.75 for a planar walker), or a knee lower than `fall_knee_height_m`
   *  (a non-foot body part at the ground). */
  double fall_com_height_fraction = 0.75;
  double fall_knee_height_m = 0.1;
  /** End the run as soon as it has fallen. */
  bool stop_on_fall = true;
};

/** Applies a model file's `simulation:` block (integrator, and accuracy / fixed step if given) to `options`;
 *  no-op when the model has none. Callers apply it only when the user named no integrator. */
void applyIntegratorHint(const ModelDescription& model, SimulationOptions* options);

/** What one run produced. */
struct SimulationSummary {
  std::string status = "ok";        ///< ok | fell | unstable (NaN or integrator failure)
  std::string reason;               ///< human-readable cause when not ok
  bool fell = false;
  double fall_time_s = 0;
  double simulated_time_s = 0;
  double distance_m = 0;            ///< COM forward displacement
  double mean_speed_mps = 0;        ///< distance / simulated time
  int steps = 0;                    ///< touchdowns (both legs) after the start
  double stride_time_s = 0;         ///< mean interval between right touchdowns (0 if < 2)
  double metabolic_energy_J = 0;    ///< Σ muscles ∫Ė dt
  double basal_energy_J = 0;        ///< Ḃ·T
  double cost_of_transport_J_per_kg_m = 0;  ///< (E_muscles + E_basal)/(M·distance)
  double mean_metabolic_rate_W = 0; ///< J_M = Ḃ + E_muscles/T (paper §5.1)
  double limit_torque_squared_mean = 0;     ///< J_L = (1/T)∫Σ τ_limit² dt (N²·m²)
  // Means over the samples taken every record/check interval (for the optimizer's task and effort terms):
  double trunk_lean_mean_rad = 0;           ///< mean Θ (forward lean +)
  double trunk_lean_squared_mean_rad2 = 0;  ///< mean Θ²
  /** Mean squared acceleration of the head point (m²/s⁴): the model's `gait: head_station_m` on its trunk body
   *  (for the GH2010 HAT, 0.70 m above the hip), Wang et al. 2010's head stability. */
  double head_acceleration_squared_mean = 0;
  double muscle_torque_squared_mean = 0;    ///< mean Σ_joints τ_muscle² over sagittal hip, knee, ankle (N²·m²)
  double activation_squared_mean = 0;       ///< mean Σ_MTUs a²
  double wall_time_s = 0;
  double real_time_factor = 0;      ///< simulated / wall
  long long integrator_steps = 0, realizations = 0;
  long long integrator_steps_attempted = 0;  ///< including rejected steps
};

class GaitSimulation {
 public:
  /** Loads model and controller files (InputError on bad input) and wires the controller to the model. */
  GaitSimulation(const std::string& model_path, const std::string& controller_path);
  /** Same from parsed parameters (the optimizer). */
  GaitSimulation(const ModelDescription& model, const ReflexControllerParameters& controller,
                 const GaitInitialState& initial);
  ~GaitSimulation();

  const MusculoskeletalModel& model() const { return *model_; }
  const ReflexController& controller() const { return *controller_; }
  const GaitInitialState& initialState() const { return initial_; }

  /** The initial State: pose, velocities, pelvis height so the lowest contact point touches the ground,
   *  equilibrated muscles, controller history. */
  SimTK::State makeInitialState() const;
  /** Runs; if `timeseries` is given it receives one row per record interval. Never throws for numerical
   *  failure: the summary says unstable. */
  SimulationSummary run(const SimulationOptions& options, CsvTable* timeseries = nullptr) const;
  /** Columns of the time series (fixed for a model). */
  std::vector<std::string> timeSeriesColumns() const;

 private:
  void build(const ModelDescription& model, const ReflexControllerParameters& controller);
  void wire(const ModelDescription& model, const ReflexControllerParameters& controller);
  std::vector<double> sampleRow(const SimTK::State& s) const;
  /** Sum of the leg's MTU torques on `joint` (the muscle set's name: hip, knee, ankle), N·m on the inner angle. */
  double muscleTorque(const SimTK::State& s, const LegDescription& leg, const std::string& joint) const;

  GaitInitialState initial_;
  std::unique_ptr<MusculoskeletalModel> model_;
  std::unique_ptr<ReflexController> controller_;
  std::vector<std::string> legSuffixes_;
};

}  // namespace bioloco
