#include "bioloco/simulation/GaitSimulation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bioloco/io/NameList.h"
#include "bioloco/control/ReflexControllerComponent.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/simulation/FallDetector.h"
#include "bioloco/simulation/GaitRecorder.h"
#include "bioloco/simulation/GaitStatistics.h"
#include "bioloco/simulation/IntegratorFactory.h"
#include "bioloco/simulation/NonFiniteDiagnosis.h"
#include "bioloco/simulation/NonFiniteState.h"

namespace bioloco {

using SimTK::State;

namespace {

/** The quantities of the summary that come from the end state (copying a whole State costs as much as ~20
 *  realizations: callgrind, docs/benchmarks.md). */
struct EndQuantities {
  double time_s = 0, com_forward_m = 0, metabolic_energy_J = 0, limit_torque_squared_integral = 0;
  double sagittal_limit_torque_squared_integral = 0;
};
/** Which soft limits act on a leg's sagittal hip, knee or ankle (the paper's J_L, §5.1), in model order. */
std::vector<char> sagittalLimits(const MusculoskeletalModel& model) {
  std::vector<char> mask;
  for (const auto& l : model.getSoftLimits()) {
    bool sagittal = false;
    for (const LegDescription& leg : model.getDescription().legs)
      for (const char* j : {"hip", "knee", "ankle"}) {
        const auto it = leg.joints.find(j);
        sagittal = sagittal || (it != leg.joints.end() && it->second == l.getCoordinate().name());
      }
    mask.push_back(sagittal);
  }
  return mask;
}
EndQuantities endQuantities(const MusculoskeletalModel& model, const State& st, const std::vector<char>& sagittal) {
  EndQuantities e;
  e.time_s = st.getTime();
  e.com_forward_m = ~model.getCenterOfMass(st) * model.getForwardAxis();
  for (const auto& m : model.getMuscles()) e.metabolic_energy_J += m.getMetabolicEnergy(st);
  const auto& limits = model.getSoftLimits();
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const double integral = limits[i].getIntegratedSquaredTorque(st);
    e.limit_torque_squared_integral += integral;
    if (sagittal[i]) e.sagittal_limit_torque_squared_integral += integral;
  }
  return e;
}

/** Counts touchdowns (swing → stance) of every leg and keeps the first leg's touchdown times. */
class StepCounter {
 public:
  StepCounter(const GaitPhaseSource* phases, const State& s0) : phases_(phases) {
    if (phases_)
      for (int leg = 0; leg < phases_->numLegs(); ++leg) previous_.push_back(phases_->phase(s0, leg));
  }
  void update(const State& s) {
    if (!phases_) return;
    for (int leg = 0; leg < phases_->numLegs(); ++leg) {
      const GaitPhase ph = phases_->phase(s, leg);
      if (isStance(ph) && !isStance(previous_[leg])) {
        ++steps;
        if (leg == 0) firstLegTouchdowns.push_back(phases_->phaseStartTime(s, leg));
      }
      previous_[leg] = ph;
    }
  }
  int steps = 0;
  std::vector<double> firstLegTouchdowns;

 private:
  const GaitPhaseSource* phases_;
  std::vector<GaitPhase> previous_;
};

}  // namespace

GaitSimulation::GaitSimulation(const std::string& modelPath, const std::string& controllerPath) {
  const ControllerDescription controllers = loadControllerDescription(controllerPath);  // first: its errors first
  initial_ = controllers.initial_state;
  build(loadModelDescription(modelPath), controllers);
}

GaitSimulation::GaitSimulation(const ModelDescription& model, const ReflexControllerParameters& controller,
                               const GaitInitialState& initial)
    : GaitSimulation(model, reflexControllerDescription(controller, initial)) {}

GaitSimulation::GaitSimulation(const ModelDescription& model, const ControllerDescription& controllers)
    : initial_(controllers.initial_state) {
  build(model, controllers);
}

GaitSimulation::~GaitSimulation() = default;

