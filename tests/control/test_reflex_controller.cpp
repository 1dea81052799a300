// The reflex controller as a Simbody component: parameter files, delayed force feedback, phase logic.
#include <gtest/gtest.h>

#include <fstream>

#include "../muscle/LegRig.h"
#include "bioloco/control/ReflexController.h"
#include "bioloco/control/ReflexControllerWiring.h"
#include "bioloco/io/InputError.h"
#include "bioloco/muscle/MusculotendonEquilibrium.h"

namespace bioloco {
namespace {

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(ReflexControllerParameters, ShippedGh2010FileLoadsWithPaperNames) {
  const auto p = loadReflexControllerParameters(test::modelPath("models/controllers/gh2010_walk.yaml"));
  EXPECT_EQ(p.G_SOL, 1.2);
  EXPECT_EQ(p.G_SOL_TA, 0.4);
  EXPECT_EQ(*p.p.find("VAS"), 0.08);
  EXPECT_EQ(*p.s.find("GLU"), 0.25);
  EXPECT_EQ(p.p.entries().size(), 8u);
  EXPECT_EQ(p.p.entries()[0].muscle, "SOL");  // file order
  EXPECT_NEAR(p.trunk_HFL.target_rad, 6 * M_PI / 180, 1e-12);
  EXPECT_EQ(p.delay_ankle_s, 0.020);
  EXPECT_EQ(p.G_HAM_HFL, 4.0);
}

TEST(ReflexControllerParameters, UnknownMuscleNameIsReportedAtItsPlaceWhenWired) {
  // A controller file is read without its model: the names of its per-muscle maps are checked against the
  // model's muscle set when the controller is wired to it.
  std::string text = read(test::modelPath("models/controllers/gh2010_walk.yaml"));
  const auto pos = text.find("SOL: 0.01, TA: 0.01, GAS: 0.01, VAS: 0.08");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 3, "SOLX");
  const ReflexControllerParameters p = parseReflexControllerParameters(text, "ctrl.yaml");
  const ModelDescription model = loadModelDescription(test::modelPath("models/gh2010_walker.yaml"));
  try {
    checkReflexControllerFits(model, p);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ctrl.yaml:23:"), std::string::npos) << m;  // the value's line and column
    EXPECT_NE(m.find("key 'stance.p.SOLX'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'SOL'"), std::string::npos) << m;
    EXPECT_NE(m.find("known: SOL, TA, GAS, VAS, HAM, GLU, HFL, RF"), std::string::npos) << m;  // muscle-set order
  }
}

TEST(ReflexControllerParameters, MissingPerMuscleValuesNameTheMapAndTheMuscle) {
  const ModelDescription model = loadModelDescription(test::modelPath("models/gh2010_walker.yaml"));
  std::string text = read(test::modelPath("models/controllers/gh2010_walk.yaml"));
  const auto pos = text.find(", RF: 0.01, GLU: 0.01, HFL: 0.01}");  // swing.q
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 10, "");
  try {
    checkReflexControllerFits(model, parseReflexControllerParameters(text, "ctrl.yaml"));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ctrl.yaml:40:"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'swing.q': no value for muscle 'RF'"), std::string::npos) << m;
  }
  text = read(test::modelPath("models/controllers/gh2010_walk.yaml"));
  text.replace(text.find("s: {VAS: 0.0, RF: 0.0, "), 23, "s: {VAS: 0.0, ");
  try {
    checkReflexControllerFits(model, parseReflexControllerParameters(text, "ctrl.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'stance.s': no value for muscle 'RF'"), std::string::npos) << e.what();
  }
}

/** Two test legs hanging from a fixed pelvis; the "ground" is set high so both feet sense contact (stance). The
 *  right knee is driven by a prescribed motion so muscle forces change in time. */
struct TwoLegRig {
  MuscleSet set = loadMuscleSet(test::modelPath("models/muscles/gh2010.yaml"));
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  MetabolicEnergyModel met{set.metabolics};
  struct Leg {
    SimTK::MobilizedBody::Pin thigh, shank, foot;
    std::map<std::string, JointCoordinate> c;
  } legs[2];
  SimTK::MobilizedBody::Weld trunk;
  class Forward : public ExcitationSource {
   public:
    const ExcitationSource* target = nullptr;
    double getExcitation(const SimTK::State& s, int ch) const override { return target->getExcitation(s, ch); }
  } forward;
  std::vector<std::unique_ptr<MusculotendonForce>> mtus;
  std::unique_ptr<ReflexController> controller;

