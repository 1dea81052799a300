#include "bioloco/core/Units.h"
#include "bioloco/io/NameList.h"
#include "bioloco/muscle/MuscleSet.h"

#include <cmath>

#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {
namespace {

/** The muscle-set schema's declared physical ranges (docs/reliability.md, "Declared ranges"), each declared here
 *  once and checked where its key is read. */
namespace ranges {
const Range kMinExcitation = Range::closed(0, 0.5);    // the activation block's (so every MTU's) lower bound
const Range kForce_N = {0, 1e5, true};                 // F0: the strongest human muscles are a few kN
const Range kFiberLength_m = Range::closed(1e-4, 1);   // lopt
const Range kTendonLength_m = Range::closed(1e-4, 2);  // lslack
const Range kMaxVelocity_lopt_per_s = Range::closed(0.1, 100);
const Range kMomentArm_m = Range::closed(1e-4, 0.5);
const Range kJointAngle_deg = Range::closed(0, 360);
const Range kRho = {0, 2, true};                       // pennation / fiber-length factor
const Range kTimeConstant_s = Range::closed(1e-4, 1);
const Range kMuscleMass_kg = Range::closed(0, 20);
const Range kCurveShape = Range::closed(1e-3, 1e3);    // curve shape factors (dimensionless)
const Range kTendonStrain = Range::closed(1e-3, 1);
const Range kBasalRate_W_per_kg = Range::closed(0, 100);
const Range kSpecificTension_Pa = {0, 1e7, true};
const Range kDensity_kg_per_m3 = Range::closed(100, 1e4);
}  // namespace ranges

JointAttachment parseJoint(const YamlNode& n) {
  n.expectKeys({"joint", "action", "moment_arm_m", "phi_ref_deg", "rho"}, {"phi_max_deg"});
  JointAttachment j;
  j.joint = n.getString("joint");
  const std::string action =
      n.getChoice("action", {"extension", "plantarflexion", "flexion", "dorsiflexion"});
  j.action_sign = (action == "extension" || action == "plantarflexion") ? +1 : -1;
  j.moment_arm_m = n.getDouble("moment_arm_m", ranges::kMomentArm_m);
  j.phi_ref_rad = n.getDouble("phi_ref_deg", ranges::kJointAngle_deg) * kRadPerDeg;
  j.rho = n.getDouble("rho", ranges::kRho);
  j.variable_arm = n.has("phi_max_deg");
  if (j.variable_arm) j.phi_max_rad = n.getDouble("phi_max_deg", ranges::kJointAngle_deg) * kRadPerDeg;
  return j;
}

MusculotendonParameters parseMuscle(const std::string& name, const YamlNode& n, double tau, double uMin) {
  n.expectKeys({"max_isometric_force_N", "optimal_fiber_length_m", "tendon_slack_length_m",
                "max_contraction_velocity_lopt_per_s", "joints"},
               {"slow_twitch_fraction", "mass_kg", "activation_time_constant_s"});
  MusculotendonParameters m;
  m.name = name;
  m.max_isometric_force_N = n.getDouble("max_isometric_force_N", ranges::kForce_N);
  m.optimal_fiber_length_m = n.getDouble("optimal_fiber_length_m", ranges::kFiberLength_m);
  m.tendon_slack_length_m = n.getDouble("tendon_slack_length_m", ranges::kTendonLength_m);
  m.max_contraction_velocity_lopt_per_s =
      n.getDouble("max_contraction_velocity_lopt_per_s", ranges::kMaxVelocity_lopt_per_s);
  m.slow_twitch_fraction = n.getDouble("slow_twitch_fraction", 0.5, Range::closed(0, 1));
  m.mass_kg = n.getDouble("mass_kg", 0.0, ranges::kMuscleMass_kg);
  m.activation_time_constant_s = n.getDouble("activation_time_constant_s", tau, ranges::kTimeConstant_s);
  m.min_excitation = uMin;
  const YamlNode joints = n["joints"];
  if (!joints.isSequence() || joints.size() == 0) throw joints.error("expected a non-empty list of joints");
  for (std::size_t i = 0; i < joints.size(); ++i) m.joints.push_back(parseJoint(joints[i]));
  return m;
}

MetabolicEnergyModelOptions parseMetabolics(const YamlNode& n) {
  n.expectKeys({"model"}, {"maintenance_driver", "shortening_heat_force", "include_negative_work",
                           "forbid_negative_total_power", "enforce_minimum_heat_rate", "basal_rate_W_per_kg",
                           "specific_tension_Pa", "muscle_density_kg_per_m3"});
  MetabolicEnergyModelOptions o;
  metabolicPresetFromName(n.getChoice("model", {"paper", "opensim_bhargava2004", "umberger2010"}), &o);
  if (n.has("maintenance_driver"))
    o.maintenance_uses_excitation = n.getChoice("maintenance_driver", {"activation", "excitation"}) == "excitation";
  if (n.has("shortening_heat_force"))
    o.shortening_heat_uses_fiber_force = n.getChoice("shortening_heat_force", {"mtu", "fiber"}) == "fiber";
  o.include_negative_work = n.getBool("include_negative_work", o.include_negative_work);
  o.forbid_negative_total_power = n.getBool("forbid_negative_total_power", o.forbid_negative_total_power);
  o.enforce_minimum_heat_rate = n.getBool("enforce_minimum_heat_rate", o.enforce_minimum_heat_rate);
  o.basal_rate_W_per_kg = n.getDouble("basal_rate_W_per_kg", o.basal_rate_W_per_kg, ranges::kBasalRate_W_per_kg);
  o.specific_tension_Pa = n.getDouble("specific_tension_Pa", o.specific_tension_Pa, ranges::kSpecificTension_Pa);
  o.muscle_density_kg_per_m3 =
      n.getDouble("muscle_density_kg_per_m3", o.muscle_density_kg_per_m3, ranges::kDensity_kg_per_m3);
  return o;
}

MuscleSet parse(const YamlNode& root) {
  root.expectKeys({"format", "curves", "activation", "muscles"}, {"name", "source", "options", "metabolics"});
  root.expectFormat("bioloco-muscle-set/1");
  MuscleSet set;
  set.name = root.getString("name", "");
  set.source = root.getString("source", "");

  MuscleCurveParameters& c = set.curves;
  if (root.has("options")) applyMuscleOptions(root["options"], &c);
  const YamlNode k = root["curves"];
  k.expectKeys({"tendon_reference_strain", "fl_width", "fl_value_at_width", "fv_curvature", "fv_eccentric_force",
                "fv_eccentric_shape", "fv_inverse_extension_slope"},
               {"fv_denominator_floor"});
  c.tendon_reference_strain = k.getDouble("tendon_reference_strain", ranges::kTendonStrain);
  c.fl_width = k.getDouble("fl_width", {0.0, 1.0, true});
  c.fl_value_at_width = k.getDouble("fl_value_at_width", {0.0, 1.0, true});
  c.fv_curvature = k.getDouble("fv_curvature", ranges::kCurveShape);
  c.fv_eccentric_force = k.getDouble("fv_eccentric_force", {1.0, 10.0, true});
  c.fv_eccentric_shape = k.getDouble("fv_eccentric_shape", ranges::kCurveShape);
  c.fv_inverse_extension_slope = k.getDouble("fv_inverse_extension_slope", ranges::kCurveShape);
  c.fv_denominator_floor = k.getDouble("fv_denominator_floor", c.fv_denominator_floor, {0, 1, true});

  const YamlNode act = root["activation"];
  act.expectKeys({"time_constant_s", "min_excitation"});
  const double tau = act.getDouble("time_constant_s", ranges::kTimeConstant_s);
  const double uMin = act.getDouble("min_excitation", ranges::kMinExcitation);

  if (root.has("metabolics")) set.metabolics = parseMetabolics(root["metabolics"]);

  const YamlNode muscles = root["muscles"];
  if (!muscles.isMap() || muscles.size() == 0) throw muscles.error("expected a map of muscle names to parameters");
  for (const std::string& name : muscles.keys()) set.muscles.push_back(parseMuscle(name, muscles[name], tau, uMin));
  return set;
}

}  // namespace

