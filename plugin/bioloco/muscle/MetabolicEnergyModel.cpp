#include "bioloco/core/Units.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"

#include <algorithm>
#include <cmath>

namespace bioloco {
namespace {
}

MetabolicEnergyModelOptions MetabolicEnergyModelOptions::opensimBhargava2004() {
  MetabolicEnergyModelOptions o;
  o.kind = MetabolicModelKind::Bhargava2004;
  o.maintenance_uses_excitation = true;
  o.shortening_heat_uses_fiber_force = true;
  o.include_negative_work = true;
  o.forbid_negative_total_power = true;
  o.enforce_minimum_heat_rate = true;
  o.basal_rate_W_per_kg = 1.2;
  return o;
}

MetabolicEnergyModelOptions MetabolicEnergyModelOptions::umberger2010() {
  MetabolicEnergyModelOptions o;
  o.kind = MetabolicModelKind::Umberger2010;
  o.include_negative_work = true;
  o.forbid_negative_total_power = true;
  o.enforce_minimum_heat_rate = true;
  o.basal_rate_W_per_kg = 1.2;
  return o;
}

bool metabolicPresetFromName(const std::string& name, MetabolicEnergyModelOptions* out) {
  if (name == "paper") *out = MetabolicEnergyModelOptions::paper();
  else if (name == "opensim_bhargava2004") *out = MetabolicEnergyModelOptions::opensimBhargava2004();
  else if (name == "umberger2010") *out = MetabolicEnergyModelOptions::umberger2010();
  else return false;
  return true;
}

double MetabolicEnergyModel::muscleMass(double F0, double lopt) const {
  return F0 / options_.specific_tension_Pa * options_.muscle_density_kg_per_m3 * lopt;
}

double MetabolicEnergyModel::activationHeatPerKg(double u, double lambda) const {
  return options_.activation_constant_slow * lambda * std::sin(0.5 * kPi * u) +
         options_.activation_constant_fast * (1.0 - lambda) * (1.0 - std::cos(0.5 * kPi * u));
}

double MetabolicEnergyModel::maintenanceHeatPerKg(double x, double lambda) const {
  return options_.maintenance_constant_slow * lambda * std::sin(0.5 * kPi * x) +
         options_.maintenance_constant_fast * (1.0 - lambda) * (1.0 - std::cos(0.5 * kPi * x));
}

double MetabolicEnergyModel::lengthFactor(double l) {
  if (l < 0.5) return 0.5;
  if (l < 1.0) return l;
  if (l < 1.5) return 3.0 - 2.0 * l;
  return 0.0;
}

double MetabolicEnergyModel::basalRate(double bodyMass) const {
  return options_.basal_rate_W_per_kg * std::pow(bodyMass, options_.basal_exponent);
}

MetabolicRates MetabolicEnergyModel::rates(const MetabolicInputs& in, double mass, double lambda) const {
  MetabolicRates r = options_.kind == MetabolicModelKind::Umberger2010 ? umberger(in, mass, lambda)
                                                                       : bhargava(in, mass, lambda);
  // Optional floors, in the order of OpenSim 4.6's probes (Bhargava2004MuscleMetabolicsProbe::computeProbeInputs):
  // first raise the shortening heat so that Ȧ + Ṁ + Ṡ + Ẇ ≥ 0, then floor the heat Ȧ + Ṁ + Ṡ at 1 W/kg. The total
  // is the same in either order; the order decides the split into terms when the clamp brings the heat below
  // 1 W/kg (validation/opensim_metabolics_crosscheck.py). OpenSim has no per-term split of a floored heat; here
  // it is booked as Ȧ = 1 W/kg·m, Ṁ = Ṡ = 0.
  if (options_.forbid_negative_total_power) {
    const double total = r.activation_heat_W + r.maintenance_heat_W + r.shortening_heat_W + r.work_rate_W;
    if (total < 0.0) r.shortening_heat_W -= total;
  }
  if (options_.enforce_minimum_heat_rate &&
      r.activation_heat_W + r.maintenance_heat_W + r.shortening_heat_W < 1.0 * mass) {
    r.activation_heat_W = 1.0 * mass;
    r.maintenance_heat_W = 0.0;
    r.shortening_heat_W = 0.0;
  }
  r.total_W = r.activation_heat_W + r.maintenance_heat_W + r.shortening_heat_W + r.work_rate_W;
  return r;
}

MetabolicRates MetabolicEnergyModel::bhargava(const MetabolicInputs& in, double mass, double lambda) const {
  MetabolicRates r;
  const double v = in.fiber_velocity_mps;
  r.activation_heat_W = mass * activationHeatPerKg(in.excitation, lambda);
  const double driver = options_.maintenance_uses_excitation ? in.excitation : in.activation;
  r.maintenance_heat_W = mass * lengthFactor(in.normalized_fiber_length) * maintenanceHeatPerKg(driver, lambda);
  const double force = options_.shortening_heat_uses_fiber_force
                           ? in.active_fiber_force_N + in.passive_fiber_force_N
                           : in.mtu_force_N;
  r.shortening_heat_W = v < 0.0 ? -options_.shortening_heat_coefficient * force * v : 0.0;
  r.work_rate_W = (v < 0.0 || options_.include_negative_work) ? -in.active_fiber_force_N * v : 0.0;
  return r;
}

MetabolicRates MetabolicEnergyModel::umberger(const MetabolicInputs& in, double mass, double lambda) const {
  // Umberger et al. 2003 / 2010 (docs/muscle_model.md). Rates per kg, then times the mass.
  MetabolicRates r;
  const double S = 1.5;  // aerobic scaling
  const double u = in.excitation, a = in.activation;
  const double A = u > a ? u : 0.5 * (u + a);
  const double su = lambda * std::sin(0.5 * kPi * u);
  const double fu = (1.0 - lambda) * (1.0 - std::cos(0.5 * kPi * u));
  const double rEff = (su + fu) > 0.0 ? su / (su + fu) : 1.0;
  const double h = 128.0 * (1.0 - rEff) + 25.0;
  const double l = in.normalized_fiber_length;
  const double lengthScale = l <= 1.0 ? 1.0 : 0.4 + 0.6 * in.force_length;
  r.activation_heat_W = mass * S * std::pow(A, 0.6) * h * lengthScale;
  r.maintenance_heat_W = 0.0;

  const double vmaxFast = in.max_contraction_velocity_lopt_per_s;
  const double vBar = in.optimal_fiber_length_m > 0 ? in.fiber_velocity_mps / in.optimal_fiber_length_m : 0.0;
  const double alphaFast = vmaxFast > 0 ? 153.0 / vmaxFast : 0.0;
  const double alphaSlow = vmaxFast > 0 ? 100.0 / (vmaxFast / 2.5) : 0.0;
  double sdot;
  if (vBar <= 0.0) {
    sdot = S * A * A * (std::min(-alphaSlow * vBar, 100.0) * rEff - alphaFast * vBar * (1.0 - rEff));
  } else {
    sdot = S * A * 4.0 * alphaSlow * vBar;
  }
  if (l > 1.0) sdot *= in.force_length;
  r.shortening_heat_W = mass * sdot;
  const double v = in.fiber_velocity_mps;
  r.work_rate_W = (v < 0.0 || options_.include_negative_work) ? -in.active_fiber_force_N * v : 0.0;
  return r;
}

}  // namespace bioloco
