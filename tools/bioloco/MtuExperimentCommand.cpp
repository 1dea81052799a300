// bioloco mtu-experiment MUSCLE_SET.yaml --out DIR [--muscles SOL,TA,...]
// Runs the classic muscle experiments on every MTU of a muscle set and writes CSV files and summary.yaml.
#include <cstdio>
#include <sstream>

#include "CommandLine.h"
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
  ExperimentBatteryOptions o;
  if (cl.has("--muscles")) o.muscles = split(cl.get("--muscles", ""));
  o.progress = [](const MusculotendonParameters& m, int index, int count) {
    std::fprintf(stderr, "[mtu-experiment] %-4s (%d/%d): step, twitch, force-length, quick release\n",
                 m.name.c_str(), index, count);
  };
  const ExperimentBattery battery = runExperimentBattery(set, cl.positional()[0], o);
  writeExperimentBattery(battery, outDir);
  std::fprintf(stderr, "[mtu-experiment] wrote %s/{activation_step,twitch,force_length,force_velocity}.csv and "
               "summary.yaml (%.1f s)\n", outDir.c_str(), battery.wall_time_s);
  return 0;
}

}  // namespace bioloco::cli
