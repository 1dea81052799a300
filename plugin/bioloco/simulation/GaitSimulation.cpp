#include "bioloco/core/Units.h"
#include "bioloco/simulation/GaitSimulation.h"

#include <chrono>
#include <cmath>

#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {

using SimTK::State;

namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimulationOptions& o, const SimTK::System& sys,
                                                  double maxStep) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (o.integrator) {
    case IntegratorKind::RungeKuttaMerson: integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys); break;
    case IntegratorKind::RungeKutta3: integ = std::make_unique<SimTK::RungeKutta3Integrator>(sys); break;
    case IntegratorKind::SemiExplicitEuler2: integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(sys); break;
    case IntegratorKind::CPodesBdf:
      integ = std::make_unique<SimTK::CPodesIntegrator>(sys, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
      break;
    case IntegratorKind::FixedRungeKutta2: integ = std::make_unique<SimTK::RungeKutta2Integrator>(sys); break;
    case IntegratorKind::FixedSemiExplicitEuler:
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(sys, o.fixed_step_s);
      break;
  }
  if (isFixedStep(o.integrator)) {
    integ->setFixedStepSize(std::min(o.fixed_step_s, maxStep));
  } else {
    integ->setAccuracy(o.accuracy);
    integ->setMaximumStepSize(maxStep);
  }
  integ->setAllowInterpolation(false);
  return integ;
}

bool finite(const State& s) {
  for (int i = 0; i < s.getNY(); ++i)
    if (!std::isfinite(s.getY()[i])) return false;
  return true;
}
}  // namespace

void applyIntegratorHint(const ModelDescription& model, SimulationOptions* o) {
  if (!model.integrator_hint) return;
  o->integrator = model.integrator_hint->integrator;
  if (model.integrator_hint->accuracy) o->accuracy = *model.integrator_hint->accuracy;
  if (model.integrator_hint->fixed_step_s) o->fixed_step_s = *model.integrator_hint->fixed_step_s;
}


GaitSimulation::GaitSimulation(const std::string& modelPath, const std::string& controllerPath)
    : initial_(loadGaitInitialState(controllerPath)) {
  build(loadModelDescription(modelPath), loadReflexControllerParameters(controllerPath));
  // Check the initial state's coordinate names now, with the file name in the message.
  for (const auto& [name, v] : initial_.joints_deg)
    if (!model_->getDescription().findCoordinate(name)) {
      std::string known;
      for (const auto& c : model_->getCoordinateNames()) known += (known.empty() ? "" : ", ") + c;
      throw InputError(controllerPath + ": key 'initial_state.joints_deg." + name + "': unknown coordinate '" +
                       name + "' in model " + modelPath + "; known: " + known);
    }
}

GaitSimulation::GaitSimulation(const ModelDescription& model, const ReflexControllerParameters& controller,
                               const GaitInitialState& initial)
    : initial_(initial) {
  build(model, controller);
}

GaitSimulation::~GaitSimulation() = default;

void GaitSimulation::build(const ModelDescription& desc, const ReflexControllerParameters& params) {
  try {
    wire(desc, params);
  } catch (const std::out_of_range& e) {  // a name the controller needs is not in the model
    throw InputError(desc.file + ": the reflex controller cannot be wired to this model: " + e.what());
  }
}

void GaitSimulation::wire(const ModelDescription& desc, const ReflexControllerParameters& params) {
  model_ = std::make_unique<MusculoskeletalModel>(desc);
  const ReflexControllerWiring w = wireReflexController(*model_, params);
  for (const LegDescription& L : desc.legs) legSuffixes_.push_back(L.suffix);
  controller_ = std::make_unique<ReflexController>(model_->updForces(), model_->getMatter(), w, params);
  model_->updSystem().realizeTopology();
  model_->setExcitationSource(&controller_->excitationSource());
}

