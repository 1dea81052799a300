// bioloco validate RESULT_DIR... --reference walk-1.25|run-4.0|auto|FILE.csv --report OUT [options]
#include <cstdio>

#include "CommandLine.h"
#include "bioloco/analysis/ValidationReport.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco validate RESULT_DIR... --report OUT [options]\n"
    "\n"
    "Scores `bioloco simulate` results against human gait data with the standard score of Wang et al. 2012\n"
    "(mean over 0..99 % of the gait cycle of |sim - human mean| / max(human SD, floor); docs/validation.md).\n"
    "  --reference R         walk-1.25 | run-4.0 | ... (files of --reference-dir) | FILE.csv | auto (default:\n"
    "                        nearest speed; running if both feet are unloaded > 2 % of the time)\n"
    "  --reference-dir DIR   reference curves (default $BIOLOCO_VALIDATION_DATA or validation/data)\n"
    "  --transient S         cycles starting before S are ignored (default 5)\n"
    "  --strikes grf|phase   right foot strikes from the vertical GRF (default, 20 N) or phase_r\n"
    "  --sd-floor-angle DEG  SD floor for angles (default 1)\n"
    "  --sd-floor-moment X   SD floor for moments in N m/kg (default 0.05)\n"
    "  --sd-floor DEG,X      both at once\n"
    "  --align               also report scores after the best circular time shift\n"
    "  --muscle-moments      moments = muscle torque only (default: muscle + soft joint limit)\n"
    "  --mass KG             body mass (default: the model's, from summary.yaml's model:)\n"
    "  --no-plots            skip the PNG plots\n"
    "Writes OUT/table.md, OUT/table.csv, OUT/report.html (self-contained), OUT/<result>_cycles.csv and, with a\n"
    "display (xvfb-run -a), OUT/<result>_angles.png, _moments.png, _activations.png.\n";
}  // namespace

int runValidate(int argc, char** argv) {
  CommandLine cl(argc, argv, 1,
                 {"--reference", "--reference-dir", "--report", "--transient", "--strikes", "--sd-floor",
                  "--sd-floor-angle", "--sd-floor-moment", "--mass"},
                 {"--help", "--align", "--muscle-moments", "--no-plots"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cl.positional().empty()) throw InputError("expected at least one result folder\n" + std::string(kHelp));
  const std::string out = cl.require("--report");
  ValidationOptions o;
  o.reference = cl.get("--reference", "auto");
  o.reference_dir = cl.get("--reference-dir", "");
  o.cycles.transient_s = cl.getDouble("--transient", o.cycles.transient_s);
  const ValidationOptionNames names = {"--strikes", "--sd-floor", "--transient", "--mass"};
  o.cycles.source = parseStrikeSource(cl.get("--strikes", "grf"), names);
  if (cl.has("--sd-floor")) {
    const std::string v = cl.get("--sd-floor", "");
    const auto comma = v.find(',');
    try {
      if (comma == std::string::npos) throw InputError("");
      o.score.angle_sd_floor_deg = std::stod(v.substr(0, comma));
      o.score.moment_sd_floor_Nm_per_kg = std::stod(v.substr(comma + 1));
    } catch (...) {
      throw InputError("--sd-floor: expected DEG,NM_PER_KG (e.g. 1,0.05), not '" + v + "'");
    }
  }
  o.score.angle_sd_floor_deg = cl.getDouble("--sd-floor-angle", o.score.angle_sd_floor_deg);
  o.score.moment_sd_floor_Nm_per_kg = cl.getDouble("--sd-floor-moment", o.score.moment_sd_floor_Nm_per_kg);
  o.score.align = cl.has("--align");
  o.net_moments = !cl.has("--muscle-moments");
  o.mass_kg = cl.getDouble("--mass", 0.0);
  checkValidationOptions(o, names);
  o.plots = !cl.has("--no-plots");

  ValidationBatch batch = validateResults(cl.positional(), o);
  for (const auto& k : batch.skipped)
    std::fprintf(stderr, "[validate] warning: %s not scored: %s\n", k.dir.c_str(), k.reason.c_str());
  std::vector<ResultValidation>& results = batch.results;
  const ReportOutput ro = writeValidationReport(results, o, out, batch.skipped);
  for (const auto& w : ro.warnings) std::fprintf(stderr, "[validate] warning: %s\n", w.c_str());
  for (const auto& r : results)
    std::fprintf(stderr,
                 "[validate] %s vs %s: %d cycles, angles hip %.2f knee %.2f ankle %.2f avg %.2f | moments avg %.2f\n",
                 r.name.c_str(), r.reference.name.c_str(), r.cycles, r.scores.angles.joint[0],
                 r.scores.angles.joint[1], r.scores.angles.joint[2], r.scores.angles.average, r.scores.moments.average);
  std::fprintf(stderr, "[validate] wrote %s/table.md, table.csv, report.html (%zu files)\n", out.c_str(), ro.files.size());
  return 0;
}

}  // namespace bioloco::cli
