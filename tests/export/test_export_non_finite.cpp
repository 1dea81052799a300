// Exports refuse a NaN or infinity in the time series (file, line and column; `bioloco export` exits with 2 and
// writes nothing), and a ParaView set is written whole or not at all.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../support/TestFiles.h"
#include "bioloco/export/OpenSimExport.h"
#include "bioloco/export/VtpSeriesExport.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

namespace fs = std::filesystem;
std::string src(const std::string& rel) { return test::sourcePath(rel); }

/** Runs the bioloco command; its stderr goes to `*err`. */
int runCli(const std::string& args, std::string* err) {
  const std::string log = std::string(BIOLOCO_BINARY_DIR) + "/test_output/export_non_finite_cli.log";
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco " + args + " > /dev/null 2> " + log;
  const int rc = std::system(cmd.c_str());
  *err = test::readFile(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/** A 0.1 s result of the walker in `dir`, as `bioloco simulate` writes it. */
void writeResult(const std::string& dir) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/walk_1.25_default.yaml"));
  SimulationOptions o;
  o.duration_s = 0.1;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  writeResultFolder(dir, &ts, makeResultSummary(s, src("models/gh2010_walker.yaml"),
                                                src("models/controllers/walk_1.25_default.yaml"), o));
}

using test::setCell;

class ExportNonFinite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    good_ = test::freshSuiteOutputDir("export_non_finite/good");
    writeResult(good_);
    bad_ = test::freshSuiteOutputDir("export_non_finite/bad");
    fs::copy(good_, bad_, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    // Line 6 (the 5th sample), column 3 of the time series.
    setCell(bad_ + "/timeseries.csv", 6, 3, "nan");
    column_ = loadGaitResult(good_).table.columns()[3];
  }
  static std::string good_, bad_, column_;
};
std::string ExportNonFinite::good_, ExportNonFinite::bad_, ExportNonFinite::column_;

TEST_F(ExportNonFinite, ReadingTheResultNamesFileLineAndColumn) {
  try {
    loadGaitResult(bad_);
    FAIL() << "a NaN in the time series was accepted";
  } catch (const InputError& e) {
    const std::string expected = bad_ + "/timeseries.csv:6: column '" + column_ + "': non-finite value nan";
    EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
  }
}

TEST_F(ExportNonFinite, TheCommandExitsWith2AndWritesNothing) {
  const std::string out = test::freshOutputDir("export_non_finite/out");
  for (const char* format : {"mot", "sto", "grf", "vtp"}) {
    std::string err;
    const std::string path = out + "/walk." + format;
    EXPECT_EQ(runCli("export " + bad_ + " --format " + format + " --out " + path, &err), 2) << format;
    EXPECT_NE(err.find("timeseries.csv:6: column '" + column_ + "': non-finite value nan"), std::string::npos) << err;
    EXPECT_TRUE(fs::is_empty(out)) << format;
  }
  std::string err;
  EXPECT_EQ(runCli("export " + good_ + " --format mot --out " + out + "/walk.mot", &err), 0) << err;
}

TEST_F(ExportNonFinite, AResultBuiltInCodeIsCheckedToo) {
  GaitResult r = loadGaitResult(good_);
  CsvTable t(r.table.columns());
  for (std::size_t i = 0; i < r.table.rows(); ++i) {
    std::vector<double> row;
    for (std::size_t j = 0; j < r.table.columns().size(); ++j) row.push_back(r.table.at(i, j));
    if (i == 2) row[1] = 1.0 / 0.0;
    t.addRow(row);
  }
  r.table = t;
  const std::string out = test::freshOutputDir("export_non_finite/in_code");
  EXPECT_THROW(writeOpenSimFile(r, "mot", out + "/walk.mot"), InputError);
  EXPECT_THROW(writeVtpSeries(r, out + "/walk.pvd"), InputError);
  EXPECT_TRUE(fs::is_empty(out));
}

TEST_F(ExportNonFinite, AVtpSetIsWrittenWholeOrNotAtAll) {
  const GaitResult r = loadGaitResult(good_);
  const std::string out = test::freshOutputDir("export_non_finite/vtp");
  // A second export replaces the whole set: no frame of the first (longer) one is left.
  ASSERT_EQ(writeVtpSeries(r, out + "/walk.pvd", 1), int(r.table.rows()));
  const int n = writeVtpSeries(r, out + "/walk.pvd", 2);
  EXPECT_EQ(n, int((r.table.rows() + 1) / 2));
  int frames = 0;
  for (const auto& f : fs::directory_iterator(out + "/walk_frames")) frames += f.is_regular_file();
  EXPECT_EQ(frames, n);
  // The .pvd cannot be written (a folder holds its name): the frames written on the way are removed again, and
  // no staging folder is left.
  const std::string blocked = test::freshOutputDir("export_non_finite/vtp_blocked");
  fs::create_directories(blocked + "/walk.pvd/keep");
  EXPECT_ANY_THROW(writeVtpSeries(r, blocked + "/walk.pvd"));
  for (const auto& f : fs::directory_iterator(blocked))
    EXPECT_EQ(f.path().filename(), "walk.pvd") << "left behind: " << f.path();
}

}  // namespace
}  // namespace bioloco
