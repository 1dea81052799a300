#include "bioloco/muscle/MusculotendonExperiments.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "bioloco/io/AtomicFile.h"

#include "bioloco/muscle/MusculotendonBench.h"
#include "bioloco/muscle/MusculotendonEquilibrium.h"

namespace bioloco {
namespace {

/** A piecewise-constant function of time: value `high` on [t0, t1), `low` elsewhere. */
class PulseFunction : public SimTK::Function {
 public:
  PulseFunction(double low, double high, double t0, double t1) : low_(low), high_(high), t0_(t0), t1_(t1) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return (x[0] >= t0_ && x[0] < t1_) ? high_ : low_; }
  SimTK::Real calcDerivative(const SimTK::Array_<int>&, const SimTK::Vector&) const override { return 0; }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 0; }

 private:
  double low_, high_, t0_, t1_;
};

IsometricSample sample(const MusculotendonForce& mtu, const SimTK::State& s) {
  const MusculotendonOutputs& o = mtu.getOutputs(s);
  return {s.getTime(), o.excitation, o.activation, o.kin.normalized_fiber_length, o.kin.tendon_force_N,
          o.metabolic.total_W};
}

/** Runs an isometric experiment; the integrator is restarted at each discontinuity in `breaks`. */
std::vector<IsometricSample> runIsometric(MusculotendonBench& bench, SimTK::State s, double duration,
                                          std::vector<double> breaks, const ExperimentOptions& o) {
  SimTK::RungeKuttaMersonIntegrator integ(bench.system());
  integ.setAccuracy(o.accuracy);
  integ.setMaximumStepSize(o.sample_interval_s);
  SimTK::TimeStepper ts(bench.system(), integ);
  ts.initialize(s);
  std::vector<IsometricSample> out;
  std::sort(breaks.begin(), breaks.end());
  std::size_t nextBreak = 0;
  const int n = static_cast<int>(std::round(duration / o.sample_interval_s));
  bench.system().realize(integ.getState(), SimTK::Stage::Velocity);
  out.push_back(sample(bench.mtu(), integ.getState()));
  for (int i = 1; i <= n; ++i) {
    const double t = i * o.sample_interval_s;
    while (nextBreak < breaks.size() && breaks[nextBreak] <= t) {
      // Step exactly to the discontinuity, then restart so no step straddles it.
      if (breaks[nextBreak] > integ.getTime()) ts.stepTo(breaks[nextBreak]);
      SimTK::State copy = integ.getState();
      ts.initialize(copy);
      ++nextBreak;
    }
    ts.stepTo(t);
    bench.system().realize(integ.getState(), SimTK::Stage::Velocity);
    out.push_back(sample(bench.mtu(), integ.getState()));
  }
  return out;
}

double staticFiberForce(const MuscleCurveParameters& c, double a, double l) {
  return a * forceLength(c, l) + parallelElastic(c, l) - bufferElastic(c, l);
}

}  // namespace

double mtuLengthForFiberLength(const MusculotendonParameters& m, const MuscleCurveParameters& c, double a,
                               double l) {
  const double target = staticFiberForce(c, a, l);
  double lo = 0.0, hi = 1.0;  // tendon strain bracket
  if (target > 0)
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (seriesElastic(c, mid) < target ? lo : hi) = mid;
    }
  return l * m.optimal_fiber_length_m + m.tendon_slack_length_m * (1.0 + 0.5 * (lo + hi));
}

StepResponse runActivationStep(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                               const MetabolicEnergyModelOptions& met, double lMTU, double tStep, double duration,
                               const ExperimentOptions& o) {
  MusculotendonBench bench(m, c, met, lMTU);
  bench.excitation().setFunction(0, new PulseFunction(m.min_excitation, 1.0, tStep, 1e30));
  SimTK::State s = bench.initialState();
  bench.mtu().setActivation(s, m.min_excitation);
  equilibrate(bench.mtu(), s);
  StepResponse r;
  r.samples = runIsometric(bench, s, duration, {tStep}, o);
  const double target = m.min_excitation + (1.0 - std::exp(-1.0)) * (1.0 - m.min_excitation);
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const auto &p = r.samples[i - 1], &q = r.samples[i];
    if (p.activation < target && q.activation >= target) {
      const double f = (target - p.activation) / (q.activation - p.activation);
      r.time_to_63_percent_s = p.time_s + f * (q.time_s - p.time_s) - tStep;
      break;
    }
  }
  return r;
}

