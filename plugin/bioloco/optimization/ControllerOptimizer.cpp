#include "bioloco/optimization/ControllerOptimizer.h"
#include "bioloco/core/NumberFormat.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "bioloco/control/ReflexControllerWiring.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/FolderLock.h"
#include "bioloco/io/InputFile.h"
#include "bioloco/io/TextHash.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/core/Units.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();
const char* kCheckpointFormat = "bioloco-optimizer-checkpoint/1";
const char* kChecksumKey = "checksum-fnv1a64";  // the checkpoint's last line: KEY HASH (io/TextHash.h)

std::string resolve(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
  return path.lexically_normal().string();
}

std::string g17(double x) { return formatDoubleExact(x); }

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[64];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

OptimizationScenario parse(const YamlNode& root, const std::string& base_dir) {
  root.expectKeys({"format", "model", "controller", "free", "simulation", "objective", "cmaes"},
                  {"name", "description", "components", "fixed", "initial", "strength"});
  root.expectFormat("bioloco-scenario/1");
  OptimizationScenario s;
  s.file = root.file();
  s.name = root.getString("name", "");
  s.model_path = resolve(base_dir, root.getString("model"));
  s.controller_path = resolve(base_dir, root.getString("controller"));
  if (!fs::exists(s.model_path)) throw root["model"].error("no such file: " + s.model_path);
  if (!fs::exists(s.controller_path)) throw root["controller"].error("no such file: " + s.controller_path);
  s.initial_controller = loadControllerSetup(s.controller_path);
  // Values the scenario sets in the initial controller before the search: `fixed:` for parameters the experiment
  // holds (e.g. zero neural delays for the paper's ablation), `initial:` for starting values of free parameters
  // (e.g. the paper's running initialization). Parameter-space names, file units, within the loader's ranges.
  std::vector<std::string> fixedNames;
  for (const char* key : {"fixed", "initial"}) {
    if (!root.has(key)) continue;
    const YamlNode fx = root[key];
    if (!fx.isMap()) throw fx.error("expected a map from controller parameter names to values");
    for (const std::string& name : fx.keys()) {
      ControllerParameterInfo info;
      try {
        info = ReflexControllerParameterSpace::info(s.initial_controller, name);
      } catch (const InputError& e) {
        throw fx[name].error(e.what());
      }
      ReflexControllerParameterSpace::set(s.initial_controller, name, fx.getDouble(name, Range::closed(info.min, info.max)));
      if (std::string(key) == "fixed") fixedNames.push_back(name);
    }
  }
  // Further controller components every sample is simulated with (e.g. pushes: docs/optimizer.md).
  if (root.has("components")) s.components = ControllerComponentList::parse(root["components"], base_dir);
  if (root.has("strength")) {
    ModelDescription check = loadModelDescription(s.model_path);
    applyMuscleStrength(root["strength"], &check);  // unknown types and bad factors are reported here
    s.strength_yaml = root["strength"].dump();
  }

  const YamlNode sim = root["simulation"];
  sim.expectKeys({"duration_s"}, {"integrator", "accuracy", "fixed_step_s", "check_interval_s", "robust_to",
                                   "robust_cost", "max_wall_time_s", "max_integrator_steps"});
  s.simulation.duration_s = sim.getDouble("duration_s", SimulationSettingRanges::duration_s());
  auto integratorSettings = [](const YamlNode& n, SimulationOptions* o) {
    if (n.has("integrator")) {
      const YamlNode in = n["integrator"];
      if (!parseIntegratorKind(in.asString(), &o->integrator))
        throw in.error("unknown integrator '" + in.asString() + "' (" + integratorKindNames() + ")");
    }
    o->accuracy = n.getDouble("accuracy", o->accuracy, SimulationSettingRanges::accuracy());
    o->fixed_step_s = n.getDouble("fixed_step_s", o->fixed_step_s, SimulationSettingRanges::fixed_step_s());
  };
  // No integrator named: the model file's recommendation, if any (as bioloco simulate does).
  if (!sim.has("integrator")) applyIntegratorHint(loadModelDescription(s.model_path), &s.simulation);
  integratorSettings(sim, &s.simulation);
  s.simulation.check_interval_s =
      sim.getDouble("check_interval_s", s.simulation.check_interval_s, SimulationSettingRanges::check_interval_s());
  // Budgets of one sample (absent: none). A sample over budget gets the failure cost with the reason. The step
  // budget is deterministic; the wall-time budget depends on the machine and its load, so a run that hits it is
  // no longer reproducible bit for bit (docs/optimizer.md).
  s.simulation.max_wall_time_s = sim.getDouble("max_wall_time_s", 0.0, SimulationSettingRanges::max_wall_time_s());
  if (sim.has("max_integrator_steps"))
    s.simulation.max_integrator_steps = static_cast<long long>(
        sim.getDouble("max_integrator_steps", SimulationSettingRanges::max_integrator_steps()));
  s.simulation.record_interval_s = 0;
  if (sim.has("robust_to")) {
    const YamlNode list = sim["robust_to"];
    if (!list.isSequence()) throw list.error("expected a list of {integrator, accuracy | fixed_step_s}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YamlNode e = list[i];
      e.expectKeys({"integrator"}, {"accuracy", "fixed_step_s"});
      SimulationOptions o = s.simulation;
      o.accuracy = SimulationOptions().accuracy;
      o.fixed_step_s = SimulationOptions().fixed_step_s;
      integratorSettings(e, &o);
      s.robust_to.push_back(o);
    }
  }
  if (sim.has("robust_cost")) {
    const YamlNode rc = sim["robust_cost"];
    if (rc.asString() == "worst_when_walking") s.robust_cost = RobustCost::kWorstWhenWalking;
    else if (rc.asString() == "mean") s.robust_cost = RobustCost::kMean;
    else throw rc.error("unknown robust_cost '" + rc.asString() + "' (known: worst_when_walking, mean)");
    if (s.robust_cost == RobustCost::kMean && s.robust_to.empty())
      throw rc.error("robust_cost 'mean' needs robust_to settings to average over");
  }

  const YamlNode ob = root["objective"];
  ob.expectKeys({"target_speed_mps"}, {"w_speed", "w_fall", "w_effort", "w_M", "w_L", "w_R", "w_cot", "failure_cost",
                                       "w_upright", "upright_target_deg", "w_head", "effort_model", "w_heading",
                                       "heading_tolerance_deg", "w_lateral", "lateral_tolerance_m"});
  GaitObjectiveWeights& w = s.objective;
  // Declared ranges of the objective (docs/reliability.md): weights up to 1e9, a failure cost up to 1e15 (it must
  // stay far above any sample's cost, and finite).
  const Range weight = Range::closed(0, 1e9);
  w.target_speed_mps = ob.getDouble("target_speed_mps", Range::closed(-10, 10));
  w.w_speed = ob.getDouble("w_speed", w.w_speed, weight);
  w.w_fall = ob.getDouble("w_fall", w.w_fall, weight);
  if (ob.has("w_effort")) {
    const YamlNode we = ob["w_effort"];
    w.w_effort = we.asString() == "paper" ? -1.0 : we.asDouble(weight);
  }
  w.w_M = ob.getDouble("w_M", w.w_M, weight);
  w.w_L = ob.getDouble("w_L", w.w_L, weight);
  w.w_R = ob.getDouble("w_R", w.w_R, weight);
  w.w_cot = ob.getDouble("w_cot", w.w_cot, weight);
  w.failure_cost = ob.getDouble("failure_cost", w.failure_cost, {0, 1e15, true});
  w.w_upright = ob.getDouble("w_upright", w.w_upright, weight);
  w.upright_target_rad = ob.getDouble("upright_target_deg", 0.0, Range::closed(-45, 45)) * kRadPerDeg;
  w.w_head = ob.getDouble("w_head", w.w_head, weight);
  w.w_heading = ob.getDouble("w_heading", w.w_heading, weight);
  w.heading_tolerance_rad = ob.getDouble("heading_tolerance_deg", 5.0, Range::closed(0, 90)) * kRadPerDeg;
  w.w_lateral = ob.getDouble("w_lateral", w.w_lateral, weight);
  w.lateral_tolerance_m = ob.getDouble("lateral_tolerance_m", w.lateral_tolerance_m, Range::closed(0, 100));
  if (ob.has("effort_model")) {
    const std::string m = ob.getChoice("effort_model", {"metabolic", "torque", "activation"});
    w.effort_model = m == "torque"       ? GaitObjectiveWeights::EffortModel::SquaredTorque
                     : m == "activation" ? GaitObjectiveWeights::EffortModel::SquaredActivation
                                         : GaitObjectiveWeights::EffortModel::Metabolic;
  }

  const YamlNode cm = root["cmaes"];
  cm.expectKeys({}, {"population_size", "max_generations", "seed", "sigma", "bounds"});
  // λ beyond 10000 is no CMA-ES set-up anyone runs (IPOP restarts stop far below it) and costs hours per
  // generation: refused, with the range in the message.
  if (cm.has("population_size")) s.population_size = cm.getInt("population_size", Range::closed(2, 10000));
  if (cm.has("max_generations")) {
    s.max_generations = cm.getInt("max_generations", Range::closed(0, 1e9));  // 0: only to resume (run() checks)
    s.max_generations_location = cm["max_generations"].location();
  }
  if (cm.has("seed")) s.seed = static_cast<std::uint64_t>(cm.getInt("seed", Range::closed(0, 2147483647)));
  s.sigma = cm.getDouble("sigma", s.sigma, {0.0, 1e3, true});  // normalized: 1 = one `step` of each parameter
  if (cm.has("bounds"))
    s.bounds_handling = cm.getChoice("bounds", {"piecewise_quadratic", "reflect"}) == "reflect"
                            ? CmaEsBoundsHandling::kReflect
                            : CmaEsBoundsHandling::kPiecewiseQuadratic;

  const YamlNode fr = root["free"];
  if (!fr.isSequence() || fr.size() == 0) throw fr.error("expected a non-empty list of free parameters");
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const YamlNode e = fr[i];
    e.expectKeys({"name", "step"}, {"lower", "upper", "also"});
    FreeParameter f;
    f.name = e.getString("name");
    if (e.has("also")) {
      const YamlNode a = e["also"];
      if (!a.isSequence()) throw a.error("expected a list of parameter names");
      for (std::size_t k = 0; k < a.size(); ++k) f.also.push_back(a[k].asString());
    }
    for (const auto& other : s.free)
      for (const std::string& n : other.also)
        if (n == f.name || other.name == f.name) throw e["name"].error("parameter '" + f.name + "' is listed twice");
    for (const auto& other : s.free)
      if (other.name == f.name) throw e["name"].error("parameter '" + f.name + "' is listed twice");
    for (const std::string& n : fixedNames)
      if (n == f.name || std::find(f.also.begin(), f.also.end(), n) != f.also.end())
        throw e["name"].error("parameter '" + n + "' is both fixed and free (a starting value goes in 'initial:')");
    f.step = e.getDouble("step", {0, 1e6, true});  // σ_i in file units
    std::string component, path;
    if (isComponentParameter(f.name, &component, &path)) {
      // A component parameter: its range is checked when a sample's components are made; the scenario bounds it.
      try {
        f.initial = s.components.get(component, path);
        for (const std::string& n : f.also) {
          std::string c2, p2;
          if (!isComponentParameter(n, &c2, &p2)) throw InputError("'" + n + "' is not a component parameter");
          s.components.get(c2, p2);
        }
      } catch (const InputError& err) {
        throw e["name"].error(err.what());
      }
      if (!e.has("lower") || !e.has("upper"))
        throw e.error("a component parameter needs its 'lower' and 'upper' bounds");
      f.lower = e.getDouble("lower", Range::any());
      f.upper = e.getDouble("upper", Range::any());
    } else {
      ControllerParameterInfo info;
      try {
        info = ReflexControllerParameterSpace::info(s.initial_controller, f.name);
        for (const std::string& n : f.also) ReflexControllerParameterSpace::info(s.initial_controller, n);
      } catch (const InputError& err) {
        throw e["name"].error(err.what());
      }
      f.initial = ReflexControllerParameterSpace::get(s.initial_controller, f.name);
      f.lower = e.getDouble("lower", info.min, Range::any());
      f.upper = e.getDouble("upper", info.max, Range::any());
      if (f.lower < info.min || f.upper > info.max)
        throw e.error("bounds [" + g17(f.lower) + ", " + g17(f.upper) + "] leave the range the controller loader " +
                      "accepts for " + f.name + ", [" + g17(info.min) + ", " + g17(info.max) + "]");
    }
    if (!(f.lower < f.upper)) throw e.error("lower must be < upper");
    if (f.initial < f.lower || f.initial > f.upper)
      throw e.error("the initial controller's value " + g17(f.initial) + " lies outside [" + g17(f.lower) + ", " +
                    g17(f.upper) + "]");
    s.free.push_back(f);
  }
  return s;
}

}  // namespace

