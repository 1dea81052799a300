// `bioloco metabolics` maps its input columns by name: shuffled columns (and extra ones) give the same rates,
// and every missing column is named at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/muscle/MetabolicRatesTable.h"
#include "../support/TestFiles.h"

namespace bioloco {
namespace {

/** Three muscle states (a shortening, a lengthening and an idle muscle) with the columns in `order`; column
 *  "note" (not an input) is added when `extra`. */
CsvTable states(const std::vector<std::string>& order, bool extra = false) {
  const std::vector<std::vector<double>> rows = {
      // u, a, l̃, v, F_CE, F_PE, F_MTU, f_L, l_opt, v_max, m, λ (metabolicStateColumns order)
      {0.8, 0.6, 1.05, -0.12, 2000, 150, 2100, 0.97, 0.04, 6, 0.68, 0.8},
      {0.3, 0.4, 1.2, 0.08, 900, 400, 1350, 0.8, 0.1, 12, 1.2, 0.5},
      {0.01, 0.01, 1.0, 0, 10, 0, 10, 1, 0.08, 12, 0.9, 0.5}};
  const auto& canonical = metabolicStateColumns();
  std::vector<std::string> cols = order;
  if (extra) cols.insert(cols.begin() + 3, "note");
  CsvTable t(cols);
  for (const auto& r : rows) {
    std::vector<double> v;
    for (const auto& c : cols) {
      const auto it = std::find(canonical.begin(), canonical.end(), c);
      v.push_back(it == canonical.end() ? 42.0 : r[std::size_t(it - canonical.begin())]);
    }
    t.addRow(v);
  }
  return t;
}

std::vector<std::string> shuffled() {
  std::vector<std::string> c = metabolicStateColumns();
  std::reverse(c.begin(), c.end());
  std::swap(c[1], c[7]);
  std::swap(c[0], c[4]);
  return c;
}

TEST(MetabolicRatesTable, ShuffledColumnsGiveTheSameRates) {
  for (const char* preset : {"paper", "opensim_bhargava2004", "umberger2010"}) {
    MetabolicEnergyModelOptions o;
    ASSERT_TRUE(metabolicPresetFromName(preset, &o));
    const MetabolicEnergyModel met(o);
    const CsvTable a = metabolicRatesTable(met, states(metabolicStateColumns()));
    const CsvTable b = metabolicRatesTable(met, states(shuffled(), true));
    ASSERT_EQ(a.columns(), b.columns());
    EXPECT_EQ(a.toString(17), b.toString(17)) << preset;
    // The output: input columns in the documented order, then the rates; the rates are the model's.
    EXPECT_EQ(a.columns().size(), metabolicStateColumns().size() + metabolicRateColumns().size());
    EXPECT_EQ(a.columns().front(), "excitation");
    EXPECT_EQ(a.columns().back(), "total_W");
    MetabolicInputs x;
    x.excitation = 0.8, x.activation = 0.6, x.normalized_fiber_length = 1.05, x.fiber_velocity_mps = -0.12;
    x.active_fiber_force_N = 2000, x.passive_fiber_force_N = 150, x.mtu_force_N = 2100, x.force_length = 0.97;
    x.optimal_fiber_length_m = 0.04, x.max_contraction_velocity_lopt_per_s = 6;
    EXPECT_EQ(a.at(0, a.column("total_W")), met.rates(x, 0.68, 0.8).total_W) << preset;
    EXPECT_GT(a.at(0, a.column("total_W")), 0.0);
  }
}

TEST(MetabolicRatesTable, EveryMissingColumnIsNamed) {
  std::vector<std::string> cols = metabolicStateColumns();
  cols.erase(std::find(cols.begin(), cols.end(), "mass_kg"));
  cols.erase(std::find(cols.begin(), cols.end(), "fiber_velocity_mps"));
  try {
    metabolicRatesTable(MetabolicEnergyModel(), states(cols), "states.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("states.csv: missing columns fiber_velocity_mps, mass_kg (needed: excitation,"), std::string::npos) << m;
  }
}

TEST(MetabolicsCommand, MapsColumnsByName) {
  const std::string d = test::freshOutputDir("metabolics_cli");
  states(metabolicStateColumns()).write(d + "/in.csv", 17);
  states(shuffled(), true).write(d + "/shuffled.csv", 17);
  auto run = [&](const std::string& in, const std::string& out) {
    const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco metabolics --model umberger2010 --input " +
                            d + "/" + in + " --out " + d + "/" + out + " > /dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  ASSERT_EQ(run("in.csv", "a.csv"), 0);
  ASSERT_EQ(run("shuffled.csv", "b.csv"), 0);
  EXPECT_EQ(test::readFile(d + "/a.csv"), test::readFile(d + "/b.csv"));
  CsvTable missing({"excitation", "activation"});
  missing.addRow({0.5, 0.5});
  missing.write(d + "/missing.csv");
  EXPECT_EQ(run("missing.csv", "c.csv"), 2);  // bad input
}

TEST(MetabolicRatesTable, RefusesOutOfRangeAndNonFiniteInputsNamingFileLineAndColumn) {
  const std::string d = test::freshOutputDir("metabolics_ranges");
  const MetabolicEnergyModel met;
  auto refusal = [&](const std::string& column, const std::string& value) -> std::string {
    // The table as a file, with row 2 (line 3) of `column` replaced by `value`.
    std::string text = states(metabolicStateColumns()).toString(17);
    std::size_t line = text.find('\n', text.find('\n') + 1) + 1;  // start of line 3
    const auto& cols = metabolicStateColumns();
    const std::size_t k = std::size_t(std::find(cols.begin(), cols.end(), column) - cols.begin());
    std::size_t start = line;
    for (std::size_t c = 0; c < k; ++c) start = text.find(',', start) + 1;
    const std::size_t end = std::min(text.find(',', start), text.find('\n', start));
    text.replace(start, end - start, value);
    const std::string path = d + "/" + column + ".csv";
    std::ofstream(path) << text;
    try {
      metabolicRatesTable(met, CsvTable::read(path), path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal("activation", "1.5"), d + "/activation.csv:3: column 'activation': 1.5 is outside [0, 1]");
  EXPECT_EQ(refusal("activation", "-0.1"), d + "/activation.csv:3: column 'activation': -0.1 is outside [0, 1]");
  EXPECT_EQ(refusal("slow_twitch_fraction", "2"),
            d + "/slow_twitch_fraction.csv:3: column 'slow_twitch_fraction': 2 is outside [0, 1]");
  EXPECT_EQ(refusal("mass_kg", "0"), d + "/mass_kg.csv:3: column 'mass_kg': 0 kg; a muscle mass must be > 0");
  EXPECT_EQ(refusal("mass_kg", "-1"), d + "/mass_kg.csv:3: column 'mass_kg': -1 kg; a muscle mass must be > 0");
  EXPECT_EQ(refusal("fiber_velocity_mps", "nan"),
            d + "/fiber_velocity_mps.csv:3: column 'fiber_velocity_mps': non-finite value nan");
  EXPECT_EQ(refusal("activation", "1"), "");  // the bounds themselves are valid
  EXPECT_EQ(refusal("slow_twitch_fraction", "0"), "");
  // A table built in code: the source name and the row.
  CsvTable t = states(metabolicStateColumns());
  CsvTable bad(t.columns());
  std::vector<double> row;
  for (std::size_t j = 0; j < t.columns().size(); ++j) row.push_back(t.at(0, j));
  row[1] = 7;  // activation
  bad.addRow(row);
  try {
    metabolicRatesTable(met, bad, "states");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "states: row 1: column 'activation': 7 is outside [0, 1]");
  }
  // The command exits with 2 and writes nothing.
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco metabolics --input " + d +
                          "/mass_kg.csv --out " + d + "/rates.csv > /dev/null 2> " + d + "/err.txt";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(test::readFile(d + "/err.txt").find("mass_kg.csv:3: column 'mass_kg': -1 kg"), std::string::npos)
      << test::readFile(d + "/err.txt");
  EXPECT_FALSE(std::filesystem::exists(d + "/rates.csv"));
}

}  // namespace
}  // namespace bioloco