TwitchResult runTwitch(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                       const MetabolicEnergyModelOptions& met, double pulse, double duration,
                       const ExperimentOptions& o) {
  const double t0 = 0.05;
  MusculotendonBench bench(m, c, met, m.referenceLength());
  bench.excitation().setFunction(0, new PulseFunction(m.min_excitation, 1.0, t0, t0 + pulse));
  SimTK::State s = bench.initialState();
  bench.mtu().setActivation(s, m.min_excitation);
  equilibrate(bench.mtu(), s);
  TwitchResult r;
  r.samples = runIsometric(bench, s, duration, {t0, t0 + pulse}, o);
  const double base = r.samples.front().tendon_force_N;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    if (r.samples[i].tendon_force_N > r.samples[peak].tendon_force_N) peak = i;
  r.peak_force_N = r.samples[peak].tendon_force_N;
  r.time_to_peak_s = r.samples[peak].time_s - t0;
  const double half = base + 0.5 * (r.peak_force_N - base);
  for (std::size_t i = peak; i < r.samples.size(); ++i)
    if (r.samples[i].tendon_force_N <= half) {
      r.half_relaxation_s = r.samples[i].time_s - r.samples[peak].time_s;
      break;
    }
  return r;
}

std::vector<ForceLengthPoint> runForceLengthSweep(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                                                  const MetabolicEnergyModelOptions& met, double a,
                                                  const std::vector<double>& targets, const ExperimentOptions& o) {
  std::vector<ForceLengthPoint> out;
  MusculotendonParameters constantA = m;
  for (double target : targets) {
    const double lMTU = mtuLengthForFiberLength(m, c, a, target);
    MusculotendonBench bench(constantA, c, met, lMTU);
    bench.excitation().setFunction(0, new SimTK::Function::Constant(a, 1));
    SimTK::State s = bench.initialState();
    bench.mtu().setActivation(s, a);
    bench.mtu().setNormalizedFiberLength(s, 1.0);  // deliberately not in equilibrium: the dynamics must settle
    ExperimentOptions fast = o;
    fast.sample_interval_s = 0.01;
    const auto samples = runIsometric(bench, s, 2.0, {}, fast);
    const auto& last = samples.back();
    ForceLengthPoint p;
    p.activation = a;
    p.target_normalized_fiber_length = target;
    p.mtu_length_m = lMTU;
    p.simulated_normalized_fiber_length = last.normalized_fiber_length;
    p.simulated_force_N = last.tendon_force_N;
    p.analytic_force_N = m.max_isometric_force_N * staticFiberForce(c, a, last.normalized_fiber_length);
    out.push_back(p);
  }
  return out;
}