OptimizationScenario loadOptimizationScenario(const std::string& path) {
  return parse(YamlNode::loadFile(path), fs::path(path).parent_path().string());
}
OptimizationScenario parseOptimizationScenario(const std::string& text, const std::string& source,
                                               const std::string& base_dir) {
  return parse(YamlNode::loadString(text, source), base_dir);
}

Eigen::VectorXd physicalParameters(const OptimizationScenario& s, const Eigen::VectorXd& x) {
  Eigen::VectorXd p(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const FreeParameter& f = s.free[i];
    // Clamp away rounding at the bounds so the controller stays loadable.
    p(i) = std::min(f.upper, std::max(f.lower, f.initial + f.step * x(i)));
  }
  return p;
}

bool isComponentParameter(const std::string& name, std::string* component, std::string* path) {
  static const std::string prefix = "components.";
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  const std::size_t dot = name.find('.', prefix.size());
  if (dot == std::string::npos || dot == prefix.size() || dot + 1 >= name.size()) return false;
  if (component) *component = name.substr(prefix.size(), dot - prefix.size());
  if (path) *path = name.substr(dot + 1);
  return true;
}

ControllerSetup controllerAt(const OptimizationScenario& s, const Eigen::VectorXd& p) {
  ControllerSetup c = s.initial_controller;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (isComponentParameter(s.free[i].name)) continue;
    ReflexControllerParameterSpace::set(c, s.free[i].name, p(i));
    for (const std::string& n : s.free[i].also) ReflexControllerParameterSpace::set(c, n, p(i));
  }
  return c;
}

