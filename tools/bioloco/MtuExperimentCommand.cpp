// bioloco mtu-experiment MUSCLE_SET.yaml --out DIR [--muscles SOL,TA,...]
// Runs the classic muscle experiments on every MTU of a muscle set and writes CSV files and summary.yaml.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "CommandLine.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/MusculotendonExperiments.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco mtu-experiment MUSCLE_SET.yaml --out DIR [--muscles NAME,NAME,...]\n"
    "\n"
    "Simulates, for each MTU of the set, on a one-MTU slider bench with Simbody's RungeKuttaMerson integrator:\n"
    "  activation_step.csv  excitation step 0.01 -> 1; time to 63.2 %% of the rise (expect tau = 10 ms)\n"
    "  twitch.csv           10 ms isometric pulse at l_MTU = l_opt + l_slack\n"
    "  force_length.csv     settled isometric force vs fiber length, active (a = 1) and passive (a = 0.01),\n"
    "                       against the analytic F0 (a f_L + f_PE - f_BE)\n"
    "  force_velocity.csv   isotonic quick releases to 0.05..1.4 F0, measured velocity vs analytic f_V\n"
    "  summary.yaml         per-muscle figures and the largest deviations from the analytic curves\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

int runMtuExperiment(int argc, char** argv) {
  CommandLine cl(argc, argv, 1, {"--out", "--muscles"}, {"--help"});
  if (cl.has("--help")) {
    std::printf(kHelp);
    return 0;
  }
  if (cl.positional().size() != 1) throw InputError("expected one muscle-set file\n" + std::string(kHelp));
  const std::string outDir = cl.require("--out");
  const MuscleSet set = loadMuscleSet(cl.positional()[0]);
  std::vector<const MusculotendonParameters*> muscles;
  if (cl.has("--muscles"))
    for (const auto& n : split(cl.get("--muscles", ""))) muscles.push_back(&set.get(n));
  else
    for (const auto& m : set.muscles) muscles.push_back(&m);
  std::filesystem::create_directories(outDir);

  const auto wall0 = std::chrono::steady_clock::now();
  const MetabolicEnergyModel met(set.metabolics);
  CsvTable step({"muscle", "time_s", "excitation", "activation", "normalized_fiber_length", "tendon_force_N",
                 "metabolic_rate_W"});
  CsvTable twitch(step.columns());
  CsvTable fl({"muscle", "activation", "target_normalized_fiber_length", "mtu_length_m",
               "simulated_normalized_fiber_length", "simulated_force_N", "analytic_force_N", "error_N"});
  CsvTable fv({"muscle", "load_fraction", "measured_velocity_mps", "measured_normalized_velocity",
               "normalized_fiber_length", "tendon_force_N", "analytic_force_N", "error_N"});
  std::ostringstream summary;
  summary << "# bioloco mtu-experiment: per-muscle results. Forces in N, times in s.\n"
          << "muscle_set: " << cl.positional()[0] << "\n"
          << "options: {fl_exponent: " << set.curves.fl_exponent
          << ", pe_scaled_by_fv: " << (set.curves.pe_scaled_by_fv ? "true" : "false")
          << ", tendon_curve: " << toString(set.curves.tendon_curve) << "}\n"
          << "muscles:\n";

  std::vector<double> lengths;
  for (double l = 0.5; l <= 1.6001; l += 0.1) lengths.push_back(l);
  const std::vector<double> loads = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.05, 1.15, 1.25, 1.35};
  int index = 0;
  for (const MusculotendonParameters* mp : muscles) {
    const MusculotendonParameters& m = *mp;
    const double id = index++;
    std::fprintf(stderr, "[mtu-experiment] %-4s (%d/%zu): step, twitch, force-length, quick release\n",
                 m.name.c_str(), index, muscles.size());
    const StepResponse sr = runActivationStep(m, set.curves, set.metabolics, m.referenceLength(), 0.05, 0.15);
    for (const auto& s : sr.samples)
      step.addRow({id, s.time_s, s.excitation, s.activation, s.normalized_fiber_length, s.tendon_force_N,
                   s.metabolic_rate_W});
    const TwitchResult tw = runTwitch(m, set.curves, set.metabolics, 0.01, 0.4);
    for (const auto& s : tw.samples)
      twitch.addRow({id, s.time_s, s.excitation, s.activation, s.normalized_fiber_length, s.tendon_force_N,
                     s.metabolic_rate_W});
    double flMax = 0, fvMax = 0;
    for (double a : {1.0, m.min_excitation})
      for (const auto& p : runForceLengthSweep(m, set.curves, set.metabolics, a, lengths)) {
        const double e = p.simulated_force_N - p.analytic_force_N;
        flMax = std::max(flMax, std::abs(e));
        fl.addRow({id, p.activation, p.target_normalized_fiber_length, p.mtu_length_m,
                   p.simulated_normalized_fiber_length, p.simulated_force_N, p.analytic_force_N, e});
      }
    for (const auto& p : runQuickRelease(m, set.curves, set.metabolics, loads, 0.01)) {
      const double e = p.tendon_force_N - p.analytic_force_N;
      fvMax = std::max(fvMax, std::abs(e));
      fv.addRow({id, p.load_N / m.max_isometric_force_N, p.measured_velocity_mps, p.measured_normalized_velocity,
                 p.normalized_fiber_length, p.tendon_force_N, p.analytic_force_N, e});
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
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "muscle_index_column: \"the 'muscle' column of every CSV is the index above\"\n"
          << "wall_time_s: " << wall << "\n";
  step.write(outDir + "/activation_step.csv");
  twitch.write(outDir + "/twitch.csv");
  fl.write(outDir + "/force_length.csv");
  fv.write(outDir + "/force_velocity.csv");
  writeFileAtomically(outDir + "/summary.yaml", summary.str());
  std::fprintf(stderr, "[mtu-experiment] wrote %s/{activation_step,twitch,force_length,force_velocity}.csv and "
               "summary.yaml (%.1f s)\n", outDir.c_str(), wall);
  return 0;
}

}  // namespace bioloco::cli