std::vector<QuickReleasePoint> runQuickRelease(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                                               const MetabolicEnergyModelOptions& met,
                                               const std::vector<double>& fractions, double delay,
                                               const ExperimentOptions& o) {
  std::vector<QuickReleasePoint> out;
  const double F0 = m.max_isometric_force_N, mass = 1e-3;
  for (double fraction : fractions) {
    // A light slider (1 g) and a damper that critically damps the tendon–mass mode at the tendon stiffness of
    // this load; the damper and inertial forces are known, so F_MTU = F_L − b·v − m·dv/dt from the slider alone.
    const double strainAtLoad = c.tendon_reference_strain * std::sqrt(std::max(fraction, 0.01));
    const double kTendon = F0 * 2.0 * strainAtLoad / (c.tendon_reference_strain * c.tendon_reference_strain *
                                                      m.tendon_slack_length_m);
    const double b = 2.0 * std::sqrt(kTendon * mass);
    const double lMTU = mtuLengthForFiberLength(m, c, 1.0, 1.0);
    MusculotendonBench bench(m, c, met, lMTU, mass, b);
    bench.excitation().setFunction(0, new SimTK::Function::Constant(1.0, 1));
    SimTK::State s2 = bench.initialState();
    bench.mtu().setActivation(s2, 1.0);
    equilibrate(bench.mtu(), s2);
    // Release: unlock the slider and apply the load (Instance-stage changes, before the integrator starts).
    bench.slider().unlock(s2);
    bench.setExternalLoad(s2, fraction * F0);
    SimTK::RungeKuttaMersonIntegrator integ(bench.system());
    integ.setAccuracy(o.accuracy);
    integ.setMaximumStepSize(1e-5);
    SimTK::TimeStepper ts(bench.system(), integ);
    ts.initialize(s2);
    ts.stepTo(delay);
    const SimTK::State& sm = integ.getState();
    bench.system().realize(sm, SimTK::Stage::Acceleration);
    const MusculotendonOutputs& mo = bench.mtu().getOutputs(sm);
    QuickReleasePoint p;
    p.load_N = fraction * F0;
    p.measured_velocity_mps = bench.slider().getOneU(sm, 0);
    p.measured_normalized_velocity =
        p.measured_velocity_mps / (m.max_contraction_velocity_lopt_per_s * m.optimal_fiber_length_m);
    p.normalized_fiber_length = mo.kin.normalized_fiber_length;
    // Newton on the slider: m·dv/dt = F_L − b·v − F_MTU.
    p.tendon_force_N = p.load_N - b * p.measured_velocity_mps - mass * bench.slider().getOneUDot(sm, 0);
    const double l = p.normalized_fiber_length, v = p.measured_normalized_velocity;
    const double fV = forceVelocity(c, v);
    const double fiber = c.pe_scaled_by_fv ? (forceLength(c, l) + parallelElastic(c, l)) * fV
                                           : forceLength(c, l) * fV + parallelElastic(c, l);
    p.analytic_force_N = F0 * (fiber - bufferElastic(c, l));
    out.push_back(p);
  }
  return out;
}

std::vector<double> defaultBatteryFiberLengths() {
  std::vector<double> lengths;
  for (double l = 0.5; l <= 1.6001; l += 0.1) lengths.push_back(l);
  return lengths;
}