ControllerComponentList componentsAt(const OptimizationScenario& s, const Eigen::VectorXd& p) {
  ControllerComponentList list = s.components;
  std::string component, path;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (!isComponentParameter(s.free[i].name, &component, &path)) continue;
    list.set(component, path, p(i));
    for (const std::string& n : s.free[i].also)
      if (isComponentParameter(n, &component, &path)) list.set(component, path, p(i));
  }
  return list;
}

GaitObjectiveTerms evaluateController(const ModelDescription& model, const ControllerSetup& controller,
                                      const SimulationOptions& options, const GaitObjective& objective,
                                      const std::vector<ControllerComponentFactory>& components) {
  try {
    ControllerDescription d = reflexControllerDescription(controller.parameters, controller.initial_state);
    d.components.insert(d.components.end(), components.begin(), components.end());
    const GaitSimulation sim(model, d);
    return objective.evaluate(sim.run(options));
  } catch (const std::exception& e) {
    return objective.failure("exception", e.what());
  } catch (...) {
    return objective.failure("exception", "unknown exception");
  }
}

namespace {

/** The numeric terms robust_cost: mean averages (all of GaitObjectiveTerms' numbers). */
constexpr double GaitObjectiveTerms::*kAveragedTerms[] = {
    &GaitObjectiveTerms::speed,          &GaitObjectiveTerms::fall,      &GaitObjectiveTerms::effort,
    &GaitObjectiveTerms::cot,            &GaitObjectiveTerms::upright,   &GaitObjectiveTerms::head,
    &GaitObjectiveTerms::heading,        &GaitObjectiveTerms::lateral,   &GaitObjectiveTerms::cost,
    &GaitObjectiveTerms::mean_speed_mps, &GaitObjectiveTerms::simulated_time_s, &GaitObjectiveTerms::J_M_W,
    &GaitObjectiveTerms::J_L_N2m2,       &GaitObjectiveTerms::cost_of_transport, &GaitObjectiveTerms::J_R_N2m2};

/** robust_cost: mean. The terms of `first` (the run under `simulation`) and of a run under each `robust` setting,
 *  averaged term by term; the status and message are those of the costliest run, prefixed with the setting. */
GaitObjectiveTerms meanOfRuns(const GaitObjectiveTerms& first, const ModelDescription& model,
                              const ControllerSetup& setup, const std::vector<SimulationOptions>& robust,
                              const GaitObjective& objective, const std::vector<ControllerComponentFactory>& components) {
  GaitObjectiveTerms mean = first, worst = first;
  for (const SimulationOptions& o : robust) {
    GaitObjectiveTerms t = evaluateController(model, setup, o, objective, components);
    if (t.status == "interrupted") return t;  // a stop request: the sample is not finished
    for (double GaitObjectiveTerms::*m : kAveragedTerms)
      mean.*m += t.*m;
    if (t.cost > worst.cost) {
      t.message = "with " + toString(o.integrator) + " " + g17(o.fixed_step_s) + (t.message.empty() ? "" : ": " + t.message);
      worst = t;
    }
  }
  const double runs = 1.0 + static_cast<double>(robust.size());
  for (double GaitObjectiveTerms::*m : kAveragedTerms)
    mean.*m /= runs;
  mean.failed = worst.failed;
  mean.status = worst.status;
  mean.message = worst.message;
  return mean;
}

}  // namespace