void checkMusculotendonParameters(const MusculotendonParameters& m, const std::string& where) {
  auto check = [&](const char* field, double v, const Range& r) {
    if (!std::isfinite(v) || !r.contains(v))
      throw InputError(where + ": " + field + " " + formatDoubleExact(v) + " is outside " + r.describe());
  };
  check("max_isometric_force_N", m.max_isometric_force_N, ranges::kForce_N);
  check("optimal_fiber_length_m", m.optimal_fiber_length_m, ranges::kFiberLength_m);
  check("tendon_slack_length_m", m.tendon_slack_length_m, ranges::kTendonLength_m);
  check("max_contraction_velocity_lopt_per_s", m.max_contraction_velocity_lopt_per_s, ranges::kMaxVelocity_lopt_per_s);
  check("activation_time_constant_s", m.activation_time_constant_s, ranges::kTimeConstant_s);
  check("min_excitation", m.min_excitation, ranges::kMinExcitation);
  check("slow_twitch_fraction", m.slow_twitch_fraction, Range::closed(0, 1));
  check("mass_kg", m.mass_kg, ranges::kMuscleMass_kg);
}

const MusculotendonParameters* MuscleSet::find(const std::string& n) const {
  for (const auto& m : muscles)
    if (m.name == n) return &m;
  return nullptr;
}

const MusculotendonParameters& MuscleSet::get(const std::string& n) const {
  if (const auto* m = find(n)) return *m;
  throw InputError("unknown muscle '" + n + "' in muscle set '" + name + "'; known muscles: " +
                   joinNames(muscles, [](const auto& m) { return m.name; }));
}

void applyMuscleOptions(const YamlNode& o, MuscleCurveParameters* c) {
  o.expectKeys({}, {"fl_exponent", "pe_scaled_by_fv", "tendon_curve", "fiber_damping", "activation_dynamics"});
  c->fl_exponent = o.getDouble("fl_exponent", c->fl_exponent, Range::closed(1, 10));
  c->pe_scaled_by_fv = o.getBool("pe_scaled_by_fv", c->pe_scaled_by_fv);
  if (o.has("tendon_curve"))
    parseTendonCurve(o.getChoice("tendon_curve", {"gh2010_quadratic", "thelen2003_exponential"}), &c->tendon_curve);
  c->fiber_damping = o.getDouble("fiber_damping", c->fiber_damping, Range::closed(0, 10));
  c->activation_dynamics = o.getBool("activation_dynamics", c->activation_dynamics);
}

MuscleSet loadMuscleSet(const std::string& path) { return parse(YamlNode::loadFile(path)); }
MuscleSet parseMuscleSet(const std::string& text, const std::string& source) {
  return parse(YamlNode::loadString(text, source));
}

}  // namespace bioloco