  explicit TwoLegRig(double groundHeight) {
    forces.setNumberOfThreads(1);
    SimTK::Body::Rigid seg(SimTK::MassProperties(3.0, SimTK::Vec3(0, -0.25, 0),
                                                 SimTK::UnitInertia::cylinderAlongY(0.04, 0.25).shiftFromCentroid(SimTK::Vec3(0, -0.25, 0))));
    SimTK::Body::Rigid trunkBody(SimTK::MassProperties(50, SimTK::Vec3(0, 0.35, 0),
                                                       SimTK::UnitInertia::brick(0.1, 0.35, 0.1).shiftFromCentroid(SimTK::Vec3(0, 0.35, 0))));
    trunk = SimTK::MobilizedBody::Weld(matter.Ground(), SimTK::Vec3(0, 1.2, 0), trunkBody, SimTK::Vec3(0));
    ReflexControllerWiring w;
    w.trunk_body = w.trunk_base_body = trunk.getMobilizedBodyIndex();
    w.trunk_com_station = SimTK::Vec3(0, 0.35, 0);
    w.leg_length_m = 1.0;
    w.ground_height_m = groundHeight;
    for (int l = 0; l < 2; ++l) {
      Leg& L = legs[l];
      L.thigh = SimTK::MobilizedBody::Pin(trunk, SimTK::Vec3(0), seg, SimTK::Vec3(0));
      L.shank = SimTK::MobilizedBody::Pin(L.thigh, SimTK::Vec3(0, -0.5, 0), seg, SimTK::Vec3(0));
      L.foot = SimTK::MobilizedBody::Pin(L.shank, SimTK::Vec3(0, -0.5, 0), seg, SimTK::Vec3(0));
      L.c["hip"] = JointCoordinate("hip", L.thigh, 0, SimTK::Pi, -1);
      L.c["knee"] = JointCoordinate("knee", L.shank, 0, SimTK::Pi, +1);
      L.c["ankle"] = JointCoordinate("ankle", L.foot, 0, SimTK::Pi / 2, -1);
      ReflexLegWiring& lw = w.legs[l];
      for (const auto& m : set.muscles) {  // channels 0-7 right, 8-15 left, muscle-set order
        std::vector<JointCoordinate> c;
        for (const auto& j : m.joints) c.push_back(L.c.at(j.joint));
        const int channel = static_cast<int>(mtus.size());
        mtus.push_back(std::make_unique<MusculotendonForce>(forces, matter, m, set.curves, met, c, &forward, channel));
        lw.mtus.push_back(mtus.back().get());
        lw.channels.push_back(channel);
        lw.types.push_back(m.name);
      }
      lw.resolveRoles();
      lw.hip = L.c["hip"];
      lw.knee = L.c["knee"];
      lw.ankle = L.c["ankle"];
      lw.ankle_body = L.foot.getMobilizedBodyIndex();
      lw.contact_stations = {{L.foot.getMobilizedBodyIndex(), SimTK::Vec3(0.15, 0, 0), 0.0}};
    }
    const auto p = loadReflexControllerParameters(test::modelPath("models/controllers/gh2010_walk.yaml"));
    controller = std::make_unique<ReflexController>(forces, matter, w, p);
    forward.target = &controller->excitationSource();
    // Drive the right knee: φ = 150° + 20° sin(2π·2t).
    SimTK::Motion::Sinusoid(legs[0].shank, SimTK::Motion::Position, 20 * SimTK::Pi / 180, 2 * SimTK::Pi * 2,
                            -30 * SimTK::Pi / 180 + 0.0);
    system.realizeTopology();
  }

  /** The MTU of muscle-set type `type` on `leg`. */
  const MusculotendonForce& mtu(int leg, const std::string& type) const {
    for (std::size_t k = 0; k < set.muscles.size(); ++k)
      if (set.muscles[k].name == type) return *mtus[leg * set.muscles.size() + k];
    throw std::out_of_range(type);
  }
  double u(const SimTK::State& s, int leg, ReflexRole role) const {
    return controller->getExcitations(s)[controller->excitationIndex(leg, role)];
  }