ExperimentBattery runExperimentBattery(const MuscleSet& set, const std::string& set_name,
                                       const ExperimentBatteryOptions& o) {
  std::vector<const MusculotendonParameters*> muscles;
  if (!o.muscles.empty())
    for (const auto& n : o.muscles) muscles.push_back(&set.get(n));
  else
    for (const auto& m : set.muscles) muscles.push_back(&m);

  const auto wall0 = std::chrono::steady_clock::now();
  const MetabolicEnergyModel met(set.metabolics);
  ExperimentBattery b;
  b.activation_step = CsvTable({"muscle", "time_s", "excitation", "activation", "normalized_fiber_length",
                                "tendon_force_N", "metabolic_rate_W"});
  b.twitch = CsvTable(b.activation_step.columns());
  b.force_length = CsvTable({"muscle", "activation", "target_normalized_fiber_length", "mtu_length_m",
                             "simulated_normalized_fiber_length", "simulated_force_N", "analytic_force_N", "error_N"});
  b.force_velocity = CsvTable({"muscle", "load_fraction", "measured_velocity_mps", "measured_normalized_velocity",
                               "normalized_fiber_length", "tendon_force_N", "analytic_force_N", "error_N"});
  std::ostringstream summary;
  summary << "# bioloco mtu-experiment: per-muscle results. Forces in N, times in s.\n"
          << "muscle_set: " << set_name << "\n"
          << "options: {fl_exponent: " << set.curves.fl_exponent
          << ", pe_scaled_by_fv: " << (set.curves.pe_scaled_by_fv ? "true" : "false")
          << ", tendon_curve: " << toString(set.curves.tendon_curve) << "}\n"
          << "muscles:\n";

  int index = 0;
  for (const MusculotendonParameters* mp : muscles) {
    const MusculotendonParameters& m = *mp;
    const double id = index++;
    if (o.progress) o.progress(m, index, int(muscles.size()));
    const StepResponse sr = runActivationStep(m, set.curves, set.metabolics, m.referenceLength(), o.step_time_s,
                                              o.step_duration_s, o.experiment);
    for (const auto& s : sr.samples)
      b.activation_step.addRow({id, s.time_s, s.excitation, s.activation, s.normalized_fiber_length,
                                s.tendon_force_N, s.metabolic_rate_W});
    const TwitchResult tw = runTwitch(m, set.curves, set.metabolics, o.twitch_pulse_s, o.twitch_duration_s, o.experiment);
    for (const auto& s : tw.samples)
      b.twitch.addRow({id, s.time_s, s.excitation, s.activation, s.normalized_fiber_length, s.tendon_force_N,
                       s.metabolic_rate_W});
    double flMax = 0, fvMax = 0;
    for (double a : {1.0, m.min_excitation})
      for (const auto& p : runForceLengthSweep(m, set.curves, set.metabolics, a, o.fiber_lengths, o.experiment)) {
        const double e = p.simulated_force_N - p.analytic_force_N;
        flMax = std::max(flMax, std::abs(e));
        b.force_length.addRow({id, p.activation, p.target_normalized_fiber_length, p.mtu_length_m,
                               p.simulated_normalized_fiber_length, p.simulated_force_N, p.analytic_force_N, e});
      }
    for (const auto& p :
         runQuickRelease(m, set.curves, set.metabolics, o.load_fractions, o.quick_release_delay_s, o.experiment)) {
      const double e = p.tendon_force_N - p.analytic_force_N;
      fvMax = std::max(fvMax, std::abs(e));
      b.force_velocity.addRow({id, p.load_N / m.max_isometric_force_N, p.measured_velocity_mps,
                               p.measured_normalized_velocity, p.normalized_fiber_length, p.tendon_force_N,
                               p.analytic_force_N, e});
    }
    summary << "  " << m.name << ":\n"
            << "    index: " << id << "\n"
            << "    mass_kg: " << met.muscleMass(m.max_isometric_force_N, m.optimal_fiber_length_m) << "\n"
            << "    activation_time_to_63_percent_s: " << sr.time_to_63_percent_s << "\n"
            << "    twitch_peak_force_N: " << tw.peak_force_N << "\n"
            << "    twitch_time_to_peak_s: " << tw.time_to_peak_s << "\n"
            << "    twitch_half_relaxation_s: " << tw.half_relaxation_s << "\n"
            << "    force_length_max_error_N: " << flMax << "\n"
            << "    force_length_max_error_fraction_F0: " << flMax / m.max_isometric_force_N << "\n"
            << "    force_velocity_max_error_N: " << fvMax << "\n"
            << "    force_velocity_max_error_fraction_F0: " << fvMax / m.max_isometric_force_N << "\n";
  }
  b.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "muscle_index_column: \"the 'muscle' column of every CSV is the index above\"\n"
          << "wall_time_s: " << b.wall_time_s << "\n";
  b.summary_yaml = summary.str();
  return b;
}

void writeExperimentBattery(const ExperimentBattery& b, const std::string& dir) {
  std::filesystem::create_directories(dir);
  b.activation_step.write(dir + "/activation_step.csv");
  b.twitch.write(dir + "/twitch.csv");
  b.force_length.write(dir + "/force_length.csv");
  b.force_velocity.write(dir + "/force_velocity.csv");
  writeFileAtomically(dir + "/summary.yaml", b.summary_yaml);
}

}  // namespace bioloco