ControllerOptimizer::ControllerOptimizer(OptimizationScenario scenario, ControllerOptimizerOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  auto model = std::make_shared<const ModelDescription>([&] {
    ModelDescription m = loadModelDescription(scenario_.model_path);
    if (!scenario_.strength_yaml.empty())
      applyMuscleStrength(YamlNode::loadString(scenario_.strength_yaml, scenario_.file + ": strength"), &m);
    return m;
  }());
  for (const auto& [joint, v] : scenario_.initial_controller.initial_state.joints_deg)
    if (!model->findCoordinate(joint))
      throw InputError(scenario_.controller_path + ": key 'initial_state.joints_deg." + joint +
                       "': unknown coordinate in model " + scenario_.model_path);
  checkReflexControllerFits(*model, scenario_.initial_controller.parameters);  // e.g. a muscle the model lacks
  auto objective = std::make_shared<const GaitObjective>(scenario_.objective, model->totalMass(),
                                                         scenario_.simulation.duration_s);
  SimulationOptions sim = scenario_.simulation;
  std::vector<SimulationOptions> robust = scenario_.robust_to;
  sim.stop_requested = options_.stop_requested;  // a stop request ends the running samples early too
  for (SimulationOptions& o : robust) o.stop_requested = options_.stop_requested;
  const bool componentsFree = std::any_of(scenario_.free.begin(), scenario_.free.end(),
                                          [](const FreeParameter& f) { return isComponentParameter(f.name); });
  const std::vector<ControllerComponentFactory> fixedComponents = scenario_.components.factories();
  // The components are built in a check model now, so a scenario naming e.g. a body the model lacks fails here.
  GaitSimulation(*model, [&] {
    ControllerDescription d = reflexControllerDescription(scenario_.initial_controller.parameters,
                                                          scenario_.initial_controller.initial_state);
    d.components.insert(d.components.end(), fixedComponents.begin(), fixedComponents.end());
    return d;
  }());
  auto shared = std::make_shared<const OptimizationScenario>(scenario_);  // the evaluations' own copy
  const RobustCost robustCost = scenario_.robust_cost;
  evaluation_ = [model, objective, sim, robust, robustCost, fixedComponents, componentsFree, shared](
                    const Eigen::VectorXd& p, const ControllerSetup& setup) {
    const ModelDescription local = *model;  // no Simbody or model object is shared between threads
    std::vector<ControllerComponentFactory> components = fixedComponents;
    if (componentsFree) {
      try {
        components = componentsAt(*shared, p).factories();
      } catch (const std::exception& e) {
        return objective->failure("exception", e.what());
      }
    }
    GaitObjectiveTerms worst = evaluateController(local, setup, sim, *objective, components);
    if (robustCost == RobustCost::kMean) return meanOfRuns(worst, local, setup, robust, *objective, components);
    // Only samples that walk under the main setting are checked: the worst of several runs of a fallen sample
    // cannot rank it better.
    for (const SimulationOptions& o : robust) {
      if (worst.failed || worst.status != "ok") break;
      GaitObjectiveTerms t = evaluateController(local, setup, o, *objective, components);
      if (t.failed || t.cost > worst.cost) {
        t.message = "with " + toString(o.integrator) + (t.message.empty() ? "" : ": " + t.message);
        worst = t;
      }
    }
    return worst;
  };
}

ControllerOptimizer::ControllerOptimizer(OptimizationScenario scenario, ControllerOptimizerOptions options,
                                         ControllerEvaluation evaluation)
    : scenario_(std::move(scenario)), options_(std::move(options)), evaluation_(std::move(evaluation)) {}

void ControllerOptimizer::log(const std::string& line) const {
  if (options_.log) options_.log(line);
  else std::fprintf(stderr, "%s\n", line.c_str());
}

CmaEsOptions ControllerOptimizer::cmaesOptions() const {
  CmaEsOptions o;
  const int n = static_cast<int>(scenario_.free.size());
  o.population_size = scenario_.population_size;
  o.initial_sigma = scenario_.sigma;
  o.seed = scenario_.seed;
  o.bounds_handling = scenario_.bounds_handling;
  o.max_generations = 0;  // the optimizer counts generations itself (a stop reason would land in checkpoints)
  bool bounded = false;
  Eigen::VectorXd lb(n), ub(n);
  for (int i = 0; i < n; ++i) {
    const FreeParameter& f = scenario_.free[i];
    lb(i) = std::isfinite(f.lower) ? (f.lower - f.initial) / f.step : -kInf;
    ub(i) = std::isfinite(f.upper) ? (f.upper - f.initial) / f.step : kInf;
    bounded = bounded || std::isfinite(lb(i)) || std::isfinite(ub(i));
  }
  if (bounded) {
    o.lower_bounds = lb;
    o.upper_bounds = ub;
  }
  return o;
}

namespace {

std::string simulationFingerprint(const SimulationOptions& o) {
  std::string f = toString(o.integrator) + "/" + g17(o.accuracy) + "/" + g17(o.fixed_step_s) + "/" +
                  g17(o.duration_s) + "/" + g17(o.check_interval_s);
  // The budgets change costs; only present when set, so older checkpoints (without budgets) still resume.
  if (o.max_wall_time_s > 0) f += "/wall" + g17(o.max_wall_time_s);
  if (o.max_integrator_steps > 0) f += "/steps" + std::to_string(o.max_integrator_steps);
  return f;
}

}  // namespace

std::string ControllerOptimizer::fingerprint() const {
  // Everything that defines a sample's cost, as `key=value` entries separated by ';' (a resume with any difference
  // is refused, and the message lists the entries that differ). Not included: max_generations (a resume may extend
  // the run) and the thread/MPI layout (results do not depend on it).
  std::ostringstream f;
  f << "lambda=" << scenario_.population_size << ";seed=" << scenario_.seed << ";sigma=" << g17(scenario_.sigma)
    << ";bounds=" << static_cast<int>(scenario_.bounds_handling);
  for (const auto& p : scenario_.free)
    f << ";" << p.name << "@" << g17(p.initial) << "/" << g17(p.step) << "[" << g17(p.lower) << "," << g17(p.upper)
      << "]";
  const GaitObjectiveWeights& w = scenario_.objective;
  f << ";objective=" << g17(w.target_speed_mps) << "/" << g17(w.w_speed) << "/" << g17(w.w_fall) << "/"
    << g17(w.w_effort) << "/" << g17(w.w_M) << "/" << g17(w.w_L) << "/" << g17(w.w_R) << "/" << g17(w.w_cot) << "/"
    << g17(w.w_upright) << "/" << g17(w.upright_target_rad) << "/" << g17(w.w_head) << "/"
    << static_cast<int>(w.effort_model) << "/" << g17(w.failure_cost);
  if (w.w_heading != 0 || w.w_lateral != 0)  // the 3D terms (absent from older fingerprints)
    f << "/heading=" << g17(w.w_heading) << "/" << g17(w.heading_tolerance_rad) << "/lateral=" << g17(w.w_lateral)
      << "/" << g17(w.lateral_tolerance_m);
  f << ";simulation=" << simulationFingerprint(scenario_.simulation);
  f << ";robust_to=";
  for (const auto& o : scenario_.robust_to) f << simulationFingerprint(o) << ",";
  if (scenario_.robust_cost == RobustCost::kMean) f << "/mean";  // absent (the default) in older fingerprints
  f << ";model=" << fileHash(scenario_.model_path);
  const ModelDescription model = loadModelDescription(scenario_.model_path);
  f << ";muscle_set=" << (model.muscle_set_path.empty() ? "none" : fileHash(model.muscle_set_path));
  f << ";initial_controller=" << textHash(writeControllerYaml(scenario_.initial_controller));
  if (!scenario_.strength_yaml.empty()) f << ";strength=" << textHash(scenario_.strength_yaml);
  f << ";components=" << scenario_.components.size();
  if (!scenario_.components.empty()) f << "/" << textHash(scenario_.components.toYaml());  // their contents
  return f.str();
}

