#include "bioloco/simulation/SimulationSummary.h"

#include <cmath>

namespace bioloco {

const char* firstNonFiniteValue(const SimulationSummary& s) {
  const struct {
    const char* name;
    double value;
  } values[] = {{"fall_time_s", s.fall_time_s},
                {"simulated_time_s", s.simulated_time_s},
                {"distance_m", s.distance_m},
                {"mean_speed_mps", s.mean_speed_mps},
                {"stride_time_s", s.stride_time_s},
                {"metabolic_energy_J", s.metabolic_energy_J},
                {"basal_energy_J", s.basal_energy_J},
                {"cost_of_transport_J_per_kg_m", s.cost_of_transport_J_per_kg_m},
                {"mean_metabolic_rate_W", s.mean_metabolic_rate_W},
                {"limit_torque_squared_mean", s.limit_torque_squared_mean},
                {"sagittal_limit_torque_squared_mean", s.sagittal_limit_torque_squared_mean},
                {"trunk_lean_mean_rad", s.trunk_lean_mean_rad},
                {"trunk_lean_squared_mean_rad2", s.trunk_lean_squared_mean_rad2},
                {"head_acceleration_squared_mean", s.head_acceleration_squared_mean},
                {"muscle_torque_squared_mean", s.muscle_torque_squared_mean},
                {"activation_squared_mean", s.activation_squared_mean},
                {"servo_torque_squared_mean", s.servo_torque_squared_mean},
                {"heading_squared_mean_rad2", s.heading_squared_mean_rad2},
                {"lateral_drift_max_m", s.lateral_drift_max_m},
                {"wall_time_s", s.wall_time_s},
                {"real_time_factor", s.real_time_factor}};
  for (const auto& v : values)
    if (!std::isfinite(v.value)) return v.name;
  return nullptr;
}

}  // namespace bioloco