void GaitSimulation::build(const ModelDescription& desc, const ControllerDescription& controllers) {
  // Check the initial state's coordinate names now, with the file name in the message.
  for (const auto& [name, v] : initial_.joints_deg)
    if (!desc.findCoordinate(name)) {
      const std::string known = joinNames(desc.coordinates, [](const auto& c) { return c.name; });
      const std::string file = controllers.file.empty() ? "controller" : controllers.file;
      std::string where = file;  // FILE:LINE:COL of the key when the file says where
      try {
        if (!controllers.file.empty())
          where = YamlNode::loadFile(controllers.file)["initial_state"]["joints_deg"][name].location();
      } catch (const std::exception&) {
      }
      throw InputError(where + ": key 'initial_state.joints_deg." + name + "': unknown coordinate '" + name +
                       "' in model " + (desc.file.empty() ? desc.name : desc.file) + "; known: " + known);
    }
  model_ = std::make_unique<MusculoskeletalModel>(desc);
  controllers_ = std::make_unique<ControllerComposition>(*model_, controllers);
}

const ReflexController& GaitSimulation::controller() const {
  for (int i = 0; i < controllers_->size(); ++i)
    if (const auto* r = dynamic_cast<const ReflexControllerComponent*>(&controllers_->component(i)))
      return r->controller();
  throw std::logic_error("GaitSimulation::controller(): the composition has no reflex controller");
}

State GaitSimulation::makeInitialState() const {
  State s = model_->defaultState();
  model_->setPose(s, initial_.joints_deg);
  const auto& matter = model_->getMatter();
  const SimTK::MobilizedBody& root = model_->getRootBody();
  const SimTK::Rotation R_GF = root.getDefaultInboardFrame().R();  // the root's mobilizer frame F on Ground
  model_->getSystem().realize(s, SimTK::Stage::Position);
  if (model_->hasContact()) {
    // Lift or lower the whole body along the up axis so the lowest contact point is at the initial state's
    // clearance above the ground (default −1 mm: the supporting foot starts in contact, sensed and loaded).
    const SimTK::Vec3 up = model_->getUpAxis();
    const auto& contact = model_->getContact();
    double lowest = 1e30;
    for (int i = 0; i < contact.getNumPoints(); ++i) {
      const auto& p = contact.getPoint(i);
      lowest = std::min(lowest, ~matter.getMobilizedBody(p.body).findStationLocationInGround(s, p.station_m) * up -
                                    p.radius_m);
    }
    const double ground = model_->getDescription().contact->ground_height_m;
    SimTK::Vec3 p = root.getMobilizerTransform(s).p();  // root position in F
    const SimTK::Vec3 upF = ~R_GF * up;
    int axis = -1;
    for (int k = 0; k < 3; ++k)
      if (upF[k] == 1.0) axis = k;
    const double clearance = initial_.contact_clearance_m;
    if (axis >= 0)  // the usual case: F's axis k is up; its coordinate becomes h + ground − lowest + clearance
      p[axis] = p[axis] + ground - lowest + clearance;
    else
      p += upF * (ground - lowest + clearance);
    root.setQToFitTranslation(s, p);
  }
  // Forward velocity of every body: the root's, with every other mobilizer at rest relative to its parent.
  root.setUToFitLinearVelocity(s, ~R_GF * model_->getForwardAxis() * initial_.pelvis_vx_mps);
  model_->getSystem().realize(s, SimTK::Stage::Position);
  if (model_->hasContact()) {
    // A standing pose has its mass centre above the ground once its lowest contact point touches it; below it,
    // the pose is upside down (an angle or offset off by 180°) and no walking result would mean anything.
    const double comHeight_m =
        ~model_->getCenterOfMass(s) * model_->getUpAxis() - model_->getDescription().contact->ground_height_m;
    if (!(comHeight_m > 0))
      throw InputError((model_->getDescription().file.empty() ? std::string("model") : model_->getDescription().file) +
                       ": the initial pose (default_pose and the controller's initial_state.joints_deg) puts the "
                       "whole-body centre of mass " + std::to_string(-comHeight_m) + " m below the ground when the "
                       "lowest contact point touches it; is a joint angle or offset off by 180 deg?");
    model_->getContact().resetContactState(s);
  }
  for (const auto& m : model_->getMuscles()) m.setActivation(s, m.getParameters().min_excitation);
  model_->equilibrateMuscles(s);
  controllers_->initialize(s);
  return s;
}

