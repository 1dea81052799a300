// Stiffness analysis of a walker for docs/benchmarks.md: simulates MODEL + CONTROLLER to a few instants, takes
// the Jacobian ∂ẏ/∂y of the continuous state y = (q, u, z) by central differences (discrete states held), and
// prints the eigenvalues with the largest magnitude and the state components that dominate each mode. An
// explicit integrator needs a step h ≲ 2–3/|λ| for the fastest mode, so this says which element sets the step.
// Usage: stiffness_modes MODEL CONTROLLER [t1 t2 ...]   (default times 0.3 0.6 0.9 1.2 s)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "bioloco/simulation/GaitSimulation.h"

using SimTK::State;
using SimTK::System;
using SimTK::Vector;
using SimTK::Stage;
using SimTK::MobilizedBodyIndex;

namespace {

std::vector<std::string> stateNames(const bioloco::GaitSimulation& sim, State s) {
  const auto& model = sim.model();
  const auto& matter = model.getMatter();
  std::vector<std::string> names(s.getNY());
  for (MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const auto& mb = matter.getMobilizedBody(b);
    for (int i = 0; i < mb.getNumQ(s); ++i)
      names[mb.getFirstQIndex(s) + i] = "q:" + model.getDescription().bodies[b - 1].name + "." + std::to_string(i);
    for (int i = 0; i < mb.getNumU(s); ++i)
      names[s.getNQ() + mb.getFirstUIndex(s) + i] =
          "u:" + model.getDescription().bodies[b - 1].name + "." + std::to_string(i);
  }
  const int z0 = s.getNQ() + s.getNU();
  for (const auto& m : model.getMuscles()) {
    for (int what = 0; what < 3; ++what) {
      State p = s;
      const Vector before = p.getZ();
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

Eigen::VectorXd yDot(const System& sys, State& s) {
  sys.realize(s, Stage::Acceleration);
  const Vector& yd = s.getYDot();
  Eigen::VectorXd r(yd.size());
  for (int i = 0; i < yd.size(); ++i) r[i] = yd[i];
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MODEL CONTROLLER [t1 t2 ...]\n", argv[0]);
    return 2;
  }
  std::vector<double> times;
  for (int i = 3; i < argc; ++i) times.push_back(std::atof(argv[i]));
  if (times.empty()) times = {0.3, 0.6, 0.9, 1.2};
  std::sort(times.begin(), times.end());
  bioloco::GaitSimulation sim(argv[1], argv[2]);
  const System& sys = sim.model().getSystem();
  State s0 = sim.makeInitialState();
  const auto names = stateNames(sim, s0);
  SimTK::SemiExplicitEuler2Integrator integ(sys);
  integ.setAccuracy(1e-3);
  integ.setMaximumStepSize(sim.controller().maxStepSize());
  integ.setAllowInterpolation(false);
  SimTK::TimeStepper stepper(sys, integ);
  stepper.initialize(s0);
  for (double t : times) {
    stepper.stepTo(t);
    State s = integ.getState();
    const int n = s.getNY();
    Eigen::MatrixXd J(n, n);
    for (int j = 0; j < n; ++j) {
      const double y = s.getY()[j];
      const double h = 1e-7 * std::max(1.0, std::abs(y));
      State p = s, m = s;
      p.updY()[j] = y + h;
      m.updY()[j] = y - h;
      J.col(j) = (yDot(sys, p) - yDot(sys, m)) / (2 * h);
    }
    Eigen::EigenSolver<Eigen::MatrixXd> es(J);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::abs(es.eigenvalues()[a]) > std::abs(es.eigenvalues()[b]); });
    std::printf("t = %.3f s (phases %d %d; steps so far %lld)\n", s.getTime(),
                static_cast<int>(sim.controller().getPhase(s, 0)), static_cast<int>(sim.controller().getPhase(s, 1)),
                static_cast<long long>(integ.getNumStepsTaken()));
    for (int k = 0; k < 8; ++k) {
      const int i = order[k];
      const auto lam = es.eigenvalues()[i];
      const Eigen::VectorXcd v = es.eigenvectors().col(i);
      std::vector<int> comp(n);
      for (int c = 0; c < n; ++c) comp[c] = c;
      std::sort(comp.begin(), comp.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
      std::printf("  λ = %10.1f %+10.1fi  |λ| = %8.1f 1/s :", lam.real(), lam.imag(), std::abs(lam));
      for (int c = 0; c < 4; ++c) std::printf(" %s(%.2f)", names[comp[c]].c_str(), std::abs(v[comp[c]]) / std::abs(v[comp[0]]));
      std::printf("\n");
    }
  }
  return 0;
}
