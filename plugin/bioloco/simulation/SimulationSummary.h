#pragma once
/** @file What one gait simulation produced (the numbers of summary.yaml and of the optimizer's terms). */
#include <string>

namespace bioloco {

struct SimulationSummary {
  /** ok | fell | unstable (NaN or integrator failure) | interrupted (SimulationOptions::stop_requested was set:
   *  the numbers describe the part simulated before the stop; `fell` and `fall_time_s` still say whether it fell)
   *  | over_budget (SimulationOptions::max_wall_time_s or max_integrator_steps exceeded; likewise partial). */
  std::string status = "ok";
  std::string reason;               ///< human-readable cause when not ok
  bool fell = false;
  double fall_time_s = 0;
  double simulated_time_s = 0;
  double distance_m = 0;            ///< COM displacement along the model's forward axis
  double mean_speed_mps = 0;        ///< distance / simulated time
  int steps = 0;                    ///< touchdowns (all legs) after the start, from the controller's gait phases
  double stride_time_s = 0;         ///< mean interval between touchdowns of the first leg (0 if < 2)
  double metabolic_energy_J = 0;    ///< Σ muscles ∫Ė dt
  double basal_energy_J = 0;        ///< Ḃ·T
  double cost_of_transport_J_per_kg_m = 0;  ///< (E_muscles + E_basal)/(M·distance)
  double mean_metabolic_rate_W = 0; ///< J_M = Ḃ + E_muscles/T (paper §5.1)
  double limit_torque_squared_mean = 0;     ///< (1/T)∫Σ τ_limit² dt over every soft limit (N²·m²)
  /** The paper's J_L (§5.1): the same over the limits on the legs' sagittal hip, knee and ankle only (N²·m²);
   *  equal to limit_torque_squared_mean in the planar walker, which has no others. */
  double sagittal_limit_torque_squared_mean = 0;
  // Means over the samples taken every record/check interval (for the optimizer's task and effort terms):
  double trunk_lean_mean_rad = 0;           ///< mean Θ (forward lean +)
  double trunk_lean_squared_mean_rad2 = 0;  ///< mean Θ²
  /** Mean squared acceleration of the head point (m²/s⁴): the model's `gait: head_station_m` on its trunk body
   *  (for the GH2010 HAT, 0.70 m above the hip), Wang et al. 2010's head stability; 0 without a gait block. */
  double head_acceleration_squared_mean = 0;
  double muscle_torque_squared_mean = 0;    ///< mean Σ_joints τ_muscle² over sagittal hip, knee, ankle (N²·m²)
  double activation_squared_mean = 0;       ///< mean Σ_MTUs a²
  /** mean Σ τ² of the controllers' joint-servo torques (N²·m²): the paper's J_R over the DOFs its servos drive. */
  double servo_torque_squared_mean = 0;
  /** Mean squared heading of the model's `gait: heading_body` (rad², 0 = walking along +x; its x axis projected on
   *  the ground plane), and the largest lateral (z) excursion of the COM from its start (m); 0 without a heading
   *  body (a planar walker). For the 3D task terms (Wang et al. 2012 §5: heading and lateral drift). */
  double heading_squared_mean_rad2 = 0;
  double lateral_drift_max_m = 0;
  double wall_time_s = 0;
  double real_time_factor = 0;      ///< simulated / wall
  long long integrator_steps = 0, realizations = 0;
  long long integrator_steps_attempted = 0;  ///< including rejected steps
};

/** The name of the first number of `summary` that is NaN or ±inf (e.g. "distance_m"), or nullptr when all are
 *  finite. A run whose summary has one is not "ok" (GaitSimulation::run reports it unstable). */
const char* firstNonFiniteValue(const SimulationSummary& summary);

}  // namespace bioloco
