// Links an installed bioloco and uses its public API: the GH2010 force-length curve and the muscle mass.
#include <cmath>
#include <cstdio>

#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MuscleCurves.h"

int main() {
  bioloco::MuscleCurveParameters curves;
  const double fl = bioloco::forceLength(curves, 1.0);
  bioloco::MetabolicEnergyModel met;
  const double mass = met.muscleMass(4000, 0.04);
  if (std::abs(fl - 1.0) > 1e-12 || std::abs(mass - 0.678208) > 1e-5) {
    std::printf("consumer failed: fl=%g mass=%g\n", fl, mass);
    return 1;
  }
  std::printf("consumer ok: f_L(1) = %g, SOL mass = %.4f kg\n", fl, mass);
  return 0;
}
