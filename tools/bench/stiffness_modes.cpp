// Stiffness analysis of a walker for docs/benchmarks.md ("Stiffness"): simulates MODEL + CONTROLLER (see2, 1e-3)
// to the given instants and prints the fastest eigenmodes of ∂ẏ/∂y there (simulation/StiffnessAnalysis.h) with the
// state components that dominate each. An explicit integrator needs a step h ≲ 2/|λ| for the fastest mode.
// Usage: stiffness_modes MODEL CONTROLLER [t1 t2 ...]   (default times 0.3 0.6 0.9 1.2 s)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/StiffnessAnalysis.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MODEL CONTROLLER [t1 t2 ...]\n", argv[0]);
    return 2;
  }
  std::vector<double> times;
  for (int i = 3; i < argc; ++i) times.push_back(std::atof(argv[i]));
  if (times.empty()) times = {0.3, 0.6, 0.9, 1.2};
  std::sort(times.begin(), times.end());
  const bioloco::GaitSimulation sim(argv[1], argv[2]);
  for (const auto& r : bioloco::analyzeStiffnessAlongWalk(sim, times)) {
    std::printf("t = %.3f s (phases %d %d; steps so far %lld)\n", r.time_s, r.phase[0], r.phase[1], r.integrator_steps);
    for (const auto& m : r.modes) {
      std::printf("  λ = %10.1f %+10.1fi  |λ| = %8.1f 1/s :", m.real_per_s, m.imag_per_s, m.magnitude_per_s);
      for (const auto& [name, w] : m.dominant) std::printf(" %s(%.2f)", name.c_str(), w);
      std::printf("\n");
    }
  }
  return 0;
}