  SimTK::State initialState() {
    SimTK::State s = system.getDefaultState();
    system.realizeModel(s);
    for (auto& L : legs) {
      L.c["hip"].setAngle(matter, s, 160 * SimTK::Pi / 180);
      L.c["knee"].setAngle(matter, s, 150 * SimTK::Pi / 180);
      L.c["ankle"].setAngle(matter, s, 95 * SimTK::Pi / 180);
    }
    for (auto& m : mtus) {
      m->setActivation(s, 0.05);
      equilibrate(*m, s);
    }
    controller->initialize(s);
    return s;
  }
};

struct Trace {
  std::vector<double> t, fSol, uSol, fGas, uGas;
};

Trace run(TwoLegRig& rig, double maxStep, double accuracy) {
  SimTK::State s = rig.initialState();
  SimTK::RungeKuttaMersonIntegrator integ(rig.system);
  integ.setAccuracy(accuracy);
  integ.setMaximumStepSize(std::min(maxStep, rig.controller->maxStepSize()));
  integ.setAllowInterpolation(false);
  SimTK::TimeStepper ts(rig.system, integ);
  ts.initialize(s);
  Trace tr;
  const auto& sol = rig.mtu(0, "SOL");
  const auto& gas = rig.mtu(0, "GAS");
  for (int k = 1; k <= 600; ++k) {  // record every 1 ms
    ts.stepTo(k * 1e-3);
    const SimTK::State& st = integ.getState();
    rig.system.realize(st, SimTK::Stage::Velocity);
    tr.t.push_back(st.getTime());
    tr.fSol.push_back(sol.getTendonForce(st) / sol.getParameters().max_isometric_force_N);
    tr.uSol.push_back(rig.u(st, 0, ReflexRole::SOL));
    tr.fGas.push_back(gas.getTendonForce(st) / gas.getParameters().max_isometric_force_N);
    tr.uGas.push_back(rig.u(st, 0, ReflexRole::GAS));
  }
  return tr;
}

double interp(const std::vector<double>& t, const std::vector<double>& y, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const std::size_t i = it - t.begin();
  return y[i - 1] + (y[i] - y[i - 1]) * (x - t[i - 1]) / (t[i] - t[i - 1]);
}

TEST(ReflexController, StanceForceFeedbackUsesTheForce20msEarlier) {
  TwoLegRig rig(10.0);  // both feet "in contact": stance laws
  const Trace tr = run(rig, 1e-3, 1e-6);
  const auto& p = rig.controller->getParameters();
  double worstSol = 0, worstGas = 0, range = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.t[i] < 0.05) continue;
    const double expectedSol = *p.p.find("SOL") + p.G_SOL * interp(tr.t, tr.fSol, tr.t[i] - 0.020);
    const double expectedGas = *p.p.find("GAS") + p.G_GAS * interp(tr.t, tr.fGas, tr.t[i] - 0.020);
    worstSol = std::max(worstSol, std::abs(tr.uSol[i] - expectedSol));
    worstGas = std::max(worstGas, std::abs(tr.uGas[i] - expectedGas));
    range = std::max(range, tr.fGas[i]);
  }
  EXPECT_GT(range, 0.05);        // the prescribed knee motion does load GAS
  EXPECT_LT(worstSol, 2e-4);     // interpolation error only
  EXPECT_LT(worstGas, 2e-4);
  EXPECT_EQ(rig.controller->getParameters().name, "gh2010_walk");
}

TEST(ReflexController, DelayedFeedbackDoesNotDependOnTheIntegratorStep) {
  TwoLegRig a(10.0), b(10.0);
  const Trace fine = run(a, 2e-4, 1e-7);
  const Trace coarse = run(b, 5e-3, 1e-4);
  double worst = 0;
  for (double t = 0.05; t < 0.6; t += 0.01)
    worst = std::max(worst, std::abs(interp(fine.t, fine.uGas, t) - interp(coarse.t, coarse.uGas, t)));
  EXPECT_LT(worst, 2e-3);
}

