// The simulation step allocates no memory in bioloco's code (issue: simulation speed, "no allocation on the step
// path"): after a warm-up second, one more simulated second of the 2D walker and of the 3D humanoid (1200 fixed
// steps each: every force element, the controllers, their delay lines and the phase machine) makes exactly as many
// calls to operator new as a bare Simbody pendulum stepped by the same integrator. Simbody's own integrator
// allocates (Simbody 3.7's SemiExplicitEulerIntegrator: 59 times per step, in attemptDAEStep,
// saveTimeAndStateAsPrevious and projectQ, whatever the model); bioloco's force elements and controllers add none.
// Counted with a replacement of the global operator new for this test binary (active only while a test counts).
// BIOLOCO_ALLOC_TRACE=1 also attributes every allocation by its call stack (backtrace + dladdr: an allocation
// whose stack passes through libbioloco is bioloco's) and fails on any; slow (~1 ms per allocation with VTK's
// hundred libraries loaded), so it is a diagnosis, not the default.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <execinfo.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "../support/TestFiles.h"
#include "bioloco/simulation/GaitSimulation.h"
#include "bioloco/simulation/IntegratorFactory.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0}, g_fromBioloco{0};
const void* g_biolocoBase = nullptr;  // load address of libbioloco

void count() {
  g_counting = false;  // backtrace and dladdr must not count themselves
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* frames[16];  // bioloco code that allocates is a few frames above operator new
  const int n = backtrace(frames, 16);
  for (int k = 1; k < n; ++k) {
    Dl_info info;
    if (dladdr(frames[k], &info) && info.dli_fbase == g_biolocoBase) {
      g_fromBioloco.fetch_add(1, std::memory_order_relaxed);
      break;
    }
  }
  g_counting = true;
}
}  // namespace

bool g_trace = false;

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) {
    if (g_trace) count();
    else g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace bioloco {
namespace {

struct Allocations {
  long total = 0, from_bioloco = 0;
};

/** Allocations while stepping `sys` from t = 1 s to t = 2 s at the default fixed step (1/1200 s, semi-explicit
 *  Euler), in chunks of 0.01 s as GaitSimulation::run steps (its default check interval). */
Allocations allocationsOfOneSecond(const SimTK::MultibodySystem& sys, const SimTK::State& s0, double max_step_s,
                                   const std::string& what) {
  Dl_info self;
  if (!dladdr(reinterpret_cast<const void*>(&makeIntegrator), &self)) ADD_FAILURE() << "dladdr failed";
  g_biolocoBase = self.dli_fbase;
  g_trace = std::getenv("BIOLOCO_ALLOC_TRACE") != nullptr;
  SimulationOptions o;  // the defaults of bioloco simulate
  auto integ = makeIntegrator(o, sys, max_step_s);
  SimTK::TimeStepper stepper(sys, *integ);
  stepper.initialize(s0);
  const double chunk = 0.01;
  for (int k = 1; k <= 100; ++k) stepper.stepTo(k * chunk);  // warm-up: caches, buffers, phases
  void* warm[4];
  backtrace(warm, 4);  // its first call loads libgcc's unwinder
  const int steps0 = integ->getNumStepsTaken();
  g_allocations = 0;
  g_fromBioloco = 0;
  g_counting = true;
  for (int k = 101; k <= 200; ++k) stepper.stepTo(k * chunk);
  g_counting = false;
  EXPECT_NEAR(integ->getTime(), 2.0, 1e-9);
  const Allocations a{g_allocations.load(), g_fromBioloco.load()};
  std::printf("[allocations] %s: %ld in 1 s (%d steps)%s\n", what.c_str(), a.total, integ->getNumStepsTaken() - steps0,
              g_trace ? (", " + std::to_string(a.from_bioloco) + " of them from bioloco's code").c_str() : "");
  return a;
}

Allocations allocationsOfOneSecond(const std::string& model, const std::string& controller) {
  const GaitSimulation sim(test::sourcePath(model), test::sourcePath(controller));
  return allocationsOfOneSecond(sim.model().getSystem(), sim.makeInitialState(), sim.controllers().maxStepSize(),
                                model);
}

/** A plain Simbody force element with auxiliary (Z) states, as bioloco's MTUs have: the integrator's work on z. */
class ZStates : public SimTK::Force::Custom::Implementation {
 public:
  explicit ZStates(const SimTK::GeneralForceSubsystem& forces) : forces_(forces) {}
  void realizeTopology(SimTK::State& s) const override { z_ = forces_.allocateZ(s, SimTK::Vector(3, 1.0)); }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    for (int k = 0; k < 3; ++k) forces_.updZDot(s)[z_ + k] = -forces_.getZ(s)[z_ + k];
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  mutable SimTK::ZIndex z_;
};

/** The same integrator on a pendulum of plain Simbody elements (and Z states): what Simbody allocates by itself. */
Allocations allocationsOfABarePendulum() {
  SimTK::MultibodySystem sys;
  SimTK::SimbodyMatterSubsystem matter(sys);
  SimTK::GeneralForceSubsystem forces(sys);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::YAxis, 9.81);
  SimTK::MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(),
                                     SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                     SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  SimTK::Force::Custom zStates(forces, new ZStates(forces));
  SimTK::State s = sys.realizeTopology();
  pendulum.setOneQ(s, 0, 0.5);
  return allocationsOfOneSecond(sys, s, SimTK::Infinity, "a bare Simbody pendulum");
}

TEST(StepAllocations, TheWalkerAllocatesNoMoreThanSimbodysIntegratorAlone) {
  const Allocations bare = allocationsOfABarePendulum();
  const Allocations a = allocationsOfOneSecond("models/gh2010_walker.yaml", "models/controllers/walk_1.25_default.yaml");
  EXPECT_GT(bare.total, 0);  // the counter works
  EXPECT_EQ(a.total, bare.total);
  EXPECT_EQ(a.from_bioloco, 0);
}

TEST(StepAllocations, TheHumanoidAllocatesNoMoreThanSimbodysIntegratorAlone) {
  const Allocations bare = allocationsOfABarePendulum();
  const Allocations a =
      allocationsOfOneSecond("models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25_stage4.yaml");
  EXPECT_EQ(a.total, bare.total);
  EXPECT_EQ(a.from_bioloco, 0);
}

}  // namespace
}  // namespace bioloco