State GaitSimulation::makeInitialState() const {
  State s = model_->defaultState();
  model_->setPose(s, initial_.joints_deg);
  const auto& matter = model_->getMatter();
  // Lift or lower the whole body so the lowest contact point is at the ground.
  model_->getSystem().realize(s, SimTK::Stage::Position);
  const auto& contact = model_->getContact();
  double lowest = 1e30;
  for (int i = 0; i < contact.getNumPoints(); ++i) {
    const auto& p = contact.getPoint(i);
    lowest = std::min(lowest, matter.getMobilizedBody(p.body).findStationLocationInGround(s, p.station_m)[1] -
                                  p.radius_m);
  }
  const std::string ty = "pelvis_ty";
  std::map<std::string, double> lift;
  const auto* cy = model_->getDescription().findCoordinate(ty);
  if (!cy) throw InputError(model_->getDescription().file + ": the walker needs a 'pelvis_ty' coordinate");
  const double ground = model_->getDescription().contact ? model_->getDescription().contact->ground_height_m : 0.0;
  const double current = model_->getCoordinate(ty).angle(matter, s);  // translational: value in m
  // 1 mm below the surface, so the supporting foot starts in contact (sensed and loaded) rather than grazing it.
  model_->getCoordinate(ty).setAngle(matter, s, current + ground - lowest - 1e-3);
  // Forward velocity of every body.
  if (const auto* cx = model_->getDescription().findCoordinate("pelvis_tx")) {
    (void)cx;
    model_->getCoordinate("pelvis_tx").setAngularVelocity(matter, s, initial_.pelvis_vx_mps);
  }
  model_->getSystem().realize(s, SimTK::Stage::Position);
  model_->getContact().resetContactState(s);
  for (const auto& m : model_->getMuscles()) m.setActivation(s, m.getParameters().min_excitation);
  model_->equilibrateMuscles(s);
  controller_->initialize(s);
  return s;
}

