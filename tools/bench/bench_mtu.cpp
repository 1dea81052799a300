// Benchmarks for docs/benchmarks.md:
//  (1) one MTU evaluation: contraction dynamics (computeContraction) + metabolic rates, per call;
//  (2) realize(Acceleration) of a 31-DOF humanoid-like tree (Free pelvis, Ball lumbar and shoulders, Pin elbows,
//      Gimbal hips, Pin knees, Universal ankles, Pin toes), without and with 16 MTUs (8 GH2010 types per leg).
// Usage: bench_mtu [iterations]   (Release build; run on an idle machine; prints one line per figure)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/Musculotendon.h"
#include "bioloco/muscle/MusculotendonEquilibrium.h"
#include "bioloco/muscle/MusculotendonForce.h"

using namespace SimTK;
using Clock = std::chrono::steady_clock;

namespace {

class ConstantExcitation : public bioloco::ExcitationSource {
 public:
  double getExcitation(const State&, int) const override { return 0.3; }
};

struct Tree {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  Force::Gravity gravity{forces, matter, -YAxis, 9.81};
  std::map<std::string, bioloco::JointCoordinate> coords;
  ConstantExcitation excitation;
  bioloco::MetabolicEnergyModel metabolics;
  std::vector<std::unique_ptr<bioloco::MusculotendonForce>> mtus;

  Body::Rigid body(double m, double r, double l) {
    return Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::cylinderAlongY(r, l / 2)));
  }

  Tree(const bioloco::MuscleSet* set) {
    forces.setNumberOfThreads(1);
    MobilizedBody::Free pelvis(matter.Ground(), Vec3(0, 1, 0), body(11, 0.12, 0.2), Vec3(0));
    MobilizedBody::Ball torso(pelvis, Vec3(0, 0.1, 0), body(35, 0.15, 0.6), Vec3(0, -0.25, 0));
    for (int side = -1; side <= 1; side += 2) {
      const std::string sfx = side < 0 ? "_l" : "_r";
      MobilizedBody::Ball shoulder(torso, Vec3(0, 0.22, 0.18 * side), body(2, 0.04, 0.3), Vec3(0, 0.15, 0));
      MobilizedBody::Pin elbow(shoulder, Vec3(0, -0.15, 0), body(1.5, 0.035, 0.3), Vec3(0, 0.15, 0));
      // Gimbal hip with its first (x) axis turned onto the lateral z axis: q0 = sagittal hip angle.
      const Rotation xToZ(-Pi / 2, YAxis);
      MobilizedBody::Gimbal hip(pelvis, Transform(xToZ, Vec3(0, -0.05, 0.09 * side)), body(8.5, 0.06, 0.45),
                                Transform(xToZ, Vec3(0, 0.2, 0)));
      MobilizedBody::Pin knee(hip, Vec3(0, -0.22, 0), body(3.5, 0.045, 0.43), Vec3(0, 0.2, 0));
      MobilizedBody::Universal ankle(knee, Transform(Rotation(-Pi / 2, YAxis), Vec3(0, -0.22, 0)),
                                     body(1.2, 0.04, 0.2), Transform(Rotation(-Pi / 2, YAxis), Vec3(0)));
      MobilizedBody::Pin toe(ankle, Vec3(0.1, -0.05, 0), body(0.2, 0.02, 0.05), Vec3(0));
      (void)elbow;
      (void)toe;
      coords["hip" + sfx] = bioloco::JointCoordinate("hip" + sfx, hip, 0, Pi, -1);
      coords["knee" + sfx] = bioloco::JointCoordinate("knee" + sfx, knee, 0, Pi, +1);
      coords["ankle" + sfx] = bioloco::JointCoordinate("ankle" + sfx, ankle, 0, Pi / 2, -1);
      if (!set) continue;
      metabolics = bioloco::MetabolicEnergyModel(set->metabolics);
      for (const auto& m : set->muscles) {
        std::vector<bioloco::JointCoordinate> c;
        for (const auto& j : m.joints) c.push_back(coords.at(j.joint + sfx));
        mtus.push_back(std::make_unique<bioloco::MusculotendonForce>(forces, matter, m, set->curves, metabolics, c,
                                                                     &excitation, int(mtus.size())));
      }
    }
    system.realizeTopology();
  }
};

double timeRealize(Tree& t, int n, int* nu) {
  State s = t.system.getDefaultState();
  t.system.realizeModel(s);
  for (auto& [name, c] : t.coords) c.setAngle(t.matter, s, name.rfind("ankle", 0) == 0 ? Pi / 2 : 2.8);
  for (const auto& m : t.mtus) {
    m->setActivation(s, 0.3);
    bioloco::equilibrate(*m, s);
  }
  *nu = s.getNU();
  t.system.realize(s, Stage::Acceleration);
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    s.updQ()[7] += 1e-9;  // invalidate Position and above, as an integrator stage does
    t.system.realize(s, Stage::Acceleration);
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 200000;
  const std::string path = std::string(BIOLOCO_SOURCE_DIR) + "/models/muscles/gh2010.yaml";
  const bioloco::MuscleSet set = bioloco::loadMuscleSet(path);
  const bioloco::MetabolicEnergyModel met(set.metabolics);

  // (1) One MTU evaluation (VAS), inputs varied so nothing is hoisted out of the loop.
  const auto& vas = set.get("VAS");
  double sink = 0;
  const int nEval = n * 10;
  auto t0 = Clock::now();
  for (int i = 0; i < nEval; ++i) {
    const double a = 0.01 + 0.98 * ((i * 7919) % 1000) / 1000.0;
    const auto k = bioloco::computeContraction(vas, set.curves, a, 0.8 + 0.4 * ((i * 104729) % 1000) / 1000.0,
                                               vas.referenceLength() + 0.005);
    bioloco::MetabolicInputs in;
    in.excitation = a;
    in.activation = a;
    in.normalized_fiber_length = k.normalized_fiber_length;
    in.fiber_velocity_mps = k.fiber_velocity_mps;
    in.active_fiber_force_N = k.active_fiber_force_N;
    in.passive_fiber_force_N = k.passive_fiber_force_N;
    in.mtu_force_N = k.tendon_force_N;
    sink += met.rates(in, 2.0, 0.5).total_W;
  }
  const double nsPerEval = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / nEval;
  std::printf("mtu_evaluation_ns %.1f   (computeContraction + MetabolicEnergyModel::rates, %d calls; checksum %.3g)\n",
              nsPerEval, nEval, sink);

  int nu0 = 0, nu1 = 0;
  Tree bare(nullptr);
  const double us0 = timeRealize(bare, n, &nu0);
  Tree withMtus(&set);
  const double us1 = timeRealize(withMtus, n, &nu1);
  std::printf("realize_acceleration_us_without_mtus %.2f   (%d DOF tree, %d realizations)\n", us0, nu0, n);
  std::printf("realize_acceleration_us_with_16_mtus %.2f   (%d DOF tree, %zu MTUs = %zu Z states)\n", us1, nu1,
              withMtus.mtus.size(), withMtus.mtus.size() * 3);
  std::printf("mtu_overhead_us_per_realize %.2f\n", us1 - us0);
  return 0;
}