std::vector<std::string> GaitSimulation::timeSeriesColumns() const { return GaitRecorder(*model_, *controllers_).columns(); }

SimulationSummary GaitSimulation::run(const SimulationOptions& o, CsvTable* ts) const {
  checkSimulationOptions(o);  // bad settings are bad input, before anything runs
  SimulationSummary sum;
  const auto wall0 = std::chrono::steady_clock::now();
  State s0 = makeInitialState();
  const auto& sys = model_->getSystem();
  sys.realize(s0, SimTK::Stage::Velocity);
  const double x0 = ~model_->getCenterOfMass(s0) * model_->getForwardAxis();
  auto integ = makeIntegrator(o, sys, controllers_->maxStepSize());
  SimTK::TimeStepper stepper(sys, *integ);
  stepper.initialize(s0);
  const double chunk = o.record_interval_s > 0 ? o.record_interval_s : o.check_interval_s;
  const int n = static_cast<int>(std::ceil(o.duration_s / chunk - 1e-9));
  const GaitRecorder recorder(*model_, *controllers_);
  if (ts) ts->addRow(recorder.sample(integ->getState()));
  const FallDetector falls(*model_, o, s0);
  StepCounter steps(controllers_->gaitPhases(), s0);
  GaitStatistics statistics(*model_, *controllers_, s0);
  // The summary of an unstable run describes its last finite state.
  const std::vector<char> sagittal = sagittalLimits(*model_);
  EndQuantities lastGood = endQuantities(*model_, integ->getState(), sagittal);
  int failedChunk = 0;  // the chunk in which the run went non-finite or the integrator failed (1-based)
  for (int k = 1; k <= n; ++k) {
    if (o.stop_requested && o.stop_requested->load(std::memory_order_relaxed)) {
      const double at = integ->getTime();
      sum.reason = "interrupted at t = " + std::to_string(at) + " s of " + std::to_string(o.duration_s) +
                   " s (stop requested)" + (sum.fell ? "; " + sum.reason : "");
      sum.status = "interrupted";
      break;
    }
    const double t = std::min(k * chunk, o.duration_s);
    try {
      stepper.stepTo(t);
    } catch (const std::exception& e) {
      sum.status = "unstable";
      sum.reason = std::string("integrator failure at t = ") + std::to_string(integ->getTime()) + " s: " + e.what();
      failedChunk = k;
      break;
    }
    const State& s = integ->getState();
    if (!isFiniteState(s)) {
      sum.status = "unstable";
      sum.reason = "non-finite state at t = " + std::to_string(s.getTime()) + " s";
      failedChunk = k;
      break;
    }
    sys.realize(s, SimTK::Stage::Velocity);
    steps.update(s);
    lastGood = endQuantities(*model_, s, sagittal);
    statistics.sample(s);
    if (ts) ts->addRow(recorder.sample(s));
    if (falls.hasFallen(s) && !sum.fell) {
      sum.fell = true;
      sum.fall_time_s = s.getTime();
      sum.status = "fell";
      sum.reason = "fell at t = " + std::to_string(s.getTime()) + " s";
      if (o.stop_on_fall) break;
    }
    // Budgets and progress (the clock is read only when one of them needs it).
    const auto overBudget = [&](const std::string& what) {
      sum.reason = what + " exceeded at t = " + std::to_string(s.getTime()) + " s of " + std::to_string(o.duration_s) +
                   " s" + (sum.fell ? "; " + sum.reason : "");
      sum.status = "over_budget";
    };
    if (o.max_integrator_steps > 0 && integ->getNumStepsAttempted() > o.max_integrator_steps) {
      overBudget("step budget of " + std::to_string(o.max_integrator_steps) + " integrator steps (" +
                 std::to_string(integ->getNumStepsAttempted()) + " attempted)");
      break;
    }
    if (o.max_wall_time_s > 0 || o.progress) {
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (o.max_wall_time_s > 0 && wall_s > o.max_wall_time_s) {
        char budget[128];
        std::snprintf(budget, sizeof budget, "wall-time budget of %g s (%.3f s used)", o.max_wall_time_s, wall_s);
        overBudget(budget);
        break;
      }
      if (o.progress) o.progress(s.getTime(), wall_s);
    }
  }
  double diagnosisWall_s = 0;  // not part of the run's wall time (its real-time factor describes the simulation)
  if (failedChunk > 0) {
    const auto diagnosis0 = std::chrono::steady_clock::now();
    // Name the state that went non-finite first (a replay: only after a failure). Without one, the usual cause
    // of a failure with every state finite is a fixed step too large for the model's fastest mode.
    if (const auto cause = diagnoseNonFiniteRun(*this, o, failedChunk, chunk, integ->getState()))
      sum.reason += "; first non-finite: " + cause->describe();
    else if (isFixedStep(o.integrator))
      sum.reason += " (a fixed step too large for a stiff model? try an error-controlled integrator, e.g. see2; "
                    "docs/benchmarks.md)";
    diagnosisWall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - diagnosis0).count();
  }
  if (sum.status != "unstable") {
    sys.realize(integ->getState(), SimTK::Stage::Velocity);
    lastGood = endQuantities(*model_, integ->getState(), sagittal);
  }
  sum.simulated_time_s = lastGood.time_s;
  sum.distance_m = lastGood.com_forward_m - x0;
  sum.mean_speed_mps = sum.simulated_time_s > 0 ? sum.distance_m / sum.simulated_time_s : 0;
  sum.metabolic_energy_J = lastGood.metabolic_energy_J;
  const double mass = model_->getTotalMass();
  // Basal metabolism belongs to the muscle set's metabolic model; a model without muscles has none.
  sum.basal_energy_J = model_->getMuscles().empty() ? 0.0 : model_->getMetabolicModel().basalRate(mass) * sum.simulated_time_s;
  if (sum.simulated_time_s > 0) {
    sum.mean_metabolic_rate_W = (sum.metabolic_energy_J + sum.basal_energy_J) / sum.simulated_time_s;
    sum.limit_torque_squared_mean = lastGood.limit_torque_squared_integral / sum.simulated_time_s;
    sum.sagittal_limit_torque_squared_mean = lastGood.sagittal_limit_torque_squared_integral / sum.simulated_time_s;
  }
  statistics.writeTo(&sum);
  sum.cost_of_transport_J_per_kg_m =
      sum.distance_m > 0.01 ? (sum.metabolic_energy_J + sum.basal_energy_J) / (mass * sum.distance_m) : 0.0;
  sum.steps = steps.steps;
  const auto& td = steps.firstLegTouchdowns;
  if (td.size() >= 2) sum.stride_time_s = (td.back() - td.front()) / (td.size() - 1);
  sum.integrator_steps = integ->getNumStepsTaken();
  sum.realizations = integ->getNumRealizations();
  sum.integrator_steps_attempted = integ->getNumStepsAttempted();
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - diagnosisWall_s;
  sum.real_time_factor = sum.wall_time_s > 0 ? sum.simulated_time_s / sum.wall_time_s : 0;
  // Finite states can still give a non-finite summary number (e.g. a statistic of an overflowing acceleration):
  // such a run is not "ok" either.
  if (sum.status != "unstable")
    if (const char* key = firstNonFiniteValue(sum)) {
      sum.status = "unstable";
      sum.reason = std::string("non-finite summary value ") + key + (sum.reason.empty() ? "" : " (" + sum.reason + ")");
    }
  return sum;
}

}  // namespace bioloco
