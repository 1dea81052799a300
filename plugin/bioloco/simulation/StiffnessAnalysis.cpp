#include "bioloco/simulation/StiffnessAnalysis.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

Eigen::VectorXd yDot(const SimTK::System& sys, SimTK::State& s) {
  sys.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& yd = s.getYDot();
  Eigen::VectorXd r(yd.size());
  for (int i = 0; i < yd.size(); ++i) r[i] = yd[i];
  return r;
}

}  // namespace

std::vector<std::string> continuousStateNames(const GaitSimulation& sim, const SimTK::State& state) {
  const auto& model = sim.model();
  const auto& matter = model.getMatter();
  SimTK::State s = state;
  model.getSystem().realize(s, SimTK::Stage::Model);
  std::vector<std::string> names(s.getNY());
  const auto& bodies = model.getDescription().bodies;
  for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const auto& mb = matter.getMobilizedBody(b);
    const std::string body = b - 1 < static_cast<int>(bodies.size()) ? bodies[b - 1].name : "body" + std::to_string(b);
    for (int i = 0; i < mb.getNumQ(s); ++i) names[mb.getFirstQIndex(s) + i] = "q:" + body + "." + std::to_string(i);
    for (int i = 0; i < mb.getNumU(s); ++i)
      names[s.getNQ() + mb.getFirstUIndex(s) + i] = "u:" + body + "." + std::to_string(i);
  }
  // Z components of each MTU, found by perturbing one at a time.
  const int z0 = s.getNQ() + s.getNU();
  for (const auto& m : model.getMuscles()) {
    for (int what = 0; what < 3; ++what) {
      SimTK::State p = s;
      const SimTK::Vector before = p.getZ();
      if (what == 0) m.setActivation(p, m.getActivation(p) + 0.1);
      if (what == 1) m.setNormalizedFiberLength(p, m.getNormalizedFiberLength(p) + 0.1);
      if (what == 2) m.setMetabolicEnergy(p, m.getMetabolicEnergy(p) + 1);
      for (int i = 0; i < p.getNZ(); ++i)
        if (p.getZ()[i] != before[i])
          names[z0 + i] = std::string(what == 0 ? "a:" : what == 1 ? "lce:" : "E:") + m.getParameters().name;
    }
  }
  for (int i = 0; i < s.getNY(); ++i)
    if (names[i].empty()) names[i] = "z" + std::to_string(i - z0);
  return names;
}

std::vector<StiffnessMode> analyzeStiffness(const SimTK::System& sys, const SimTK::State& state,
                                            const std::vector<std::string>& names, const StiffnessAnalysisOptions& o) {
  const int n = state.getNY();
  Eigen::MatrixXd J(n, n);
  for (int j = 0; j < n; ++j) {
    const double y = state.getY()[j];
    const double h = o.relative_step * std::max(1.0, std::abs(y));
    SimTK::State p = state, m = state;
    p.updY()[j] = y + h;
    m.updY()[j] = y - h;
    J.col(j) = (yDot(sys, p) - yDot(sys, m)) / (2 * h);
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(J);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(es.eigenvalues()[a]) > std::abs(es.eigenvalues()[b]); });
  std::vector<StiffnessMode> modes;
  for (int k = 0; k < std::min(o.num_modes, n); ++k) {
    const int i = order[k];
    StiffnessMode mode;
    mode.real_per_s = es.eigenvalues()[i].real();
    mode.imag_per_s = es.eigenvalues()[i].imag();
    mode.magnitude_per_s = std::abs(es.eigenvalues()[i]);
    const Eigen::VectorXcd v = es.eigenvectors().col(i);
    std::vector<int> comp(n);
    std::iota(comp.begin(), comp.end(), 0);
    std::sort(comp.begin(), comp.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
    for (int c = 0; c < std::min(o.num_dominant, n); ++c) {
      const std::string name = comp[c] < static_cast<int>(names.size()) ? names[comp[c]] : "y" + std::to_string(comp[c]);
      mode.dominant.emplace_back(name, std::abs(v[comp[c]]) / std::abs(v[comp[0]]));
    }
    modes.push_back(mode);
  }
  return modes;
}

std::vector<StiffnessAtInstant> analyzeStiffnessAlongWalk(const GaitSimulation& sim, std::vector<double> times,
                                                          const StiffnessAnalysisOptions& options) {
  std::sort(times.begin(), times.end());
  const SimTK::System& sys = sim.model().getSystem();
  const SimTK::State s0 = sim.makeInitialState();
  const auto names = continuousStateNames(sim, s0);
  SimTK::SemiExplicitEuler2Integrator integ(sys);
  integ.setAccuracy(1e-3);
  integ.setMaximumStepSize(std::min(1.0, sim.controllers().maxStepSize()));
  integ.setAllowInterpolation(false);
  SimTK::TimeStepper stepper(sys, integ);
  stepper.initialize(s0);
  std::vector<StiffnessAtInstant> out;
  for (double t : times) {
    stepper.stepTo(t);
    const SimTK::State& s = integ.getState();
    StiffnessAtInstant r;
    r.time_s = s.getTime();
    if (const GaitPhaseSource* phases = sim.controllers().gaitPhases())
      for (int leg = 0; leg < 2 && leg < phases->numLegs(); ++leg) r.phase[leg] = static_cast<int>(phases->phase(s, leg));
    r.integrator_steps = integ.getNumStepsTaken();
    r.modes = analyzeStiffness(sys, s, names, options);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace bioloco