namespace {

/** The `key=value` entries of two fingerprints that differ, one per line. */
std::string fingerprintDifferences(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    std::vector<std::pair<std::string, std::string>> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ';');) {
      const auto eq = item.find('=');
      const auto at = item.find('@');
      const auto cut = eq != std::string::npos ? eq : at;
      out.push_back(cut == std::string::npos ? std::make_pair(item, std::string()) :
                    std::make_pair(item.substr(0, cut), item.substr(cut + 1)));
    }
    return out;
  };
  const auto x = split(a), y = split(b);
  std::string diff;
  for (const auto& [k, v] : x) {
    const auto it = std::find_if(y.begin(), y.end(), [&](const auto& e) { return e.first == k; });
    if (it == y.end()) diff += "\n  " + k + ": " + v + " → (absent)";
    else if (it->second != v) diff += "\n  " + k + ": " + v + " → " + it->second;
  }
  for (const auto& [k, v] : y)
    if (std::find_if(x.begin(), x.end(), [&](const auto& e) { return e.first == k; }) == x.end())
      diff += "\n  " + k + ": (absent) → " + v;
  return diff.empty() ? "\n  (the fingerprints differ in form: " + a + " vs " + b + ")" : diff;
}

struct Checkpoint {
  std::string fingerprint;
  int generation = 0;
  std::int64_t evaluations = 0;
  double wall_time_s = 0;
  double best_cost = kInf;
  int best_generation = 0;
  Eigen::VectorXd best_x;
  GaitObjectiveTerms best_terms;
  std::vector<GenerationRecord> history;
  std::string cmaes;
  bool had_checksum = true;  ///< read back: whether the file ended with a checksum line
};

std::string writeCheckpoint(const Checkpoint& c) {
  std::ostringstream o;
  o << kCheckpointFormat << "\n";
  o << "fingerprint " << c.fingerprint << "\n";
  o << "generation " << c.generation << "\n";
  o << "evaluations " << c.evaluations << "\n";
  o << "wall_time_s " << g17(c.wall_time_s) << "\n";
  o << "best_cost " << g17(c.best_cost) << "\n";
  o << "best_generation " << c.best_generation << "\n";
  o << "best_x " << c.best_x.size();
  for (Eigen::Index i = 0; i < c.best_x.size(); ++i) o << " " << g17(c.best_x(i));
  o << "\n";
  const GaitObjectiveTerms& t = c.best_terms;
  o << "best_terms " << g17(t.speed) << " " << g17(t.fall) << " " << g17(t.effort) << " " << g17(t.cot) << " "
    << g17(t.cost) << " " << (t.failed ? 1 : 0) << " " << g17(t.mean_speed_mps) << " " << g17(t.simulated_time_s)
    << " " << g17(t.J_M_W) << " " << g17(t.J_L_N2m2) << " " << g17(t.cost_of_transport) << " "
    << (t.status.empty() ? "-" : t.status) << " " << g17(t.upright) << " " << g17(t.head) << " " << g17(t.heading)
    << " " << g17(t.lateral) << "\n";
  o << "history " << c.history.size() << "\n";
  for (const auto& h : c.history)
    o << h.generation << " " << h.evaluations << " " << g17(h.best_cost) << " " << g17(h.generation_best) << " "
      << g17(h.generation_median) << " " << g17(h.sigma) << " " << h.failures << " " << g17(h.wall_time_s) << "\n";
  o << "cmaes\n" << c.cmaes;
  std::string text = o.str();
  if (!text.empty() && text.back() != '\n') text += '\n';
  // Last line: the hash of everything before it, so that a hand-edited or damaged checkpoint is refused.
  return text + kChecksumKey + " " + textHash(text) + "\n";
}

/** The checkpoint text without its checksum line, after checking it; `*had_checksum` says whether there was one
 *  (checkpoints written before the checksum have none and are accepted). */
std::string verifiedCheckpointText(const std::string& text, const std::string& path, bool* had_checksum) {
  std::size_t end = text.size();
  if (end > 0 && text[end - 1] == '\n') --end;
  const std::size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  const std::size_t lineStart = start == std::string::npos ? 0 : start + 1;
  const std::string last = text.substr(lineStart, end - lineStart);
  const std::string prefix = std::string(kChecksumKey) + " ";
  *had_checksum = last.rfind(prefix, 0) == 0;
  if (!*had_checksum) return text;
  const std::string body = text.substr(0, lineStart);
  const std::string stored = last.substr(prefix.size()), actual = textHash(body);
  if (stored != actual)
    throw InputError(path + ": checksum mismatch (the last line says " + stored + ", the contents hash to " + actual +
                     "): the checkpoint was changed after bioloco optimize wrote it (edited by hand or damaged), so "
                     "--resume refuses it; restore the file, or start afresh in another folder");
  return body;
}