std::vector<std::string> GaitSimulation::timeSeriesColumns() const {
  std::vector<std::string> c = {"time_s", "com_x_m", "com_y_m", "com_vx_mps", "trunk_lean_deg"};
  for (const auto& n : model_->getCoordinateNames()) {
    const bool rot = model_->isRotational(n);
    c.push_back(n + (rot ? "_deg" : "_m"));
    c.push_back(n + (rot ? "_vel_deg_per_s" : "_vel_mps"));
  }
  for (const auto& sfx : legSuffixes_) {
    for (const char* j : {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"}) c.push_back(std::string(j) + sfx + "_deg");
    for (const char* j : {"hip", "knee", "ankle"}) {
      c.push_back(std::string(j) + sfx + "_muscle_torque_Nm");
      c.push_back(std::string(j) + sfx + "_limit_torque_Nm");
    }
    c.push_back("grf" + sfx + "_x_N");
    c.push_back("grf" + sfx + "_y_N");
    c.push_back("phase" + sfx);
  }
  for (const auto& m : model_->getMuscles()) {
    const std::string& n = m.getParameters().name;
    for (const char* q : {"_u", "_a", "_F_N", "_lCE_norm", "_vCE_mps", "_metabolic_W"}) c.push_back(n + q);
  }
  return c;
}

double GaitSimulation::muscleTorque(const State& s, const LegDescription& leg, const std::string& joint) const {
  double tau = 0;
  for (const auto& m : model_->getMuscles()) {
    const auto& p = m.getParameters();
    const bool onLeg = p.name.size() >= leg.suffix.size() &&
                       p.name.compare(p.name.size() - leg.suffix.size(), leg.suffix.size(), leg.suffix) == 0;
    if (!onLeg) continue;
    for (std::size_t k = 0; k < p.joints.size(); ++k)
      if (p.joints[k].joint == joint) tau += m.getOutputs(s).joint_torques_Nm[k];  // muscle-set joint names
  }
  return tau;
}

std::vector<double> GaitSimulation::sampleRow(const State& s) const {
  const auto& matter = model_->getMatter();
  std::vector<double> r;
  const SimTK::Vec3 com = model_->getCenterOfMass(s), v = model_->getCenterOfMassVelocity(s);
  r.insert(r.end(), {s.getTime(), com[0], com[1], v[0], controller_->getTrunkLean(s) / kRadPerDeg});
  for (const auto& n : model_->getCoordinateNames()) {
    const bool rot = model_->isRotational(n);
    const auto& c = model_->getCoordinate(n);
    r.push_back(c.angle(matter, s) / (rot ? kRadPerDeg : 1.0));
    r.push_back(c.angularVelocity(matter, s) / (rot ? kRadPerDeg : 1.0));
  }
  const auto& desc = model_->getDescription();
  for (int leg = 0; leg < 2; ++leg) {
    const auto& L = desc.legs[leg];
    const double hip = model_->getCoordinate(L.joints.at("hip")).angle(matter, s);
    const double knee = model_->getCoordinate(L.joints.at("knee")).angle(matter, s);
    const double ankle = model_->getCoordinate(L.joints.at("ankle")).angle(matter, s);
    r.insert(r.end(), {180 - hip / kRadPerDeg, 180 - knee / kRadPerDeg, 90 - ankle / kRadPerDeg});
    for (const char* j : {"hip", "knee", "ankle"}) {
      const std::string coord = L.joints.at(j);
      const double muscle = muscleTorque(s, L, j);
      double limit = 0;
      for (const auto& l : model_->getSoftLimits())
        if (l.getCoordinate().name() == coord) limit += l.getTorque(s);
      r.push_back(muscle);
      r.push_back(limit);
    }
    const SimTK::MobilizedBodyIndex foot = model_->getCoordinate(L.joints.at("ankle")).mobilizedBodyIndex();
    const SimTK::Vec3 grf = model_->getContact().getBodyForce(s, foot);
    r.push_back(grf[0]);
    r.push_back(grf[1]);
    r.push_back(static_cast<double>(controller_->getPhase(s, leg)));
  }
  for (const auto& m : model_->getMuscles()) {
    const auto& o = m.getOutputs(s);
    r.insert(r.end(), {o.excitation, o.activation, o.kin.tendon_force_N, o.kin.normalized_fiber_length,
                       o.kin.fiber_velocity_mps, o.metabolic.total_W});
  }
  return r;
}

SimulationSummary GaitSimulation::run(const SimulationOptions& o, CsvTable* ts) const {
  SimulationSummary sum;
  const auto wall0 = std::chrono::steady_clock::now();
  State s0 = makeInitialState();
  const auto& sys = model_->getSystem();
  sys.realize(s0, SimTK::Stage::Velocity);
  const double com0 = model_->getCenterOfMass(s0)[1];
  const double x0 = model_->getCenterOfMass(s0)[0];
  auto integ = makeIntegrator(o, sys, controller_->maxStepSize());
  SimTK::TimeStepper stepper(sys, *integ);
  stepper.initialize(s0);
  const double chunk = o.record_interval_s > 0 ? o.record_interval_s : o.check_interval_s;
  const int n = static_cast<int>(std::ceil(o.duration_s / chunk - 1e-9));
  std::array<GaitPhase, 2> prev = {controller_->getPhase(s0, 0), controller_->getPhase(s0, 1)};
  std::vector<double> rightTouchdowns;
  if (ts) ts->addRow(sampleRow(integ->getState()));
  const auto& desc = model_->getDescription();
  // The summary of an unstable run describes its last finite state. Only the quantities the summary needs are
  // kept: copying a whole State costs as much as ~20 realizations (callgrind, docs/benchmarks.md).
  struct EndQuantities {
    double time_s = 0, com_x_m = 0, metabolic_energy_J = 0, limit_torque_squared_integral = 0;
  };
  auto endQuantities = [&](const State& st) {
    EndQuantities e;
    e.time_s = st.getTime();
    e.com_x_m = model_->getCenterOfMass(st)[0];
    for (const auto& m : model_->getMuscles()) e.metabolic_energy_J += m.getMetabolicEnergy(st);
    for (const auto& l : model_->getSoftLimits()) e.limit_torque_squared_integral += l.getIntegratedSquaredTorque(st);
    return e;
  };
  EndQuantities lastGood = endQuantities(integ->getState());
  // Sampled statistics for the optimizer's terms (see SimulationSummary).
  const SimTK::MobilizedBody& trunkBody = model_->getBody(desc.gait->trunk_body);  // the model's gait: block
  const SimTK::Vec3 headStation(desc.gait->head_station_m[0], desc.gait->head_station_m[1], desc.gait->head_station_m[2]);
  double sumLean = 0, sumLean2 = 0, sumHead2 = 0, sumTau2 = 0, sumA2 = 0;
  long samples = 0;
  auto accumulate = [&](const State& st) {
    sys.realize(st, SimTK::Stage::Acceleration);
    const double lean = controller_->getTrunkLean(st);
    sumLean += lean;
    sumLean2 += lean * lean;
    sumHead2 += trunkBody.findStationAccelerationInGround(st, headStation).normSqr();
    for (const auto& L : desc.legs)
      for (const char* j : {"hip", "knee", "ankle"}) {
        const double tau = muscleTorque(st, L, j);
        sumTau2 += tau * tau;
      }
    for (const auto& m : model_->getMuscles()) sumA2 += m.getActivation(st) * m.getActivation(st);
    ++samples;
  };
  const std::string fixedStepHint = isFixedStep(o.integrator) ? " (a fixed step too large for a stiff model? try an error-controlled "
                                                "integrator, e.g. see2; docs/benchmarks.md)"
                                              : "";
  for (int k = 1; k <= n; ++k) {
    const double t = std::min(k * chunk, o.duration_s);
    try {
      stepper.stepTo(t);
    } catch (const std::exception& e) {
      sum.status = "unstable";
      sum.reason = std::string("integrator failure at t = ") + std::to_string(integ->getTime()) + " s: " + e.what() +
                   fixedStepHint;
      break;
    }
    const State& s = integ->getState();
    if (!finite(s)) {
      sum.status = "unstable";
      sum.reason = "non-finite state at t = " + std::to_string(s.getTime()) + " s" + fixedStepHint;
      break;
    }
    sys.realize(s, SimTK::Stage::Velocity);
    for (int leg = 0; leg < 2; ++leg) {
      const GaitPhase ph = controller_->getPhase(s, leg);
      if (isStance(ph) && !isStance(prev[leg])) {
        ++sum.steps;
        if (leg == 0) rightTouchdowns.push_back(controller_->getLegState(s, leg).phase_start_time_s);
      }
      prev[leg] = ph;
    }
    lastGood = endQuantities(s);
    accumulate(s);
    if (ts) ts->addRow(sampleRow(s));
    // Fall detection.
    bool fell = model_->getCenterOfMass(s)[1] < o.fall_com_height_fraction * com0;
    for (const auto& L : desc.legs) {
      const auto& shank = model_->getMatter().getMobilizedBody(model_->getCoordinate(L.joints.at("knee")).mobilizedBodyIndex());
      if (shank.getBodyOriginLocation(s)[1] < o.fall_knee_height_m) fell = true;
    }
    if (fell && !sum.fell) {
      sum.fell = true;
      sum.fall_time_s = s.getTime();
      sum.status = "fell";
      sum.reason = "fell at t = " + std::to_string(s.getTime()) + " s";
      if (o.stop_on_fall) break;
    }
  }
  if (sum.status != "unstable") {
    sys.realize(integ->getState(), SimTK::Stage::Velocity);
    lastGood = endQuantities(integ->getState());
  }
  sum.simulated_time_s = lastGood.time_s;
  sum.distance_m = lastGood.com_x_m - x0;
  sum.mean_speed_mps = sum.simulated_time_s > 0 ? sum.distance_m / sum.simulated_time_s : 0;
  sum.metabolic_energy_J = lastGood.metabolic_energy_J;
  const double limitSq = lastGood.limit_torque_squared_integral;
  const MetabolicEnergyModel& met = model_->getMetabolicModel();
  const double mass = model_->getTotalMass();
  sum.basal_energy_J = met.basalRate(mass) * sum.simulated_time_s;
  if (sum.simulated_time_s > 0) {
    sum.mean_metabolic_rate_W = (sum.metabolic_energy_J + sum.basal_energy_J) / sum.simulated_time_s;
    sum.limit_torque_squared_mean = limitSq / sum.simulated_time_s;
  }
  if (samples > 0) {
    sum.trunk_lean_mean_rad = sumLean / samples;
    sum.trunk_lean_squared_mean_rad2 = sumLean2 / samples;
    sum.head_acceleration_squared_mean = sumHead2 / samples;
    sum.muscle_torque_squared_mean = sumTau2 / samples;
    sum.activation_squared_mean = sumA2 / samples;
  }
  sum.cost_of_transport_J_per_kg_m =
      sum.distance_m > 0.01 ? (sum.metabolic_energy_J + sum.basal_energy_J) / (mass * sum.distance_m) : 0.0;
  if (rightTouchdowns.size() >= 2)
    sum.stride_time_s = (rightTouchdowns.back() - rightTouchdowns.front()) / (rightTouchdowns.size() - 1);
  sum.integrator_steps = integ->getNumStepsTaken();
  sum.realizations = integ->getNumRealizations();
  sum.integrator_steps_attempted = integ->getNumStepsAttempted();
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sum.real_time_factor = sum.wall_time_s > 0 ? sum.simulated_time_s / sum.wall_time_s : 0;
  return sum;
}

}  // namespace bioloco