TEST(ReflexController, SameRunTwiceIsBitIdentical) {
  TwoLegRig a(10.0), b(10.0);
  const Trace x = run(a, 2e-3, 1e-4), y = run(b, 2e-3, 1e-4);
  ASSERT_EQ(x.t.size(), y.t.size());
  for (std::size_t i = 0; i < x.t.size(); ++i) ASSERT_EQ(x.uGas[i], y.uGas[i]);
}

TEST(ReflexController, FeetInTheAirAreInSwingAndUseSwingLaws) {
  TwoLegRig rig(-10.0);  // ground far below: no contact
  SimTK::State s = rig.initialState();
  EXPECT_EQ(rig.controller->getPhase(s, 0), GaitPhase::Swing);
  EXPECT_EQ(rig.controller->getPhase(s, 1), GaitPhase::Swing);
  rig.system.realize(s, SimTK::Stage::Velocity);
  const auto& p = rig.controller->getParameters();
  EXPECT_DOUBLE_EQ(rig.u(s, 1, ReflexRole::SOL), *p.q.find("SOL"));
  const double fHam = rig.mtu(1, "HAM").getTendonForce(s) / rig.set.get("HAM").max_isometric_force_N;
  EXPECT_NEAR(rig.u(s, 1, ReflexRole::HAM), *p.q.find("HAM") + p.G_HAM * fHam, 1e-12);
  // Every MTU's excitation is reachable by its model channel, and the controller's order follows the wiring.
  for (int ch = 0; ch < 16; ++ch)
    EXPECT_EQ(rig.controller->excitationSource().getExcitation(s, ch),
              rig.controller->getExcitations(s)[(ch / 8) * kMaxReflexMtusPerLeg + ch % 8]);
}

/** Right-foot contact sensor and phase, sampled every 1 ms for 1.2 s. */
std::vector<std::pair<bool, GaitPhase>> contactAndPhase(TwoLegRig& rig, std::vector<double>* heights = nullptr) {
  SimTK::State s = rig.initialState();
  SimTK::RungeKuttaMersonIntegrator integ(rig.system);
  integ.setAccuracy(1e-6);
  integ.setMaximumStepSize(5e-4);
  integ.setAllowInterpolation(false);
  SimTK::TimeStepper ts(rig.system, integ);
  ts.initialize(s);
  std::vector<std::pair<bool, GaitPhase>> out;
  for (int k = 1; k <= 1200; ++k) {
    ts.stepTo(k * 1e-3);
    const SimTK::State& st = integ.getState();
    rig.system.realize(st, SimTK::Stage::Position);
    out.emplace_back(rig.controller->isFootInContact(st, 0), rig.controller->getPhase(st, 0));
    if (heights)
      heights->push_back(rig.legs[0].foot.findStationLocationInGround(st, SimTK::Vec3(0.15, 0, 0))[1]);
  }
  return out;
}

TEST(ReflexController, PhaseFollowsContactAfterTheContactDelay) {
  // First find the range of heights the right foot sweeps under the prescribed knee motion, then put the
  // ground in the middle of it so the foot touches down and lifts off.
  std::vector<double> h;
  {
    TwoLegRig probe(-10.0);
    contactAndPhase(probe, &h);
  }
  const double lo = *std::min_element(h.begin(), h.end()), hi = *std::max_element(h.begin(), h.end());
  ASSERT_GT(hi - lo, 0.02);
  TwoLegRig rig(0.5 * (lo + hi));
  const auto cp = contactAndPhase(rig);
  int changes = 0;
  for (std::size_t k = 20; k < cp.size(); ++k) {
    if (cp[k].first == cp[k - 1].first) continue;
    // The sensor changed between samples k−1 and k (ms); the phase must follow 10 ms later (±1 ms sampling).
    const bool stance = cp[k].first;
    std::size_t j = k;
    while (j < cp.size() && isStance(cp[j].second) != stance) ++j;
    if (j == cp.size() || j + 1 >= cp.size() || k + 12 >= cp.size()) break;
    EXPECT_GE(static_cast<int>(j - k), 9) << "at " << k << " ms";
    EXPECT_LE(static_cast<int>(j - k), 11) << "at " << k << " ms";
    ++changes;
  }
  EXPECT_GE(changes, 2);  // at least one touchdown and one lift-off
}

}  // namespace
}  // namespace bioloco
