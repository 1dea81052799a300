// bioloco metabolics --input STATES.csv --out RATES.csv [--model paper|opensim_bhargava2004|umberger2010]
// Evaluates the metabolic model on given muscle states; used by validation/opensim_metabolics_crosscheck.py.
#include <cstdio>

#include "CommandLine.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/muscle/MetabolicRatesTable.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco metabolics --input STATES.csv --out RATES.csv [--model paper|opensim_bhargava2004|umberger2010]\n"
    "\n"
    "STATES.csv columns, found by name in any order (SI units, velocity < 0 = shortening): excitation,\n"
    "  activation, normalized_fiber_length, fiber_velocity_mps, active_fiber_force_N, passive_fiber_force_N,\n"
    "  mtu_force_N, force_length, optimal_fiber_length_m, max_contraction_velocity_lopt_per_s, mass_kg,\n"
    "  slow_twitch_fraction (other columns are ignored)\n"
    "RATES.csv: those columns in this order plus activation_heat_W, maintenance_heat_W, shortening_heat_W,\n"
    "  work_rate_W, total_W (W, per muscle).\n"
    "Refused as bad input (exit status 2, naming file, line and column): NaN or infinite values, activation or\n"
    "  slow_twitch_fraction outside [0, 1], mass_kg <= 0.\n";
}

int runMetabolics(int argc, char** argv) {
  CommandLine cl(argc, argv, 1, {"--input", "--out", "--model"}, {"--help"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  MetabolicEnergyModelOptions options;
  const std::string model = cl.get("--model", "paper");
  if (!metabolicPresetFromName(model, &options))
    throw InputError("--model: unknown model '" + model + "' (paper, opensim_bhargava2004, umberger2010)");
  const MetabolicEnergyModel met(options);
  const std::string input = cl.require("--input");
  const CsvTable in = CsvTable::read(input);
  const CsvTable out = metabolicRatesTable(met, in, input);  // columns by name, in any order
  out.write(cl.require("--out"), 17);
  std::fprintf(stderr, "[metabolics] %zu rows, model %s -> %s\n", in.rows(), model.c_str(),
               cl.require("--out").c_str());
  return 0;
}

}  // namespace bioloco::cli
