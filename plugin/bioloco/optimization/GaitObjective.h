#pragma once
/** @file
 * The controller optimizer's objective (Wang et al. 2012 §5) as
 * named, documented terms computed from a SimulationSummary. The paper maximizes the return
 * R = Σ_t r(s_t) − w_e·J_effort with r = −Σ_i K_i; bioloco minimizes the cost J = −R, written as
 *
 *   J = J_speed + J_fall + J_effort_weighted + J_cot
 *
 *   J_speed  = w_speed · (v̄ − v*)² · T_sim          v̄ = mean COM forward speed (m/s) over the simulated time
 *                                                   T_sim (s), v* the target (m/s); w_speed per (m/s)² per s.
 *                                                   The per-timestep task term K_speed = w_speed·(v̄ − v*)²
 *                                                   summed over simulated seconds (the paper sums over its
 *                                                   2400 Hz steps: multiply by 2400 to compare magnitudes).
 *   J_fall   = w_fall · (T − t_fall)                 the simulated time lost to a fall (s), T the scenario's
 *                                                   duration; 0 without a fall. w_fall per s. Keep
 *                                                   w_fall ≥ w_speed·max(v*², (v_max − v*)²) so that falling
 *                                                   early never pays.
 *   J_effort = w_e · (w_M·J_M + w_R·J_R + w_L·J_L)   the paper's effort (§5.1): J_M = Ḃ + E_muscles/T_sim (W;
 *                                                   the summary's (metabolic + basal energy)/T_sim), J_R the
 *                                                   mean Σ τ² of the controllers' joint-servo torques (N²·m²;
 *                                                   the DOFs other than the sagittal hip, knee and ankle, which
 *                                                   the MTUs drive; 0 in the planar walker, which has no
 *                                                   servos), J_L the mean squared soft-limit torque (N²·m²),
 *                                                   w_M = 100, w_R = 1, w_L = 0.5, w_e = 0.004/M (M = model
 *                                                   mass, kg).
 *   J_cot    = w_cot · CoT                           optional cost of transport (J/(kg·m)); w_cot = 0 by default.
 *   J_upright = w_upright · mean((Θ − Θ*)²) · T_sim  upper-body orientation: Θ the trunk lean (rad, forward +)
 *                                                   sampled every 10 ms, Θ* the target (scenario
 *                                                   upright_target_deg, default 0); w_upright per rad² per s.
 *   J_head   = w_head · mean(|a_head|²) · T_sim      head stability (Wang et al. 2010): the head point's
 *                                                   acceleration (m/s²) sampled every 10 ms; per m²/s⁴ per s.
 *   J_heading = w_heading · max(0, mean(ψ²) − ψ_tol²) · T_sim
 *                                                   3D only: ψ the heading of the model's `gait: heading_body`
 *                                                   (rad, 0 = along +x) sampled every 10 ms, ψ_tol the scenario's
 *                                                   heading_tolerance_deg (default 5°): 0 while the RMS heading is
 *                                                   within it; per rad² per s.
 *   J_lateral = w_lateral · max(0, Δz_max − z_tol)²   3D only: the largest lateral COM excursion from the start
 *                                                   (m), z_tol = lateral_tolerance_m (default 0.25 m); per m².
 *
 * Effort models (`effort_model`, §6.2 of the paper): `metabolic` (default, J_M as above), `torque` (J_M replaced
 * by the mean of Σ τ² over the sagittal hip, knee and ankle muscle torques, N²·m²; the paper uses w_M = 5) and
 * `activation` (J_M replaced by the mean of Σ a² over the MTUs; the paper uses w_M = 60000).
 *
 * The return value of evaluate() is the cost to MINIMIZE. A failed evaluation (summary status "unstable",
 * "over_budget" or "interrupted", an exception, or a non-finite term) gets `failure_cost`, a large finite number, so CMA-ES ranks it
 * last (an interrupted generation is discarded by the optimizer before CMA-ES sees it).
 */
#include <string>
#include <vector>

#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {

/** Weights and targets of the objective (scenario `objective:` block). */
struct GaitObjectiveWeights {
  double target_speed_mps = 1.25;   ///< v* (m/s)
  double w_speed = 100;             ///< per (m/s)² per simulated s
  double w_fall = 200;              ///< per s of lost time (T − t_fall)
  /** w_e; a negative value means the paper's 0.004/M with M the model mass. */
  double w_effort = -1;
  double w_M = 100;                 ///< metabolic weight inside J_effort (paper)
  double w_L = 0.5;                 ///< soft-limit torque weight inside J_effort (paper)
  double w_R = 1;                   ///< joint-servo torque weight inside J_effort (paper)
  double w_cot = 0;                 ///< per J/(kg·m)
  double w_upright = 0;             ///< per rad² per simulated s (upper-body orientation)
  double upright_target_rad = 0;    ///< Θ* (rad, forward lean +)
  double w_head = 0;                ///< per (m/s²)² per simulated s (head stability)
  double w_heading = 0;             ///< per rad² per simulated s (3D: heading of the gait's heading body)
  double heading_tolerance_rad = 5 * 3.14159265358979323846 / 180;  ///< ψ_tol (rad)
  double w_lateral = 0;             ///< per m² (3D: lateral COM drift beyond lateral_tolerance_m)
  double lateral_tolerance_m = 0.25;
  /** What J_M measures: metabolic energy rate (paper default), squared sagittal torques, squared activations. */
  enum class EffortModel { Metabolic, SquaredTorque, SquaredActivation } effort_model = EffortModel::Metabolic;
  double failure_cost = 1e9;        ///< cost of a failed evaluation (finite)
};

/** The terms of one evaluation (cost units), their sum, and what went wrong if anything. */
struct GaitObjectiveTerms {
  double speed = 0, fall = 0, effort = 0, cot = 0, upright = 0, head = 0, heading = 0, lateral = 0;
  double cost = 0;                  ///< sum, or failure_cost
  bool failed = false;
  std::string status;               ///< the summary's status (ok | fell | unstable | interrupted | over_budget) or "exception"
  std::string message;              ///< reason of a failure
  double mean_speed_mps = 0, simulated_time_s = 0, J_M_W = 0, J_L_N2m2 = 0, cost_of_transport = 0;
  double J_R_N2m2 = 0;  ///< mean Σ τ² of the joint-servo torques
};

class GaitObjective {
 public:
  /** `mass_kg` resolves w_e when weights.w_effort < 0; `duration_s` is T of the fall term. */
  GaitObjective(const GaitObjectiveWeights& weights, double mass_kg, double duration_s);
  /** The terms of a finished run. Never throws. */
  GaitObjectiveTerms evaluate(const SimulationSummary& summary) const;
  /** The terms of an evaluation that threw or could not run. */
  GaitObjectiveTerms failure(const std::string& status, const std::string& message) const;
  /** Resolved w_e (1/kg). */
  double effortWeight() const { return w_e_; }
  const GaitObjectiveWeights& weights() const { return weights_; }

 private:
  GaitObjectiveWeights weights_;
  double w_e_;
  double duration_s_;
};

}  // namespace bioloco
