#include "bioloco/optimization/GaitObjective.h"

#include <cmath>

namespace bioloco {

GaitObjective::GaitObjective(const GaitObjectiveWeights& weights, double mass_kg, double duration_s)
    : weights_(weights),
      w_e_(weights.w_effort >= 0 ? weights.w_effort : (mass_kg > 0 ? 0.004 / mass_kg : 0.0)),
      duration_s_(duration_s) {}

GaitObjectiveTerms GaitObjective::failure(const std::string& status, const std::string& message) const {
  GaitObjectiveTerms t;
  t.failed = true;
  t.status = status;
  t.message = message;
  t.cost = weights_.failure_cost;
  return t;
}

GaitObjectiveTerms GaitObjective::evaluate(const SimulationSummary& s) const {
  if (s.status == "unstable") return failure(s.status, s.reason.empty() ? "unstable simulation" : s.reason);
  // A run stopped on request says nothing about the controller (the optimizer discards such a generation).
  if (s.status == "interrupted" || s.status == "over_budget") return failure(s.status, s.reason);
  GaitObjectiveTerms t;
  t.status = s.status;
  t.mean_speed_mps = s.mean_speed_mps;
  t.simulated_time_s = s.simulated_time_s;
  const double T = s.simulated_time_s;
  switch (weights_.effort_model) {
    case GaitObjectiveWeights::EffortModel::Metabolic:
      t.J_M_W = T > 0 ? (s.metabolic_energy_J + s.basal_energy_J) / T : 0.0;
      break;
    case GaitObjectiveWeights::EffortModel::SquaredTorque: t.J_M_W = s.muscle_torque_squared_mean; break;
    case GaitObjectiveWeights::EffortModel::SquaredActivation: t.J_M_W = s.activation_squared_mean; break;
  }
  t.J_L_N2m2 = s.sagittal_limit_torque_squared_mean;  // the paper's J_L: sagittal hip, knee, ankle limits
  t.J_R_N2m2 = s.servo_torque_squared_mean;
  t.cost_of_transport = s.cost_of_transport_J_per_kg_m;
  const double dv = s.mean_speed_mps - weights_.target_speed_mps;
  t.speed = weights_.w_speed * dv * dv * T;
  t.fall = s.fell ? weights_.w_fall * std::max(0.0, duration_s_ - s.fall_time_s) : 0.0;
  // Without servos J_R = 0 and w_M·J_M + 0 + w_L·J_L is bit for bit the two-term sum.
  t.effort = w_e_ * (weights_.w_M * t.J_M_W + weights_.w_R * t.J_R_N2m2 + weights_.w_L * t.J_L_N2m2);
  t.cot = weights_.w_cot != 0 ? weights_.w_cot * t.cost_of_transport : 0.0;
  const double th = weights_.upright_target_rad;
  const double leanError2 = s.trunk_lean_squared_mean_rad2 - 2 * th * s.trunk_lean_mean_rad + th * th;
  t.upright = weights_.w_upright != 0 ? weights_.w_upright * std::max(0.0, leanError2) * T : 0.0;
  t.head = weights_.w_head != 0 ? weights_.w_head * s.head_acceleration_squared_mean * T : 0.0;
  const double psiTol2 = weights_.heading_tolerance_rad * weights_.heading_tolerance_rad;
  t.heading = weights_.w_heading != 0 ? weights_.w_heading * std::max(0.0, s.heading_squared_mean_rad2 - psiTol2) * T
                                      : 0.0;
  const double drift = std::max(0.0, s.lateral_drift_max_m - weights_.lateral_tolerance_m);
  t.lateral = weights_.w_lateral != 0 ? weights_.w_lateral * drift * drift : 0.0;
  t.cost = t.speed + t.fall + t.effort + t.cot + t.upright + t.head + t.heading + t.lateral;
  if (!std::isfinite(t.cost)) {
    GaitObjectiveTerms f = failure(s.status, "non-finite objective term");
    f.mean_speed_mps = t.mean_speed_mps;
    f.simulated_time_s = T;
    return f;
  }
  return t;
}

}  // namespace bioloco