Checkpoint readCheckpoint(const std::string& path) {
  if (!std::ifstream(path)) throw InputError(path + ": cannot read the checkpoint (run without --resume to start)");
  bool hadChecksum = false;
  std::istringstream in(verifiedCheckpointText(readInputFile(path, InputFileKind::kText), path, &hadChecksum));
  auto bad = [&](const std::string& what) { return InputError(path + ": corrupt checkpoint: " + what); };
  std::string line, key;
  std::getline(in, line);
  if (line != kCheckpointFormat) throw bad("expected '" + std::string(kCheckpointFormat) + "' on line 1");
  Checkpoint c;
  c.had_checksum = hadChecksum;
  auto expect = [&](const char* k) -> std::istringstream {
    if (!std::getline(in, line)) throw bad(std::string("missing '") + k + "'");
    std::istringstream ls(line);
    ls >> key;
    if (key != k) throw bad(std::string("expected '") + k + "', found '" + key + "'");
    return ls;
  };
  {
    auto ls = expect("fingerprint");
    ls.get();
    std::getline(ls, c.fingerprint);
  }
  expect("generation") >> c.generation;
  expect("evaluations") >> c.evaluations;
  auto readDouble = [&](std::istream& is) {
    std::string t;
    is >> t;
    return std::strtod(t.c_str(), nullptr);  // handles inf/nan spelled by %g
  };
  {
    auto ls = expect("wall_time_s");
    c.wall_time_s = readDouble(ls);
  }
  {
    auto ls = expect("best_cost");
    c.best_cost = readDouble(ls);
  }
  expect("best_generation") >> c.best_generation;
  {
    auto ls = expect("best_x");
    int n = 0;
    ls >> n;
    c.best_x.resize(n);
    for (int i = 0; i < n; ++i) c.best_x(i) = readDouble(ls);
  }
  {
    auto ls = expect("best_terms");
    GaitObjectiveTerms& t = c.best_terms;
    t.speed = readDouble(ls);
    t.fall = readDouble(ls);
    t.effort = readDouble(ls);
    t.cot = readDouble(ls);
    t.cost = readDouble(ls);
    int failed = 0;
    ls >> failed;
    t.failed = failed != 0;
    t.mean_speed_mps = readDouble(ls);
    t.simulated_time_s = readDouble(ls);
    t.J_M_W = readDouble(ls);
    t.J_L_N2m2 = readDouble(ls);
    t.cost_of_transport = readDouble(ls);
    ls >> t.status;
    if (t.status == "-") t.status.clear();
    // Upright and head terms were added later: optional, so older checkpoints still resume.
    double upright = 0, head = 0, heading = 0, lateral = 0;
    if (ls >> upright >> head) t.upright = upright, t.head = head;
    if (ls >> heading >> lateral) t.heading = heading, t.lateral = lateral;  // the 3D terms, later still
  }
  std::size_t nh = 0;
  expect("history") >> nh;
  for (std::size_t i = 0; i < nh; ++i) {
    if (!std::getline(in, line)) throw bad("history truncated");
    std::istringstream ls(line);
    GenerationRecord h;
    ls >> h.generation >> h.evaluations;
    h.best_cost = readDouble(ls);
    h.generation_best = readDouble(ls);
    h.generation_median = readDouble(ls);
    h.sigma = readDouble(ls);
    ls >> h.failures;
    h.wall_time_s = readDouble(ls);
    c.history.push_back(h);
  }
  if (!std::getline(in, line) || line != "cmaes") throw bad("missing 'cmaes'");
  std::ostringstream rest;
  rest << in.rdbuf();
  c.cmaes = rest.str();
  return c;
}

std::string historyCsv(const std::vector<GenerationRecord>& history) {
  std::ostringstream o;
  o << "generation,evaluations,best_cost,generation_best,generation_median,sigma,failures,wall_time_s\n";
  for (const auto& h : history)
    o << h.generation << "," << h.evaluations << "," << g17(h.best_cost) << "," << g17(h.generation_best) << ","
      << g17(h.generation_median) << "," << g17(h.sigma) << "," << h.failures << "," << g17(h.wall_time_s) << "\n";
  return o.str();
}

ProvenanceEntry leaf(const std::string& k, const std::string& v) { return {k, v, {}}; }

}  // namespace

GaitObjectiveTerms ControllerOptimizer::evaluateSample(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd p = physicalParameters(scenario_, x);
  GaitObjectiveTerms t;
  try {
    t = evaluation_(p, controllerAt(scenario_, p));
    if (!std::isfinite(t.cost) && !t.failed) {
      t.failed = true;
      t.message = "non-finite cost";
    }
  } catch (const std::exception& e) {
    t = GaitObjectiveTerms();
    t.failed = true;
    t.status = "exception";
    t.message = e.what();
  } catch (...) {
    t = GaitObjectiveTerms();
    t.failed = true;
    t.status = "exception";
    t.message = "unknown exception";
  }
  if (t.failed) t.cost = scenario_.objective.failure_cost;
  return t;
}

void ControllerOptimizer::evaluateSamples(const std::vector<Eigen::VectorXd>& xs, const std::vector<int>& indices,
                                          int threads, std::vector<GaitObjectiveTerms>& terms) const {
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < indices.size(); i = next++) terms[indices[i]] = evaluateSample(xs[indices[i]]);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::min<int>(threads, static_cast<int>(indices.size())); ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

