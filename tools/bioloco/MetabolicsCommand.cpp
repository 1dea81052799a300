// bioloco metabolics --input STATES.csv --out RATES.csv [--model paper|opensim_bhargava2004|umberger2010]
// Evaluates the metabolic model on given muscle states; used by validation/opensim_metabolics_crosscheck.py.
#include <cstdio>

#include "CommandLine.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco metabolics --input STATES.csv --out RATES.csv [--model paper|opensim_bhargava2004|umberger2010]\n"
    "\n"
    "STATES.csv columns (SI units, velocity < 0 = shortening): excitation, activation, normalized_fiber_length,\n"
    "  fiber_velocity_mps, active_fiber_force_N, passive_fiber_force_N, mtu_force_N, force_length,\n"
    "  optimal_fiber_length_m, max_contraction_velocity_lopt_per_s, mass_kg, slow_twitch_fraction\n"
    "RATES.csv: the input columns plus activation_heat_W, maintenance_heat_W, shortening_heat_W, work_rate_W,\n"
    "  total_W (W, per muscle).\n";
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
  const CsvTable in = CsvTable::read(cl.require("--input"));
  const char* names[] = {"excitation", "activation", "normalized_fiber_length", "fiber_velocity_mps",
                         "active_fiber_force_N", "passive_fiber_force_N", "mtu_force_N", "force_length",
                         "optimal_fiber_length_m", "max_contraction_velocity_lopt_per_s", "mass_kg",
                         "slow_twitch_fraction"};
  std::vector<std::size_t> col;
  for (const char* n : names) col.push_back(in.column(n));
  std::vector<std::string> outCols(std::begin(names), std::end(names));
  for (const char* n : {"activation_heat_W", "maintenance_heat_W", "shortening_heat_W", "work_rate_W", "total_W"})
    outCols.push_back(n);
  CsvTable out(outCols);
  for (std::size_t i = 0; i < in.rows(); ++i) {
    std::vector<double> v;
    for (std::size_t c : col) v.push_back(in.at(i, c));
    MetabolicInputs x;
    x.excitation = v[0];
    x.activation = v[1];
    x.normalized_fiber_length = v[2];
    x.fiber_velocity_mps = v[3];
    x.active_fiber_force_N = v[4];
    x.passive_fiber_force_N = v[5];
    x.mtu_force_N = v[6];
    x.force_length = v[7];
    x.optimal_fiber_length_m = v[8];
    x.max_contraction_velocity_lopt_per_s = v[9];
    const MetabolicRates r = met.rates(x, v[10], v[11]);
    for (double y : {r.activation_heat_W, r.maintenance_heat_W, r.shortening_heat_W, r.work_rate_W, r.total_W})
      v.push_back(y);
    out.addRow(v);
  }
  out.write(cl.require("--out"), 17);
  std::fprintf(stderr, "[metabolics] %zu rows, model %s -> %s\n", in.rows(), model.c_str(),
               cl.require("--out").c_str());
  return 0;
}

}  // namespace bioloco::cli