OptimizationResult ControllerOptimizer::run() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  if (options_.out_dir.empty()) throw InputError("the optimizer needs an output folder");
  {
    // A new run of 0 generations would evaluate nothing and write no best controller (yet report one): refused
    // before anything is created. Resuming with 0 only reports the checkpoint's best, whose files exist.
    const int total = options_.max_generations >= 0 ? options_.max_generations : scenario_.max_generations;
    const std::string why = ": a new run needs at least 1 generation (0 would optimize nothing and write no best "
                            "controller); 0 is accepted only with --resume";
    if (!options_.resume && total < 1)
      throw InputError(options_.max_generations >= 0
                           ? "--max-generations " + std::to_string(total) + why
                           : (scenario_.max_generations_location.empty() ? scenario_.file
                                                                         : scenario_.max_generations_location) +
                                 ": key 'cmaes.max_generations': " + std::to_string(total) + why);
  }
  const FolderLock lock(options_.out_dir, "bioloco optimize");  // one writer per output folder
  for (const std::string& f : removeStaleTemporaryFiles(options_.out_dir))  // left by a killed writer
    log("[optimize] removed a stale temporary file " + f);
  const std::string checkpointPath = (fs::path(options_.out_dir) / "checkpoint.txt").string();
  const std::string bestPath = (fs::path(options_.out_dir) / "best_controller.yaml").string();
  const std::string historyPath = (fs::path(options_.out_dir) / "generations.csv").string();
  const int maxGenerations = options_.max_generations >= 0 ? options_.max_generations : scenario_.max_generations;
  int threads = options_.threads > 0 ? options_.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);
  const int n = static_cast<int>(scenario_.free.size());
  const CmaEsOptions cmaOptions = cmaesOptions();

  Checkpoint cp;
  cp.fingerprint = fingerprint();
  std::unique_ptr<CmaEs> es;
  if (options_.resume) {
    Checkpoint loaded = readCheckpoint(checkpointPath);
    if (loaded.fingerprint != cp.fingerprint)
      throw InputError(checkpointPath + ": the checkpoint was written for a different problem; --resume would mix "
                       "the costs of two runs. What differs (checkpoint → now):" +
                       fingerprintDifferences(loaded.fingerprint, cp.fingerprint));
    if (!loaded.had_checksum)
      log("[optimize] warning: " + checkpointPath + " has no checksum line (written by an older bioloco); resuming "
          "without checking it for edits (the next checkpoint gets one)");
    cp = std::move(loaded);
    es = std::make_unique<CmaEs>(CmaEs::deserialize(cmaOptions, cp.cmaes));
    if (es->generation() != cp.generation) throw InputError(checkpointPath + ": generation count mismatch");
    log("[optimize] resuming at generation " + std::to_string(cp.generation) + " (" +
        std::to_string(cp.evaluations) + " evaluations, best cost " + fmt("%.6g", cp.best_cost) + ")");
  } else {
    if (fs::exists(checkpointPath))
      throw InputError(checkpointPath + ": the output folder already holds a run; continue it with --resume, or " +
                       "choose another folder (or delete the checkpoint) to start afresh");
    es = std::make_unique<CmaEs>(cmaOptions, Eigen::VectorXd::Zero(n));
  }
  fs::create_directories(options_.out_dir);
  const double wallBefore = cp.wall_time_s;
  const int firstGeneration = cp.generation;

  // With `components:`, best_composition.yaml is the whole controller: the best reflex file, the components with
  // their free parameters at the best sample's values, and the initial state (a composition's own).
  auto bestComposition = [&](const std::string& reflexYaml) {
    const Eigen::VectorXd p = physicalParameters(scenario_, cp.best_x);
    std::ostringstream y;
    y << "# Best controller so far of bioloco optimize (written atomically each generation): the reflex controller\n"
         "# best_controller.yaml (its provenance: scenario, seed, generations, evaluations, cost) with the scenario's\n"
         "# components, their free parameters at the best sample's values.\n"
         "format: bioloco-composition/1\n"
      << "name: " << (scenario_.name.empty() ? std::string("optimized") : scenario_.name + "_optimized") << "\n"
      << "components:\n  - {type: reflex, file: best_controller.yaml}\n"
      << componentsAt(scenario_, p).toYaml();
    // The initial state block of the reflex file, verbatim.
    const std::size_t at = reflexYaml.find("\ninitial_state:");
    if (at != std::string::npos) {
      std::size_t end = at + 1;
      while (end < reflexYaml.size()) {
        const std::size_t nl = reflexYaml.find('\n', end);
        const std::size_t next = nl == std::string::npos ? reflexYaml.size() : nl + 1;
        if (end > at + 1 && next > end && reflexYaml[end] != ' ' && reflexYaml[end] != '\n') break;
        end = next;
      }
      y << reflexYaml.substr(at + 1, end - at - 1);
    }
    return y.str();
  };
  auto bestYaml = [&]() {
    const Eigen::VectorXd p = physicalParameters(scenario_, cp.best_x);
    ControllerSetup setup = controllerAt(scenario_, p);
    if (setup.parameters.name.empty()) setup.parameters.name = "optimized";
    else setup.parameters.name += "_optimized";
    const GaitObjectiveTerms& t = cp.best_terms;
    std::vector<ProvenanceEntry> prov = {
        leaf("tool", "bioloco optimize"),
        leaf("scenario", scenario_.file),
        leaf("scenario_name", scenario_.name),
        leaf("model", scenario_.model_path),
        leaf("initial_controller", scenario_.controller_path),
        leaf("seed", std::to_string(scenario_.seed)),
        leaf("population_size", std::to_string(es->populationSize())),
        leaf("generation_found", std::to_string(cp.best_generation)),
        leaf("generations_done", std::to_string(cp.generation)),
        leaf("evaluations", std::to_string(cp.evaluations)),
        leaf("wall_time_s", fmt("%.3f", cp.wall_time_s)),
        leaf("cost", formatDoubleExact(t.cost)),
        {"terms", "",
         {leaf("speed", formatDoubleExact(t.speed)), leaf("fall", formatDoubleExact(t.fall)),
          leaf("effort", formatDoubleExact(t.effort)), leaf("cot", formatDoubleExact(t.cot)),
          leaf("upright", formatDoubleExact(t.upright)), leaf("head", formatDoubleExact(t.head)),
          leaf("heading", formatDoubleExact(t.heading)), leaf("lateral", formatDoubleExact(t.lateral))}},
        leaf("status", t.failed ? "failed" : t.status),
        leaf("mean_speed_mps", formatDoubleExact(t.mean_speed_mps)),
        leaf("simulated_time_s", formatDoubleExact(t.simulated_time_s)),
        leaf("duration_s", formatDoubleExact(scenario_.simulation.duration_s)),
        leaf("integrator", toString(scenario_.simulation.integrator)),
        leaf("accuracy", formatDoubleExact(scenario_.simulation.accuracy)),
        leaf("fixed_step_s", formatDoubleExact(scenario_.simulation.fixed_step_s)),
    };
    if (!scenario_.strength_yaml.empty()) {  // the model's F0 as the scenario scaled it
      const YamlNode st = YamlNode::loadString(scenario_.strength_yaml, "strength");
      std::vector<ProvenanceEntry> factors;
      for (const std::string& k : st.keys()) factors.push_back(leaf(k, formatDoubleExact(st.getDouble(k))));
      prov.push_back({"strength", "", factors});
    }
    if (!scenario_.robust_to.empty()) {
      std::vector<ProvenanceEntry> robust;
      for (const auto& o : scenario_.robust_to)
        robust.push_back(leaf(toString(o.integrator), isFixedStep(o.integrator)
                                                          ? "fixed_step_s " + formatDoubleExact(o.fixed_step_s)
                                                          : "accuracy " + formatDoubleExact(o.accuracy)));
      if (scenario_.robust_cost == RobustCost::kMean) robust.push_back(leaf("robust_cost", "mean"));
      prov.push_back({"robust_to", "", robust});
    }
    std::vector<ProvenanceEntry> freeValues;
    for (int i = 0; i < n; ++i) freeValues.push_back(leaf(scenario_.free[i].name, formatDoubleExact(p(i))));
    prov.push_back({"free", "", freeValues});
    return writeControllerYaml(setup, prov,
                               "Best controller so far of bioloco optimize (written atomically each generation).");
  };

  auto stopRequested = [&] {
    return options_.stop_requested && options_.stop_requested->load(std::memory_order_relaxed);
  };
  // The CMA-ES state before the first ask() of this session.
  const std::string initialCmaes = es->serialize();
  // A stop request: checkpoint.txt must be there for --resume. After a complete generation it is; a new run
  // stopped before its first generation completes writes the initial CMA-ES state (generation 0), never the state
  // after an ask() whose samples were discarded.
  auto interrupted = [&](const std::string& when) {
    if (!fs::exists(checkpointPath)) {  // then cp.generation is 0
      cp.cmaes = initialCmaes;
      writeFileAtomically(checkpointPath, writeCheckpoint(cp));
    }
    log("[optimize] interrupted " + when + "; " + checkpointPath + " holds generation " +
        std::to_string(cp.generation) + ", continue with --resume");
  };
  std::string stop = "max_generations";
  while (cp.generation < maxGenerations) {
    if (es->shouldStop()) {
      stop = toString(es->stopReason());
      break;
    }
    if (stopRequested()) {
      stop = "interrupted";
      interrupted("before generation " + std::to_string(cp.generation + 1));
      break;
    }
    const auto genStart = Clock::now();
    const std::vector<Eigen::VectorXd> xs = es->ask();
    const int lambda = static_cast<int>(xs.size());
    std::vector<GaitObjectiveTerms> terms(lambda);
    if (options_.distribute) {
      options_.distribute(xs, terms);
    } else {
      std::vector<int> all(lambda);
      for (int k = 0; k < lambda; ++k) all[k] = k;
      evaluateSamples(xs, all, threads, terms);
    }
    if (stopRequested()) {  // some samples may have been cut short: the whole generation is discarded
      stop = "interrupted";
      interrupted("during generation " + std::to_string(cp.generation + 1) + " (its " + std::to_string(lambda) +
                  " samples are discarded)");
      break;
    }

    std::vector<double> costs(lambda);
    int failures = 0;
    for (int k = 0; k < lambda; ++k) {
      costs[k] = terms[k].cost;
      if (terms[k].failed) {
        ++failures;
        log("[optimize] generation " + std::to_string(cp.generation + 1) + " sample " + std::to_string(k) +
            " failed (" + terms[k].status + "): " + terms[k].message + "; cost " + fmt("%.6g", terms[k].cost));
      }
      if (costs[k] < cp.best_cost) {
        cp.best_cost = costs[k];
        cp.best_x = xs[k];
        cp.best_terms = terms[k];
        cp.best_generation = cp.generation + 1;
      }
    }
    es->tell(costs);
    cp.generation = es->generation();
    cp.evaluations += lambda;
    const double sessionWall = std::chrono::duration<double>(Clock::now() - start).count();
    cp.wall_time_s = wallBefore + sessionWall;
    GenerationRecord rec;
    rec.generation = cp.generation;
    rec.evaluations = cp.evaluations;
    rec.best_cost = cp.best_cost;
    rec.generation_best = *std::min_element(costs.begin(), costs.end());
    rec.generation_median = median(costs);
    rec.sigma = es->sigma();
    rec.failures = failures;
    rec.wall_time_s = cp.wall_time_s;
    cp.history.push_back(rec);
    cp.cmaes = es->serialize();

    // Best controller first, then the checkpoint: a checkpoint never points past the files it vouches for.
    const std::string best = bestYaml();
    writeFileAtomically(bestPath, best);
    if (!scenario_.components.empty())
      writeFileAtomically((fs::path(options_.out_dir) / "best_composition.yaml").string(), bestComposition(best));
    writeFileAtomically(historyPath, historyCsv(cp.history));
    writeFileAtomically(checkpointPath, writeCheckpoint(cp));

    const double genWall = std::chrono::duration<double>(Clock::now() - genStart).count();
    const int done = cp.generation - firstGeneration;
    const double perGen = sessionWall / std::max(1, done);
    char line[512];
    std::snprintf(line, sizeof line,
                  "[optimize] gen %d/%d: best %.6g (this gen %.6g, median %.6g), sigma %.4g, %d failed, "
                  "%.2f eval/s, ETA %s",
                  cp.generation, maxGenerations, cp.best_cost, rec.generation_best, rec.generation_median, rec.sigma,
                  failures, genWall > 0 ? lambda / genWall : 0.0,
                  duration(perGen * (maxGenerations - cp.generation)).c_str());
    log(line);
    if (options_.on_generation && !options_.on_generation(rec)) {
      stop = "callback";
      log("[optimize] stopped by the per-generation callback after generation " + std::to_string(cp.generation));
      break;
    }
  }
  if (stop != "callback" && cp.generation >= maxGenerations && es->shouldStop()) stop = toString(es->stopReason());

  OptimizationResult r;
  r.generations = cp.generation;
  r.evaluations = cp.evaluations;
  r.best_cost = cp.best_cost;
  r.best_x = cp.best_x;
  r.best_parameters = cp.best_x.size() ? physicalParameters(scenario_, cp.best_x) : Eigen::VectorXd();
  r.best_terms = cp.best_terms;
  r.best_generation = cp.best_generation;
  r.stop_reason = stop;
  r.history = cp.history;
  r.cmaes_state = stop == "interrupted" ? cp.cmaes : es->serialize();  // an interrupted run: its checkpoint's
  r.wall_time_s = cp.wall_time_s;
  return r;
}

}  // namespace bioloco
