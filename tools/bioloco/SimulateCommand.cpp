// bioloco simulate MODEL.yaml --controller CONTROLLER.yaml --duration T --out DIR [options]
#include <cmath>
#include <cstdio>

#include "CommandLine.h"
#include "StopSignal.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/FolderLock.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco simulate MODEL.yaml --controller CONTROLLER.yaml --out DIR [options]\n"
    "\n"
    "Simulates the model driven by the controller file (a reflex controller or a composition of components:\n"
    "docs/controller_format.md) from the file's initial state.\n"
    "  --duration S          simulated time (default 10)\n"
    "  --integrator NAME     fixed_see | see2 | rkm | rk3 | cpodes | fixed_rk2; default: the model file's\n"
    "                        simulation: block if it has one (gh2010_walker_literal.yaml: see2 1e-3), else fixed_see\n"
    "  --accuracy A          error-controlled integrators (default 1e-3)\n"
    "  --fixed-step S        fixed-step integrators (default 1/1200; the paper: 1/2400); capped at the\n"
    "                        controller's smallest neural delay (the header prints the step used)\n"
    "  --record-interval S   time-series sample interval (default 0.01; 0 = summary only)\n"
    "  --no-stop-on-fall     keep simulating after a fall\n"
    "  --max-wall-time-s S   stop a run that takes longer than S seconds of wall time (default: no limit);\n"
    "                        it ends with status over_budget and exit status 1\n"
    "A run that takes more than 3 s of wall time prints a progress line every 5 simulated seconds.\n"
    "Writes DIR/timeseries.csv (one row per sample: COM, coordinates, clinical angles, muscle and limit torques,\n"
    "ground reaction forces, gait phase, per MTU u, a, F, lCE/lopt, vCE, metabolic rate) and, last,\n"
    "DIR/summary.yaml. Ctrl-C (SIGINT) or SIGTERM stops the run at its next record interval and writes the\n"
    "partial record (summary.yaml status: interrupted); a second Ctrl-C kills at once.\n"
    "Exit status: 0 ran (fallen or not), 1 unstable (NaN or integrator failure) or over budget, 2 bad input,\n"
    "130 interrupted.\n";

}  // namespace

int runSimulate(int argc, char** argv) {
  CommandLine cl(argc, argv, 1,
                 {"--controller", "--duration", "--out", "--integrator", "--accuracy", "--fixed-step",
                  "--record-interval", "--max-wall-time-s"},
                 {"--help", "--no-stop-on-fall"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cl.positional().size() != 1) throw InputError("expected one model file\n" + std::string(kHelp));
  const std::string model = cl.positional()[0], controller = cl.require("--controller"), out = cl.require("--out");
  SimulationOptions o;
  o.duration_s = cl.getDouble("--duration", o.duration_s);
  if (cl.has("--max-wall-time-s")) o.max_wall_time_s = cl.getDouble("--max-wall-time-s", 0);
  if (cl.has("--integrator")) setIntegratorByName(cl.get("--integrator", ""), &o, "--integrator");
  const GaitSimulation sim(model, controller);
  // No --integrator: the model file's recommendation (e.g. a stiff model's error-controlled integrator), if any.
  if (!cl.has("--integrator")) applyIntegratorHint(sim.model().getDescription(), &o);
  o.accuracy = cl.getDouble("--accuracy", o.accuracy);
  o.fixed_step_s = cl.getDouble("--fixed-step", o.fixed_step_s);
  o.record_interval_s = cl.getDouble("--record-interval", o.record_interval_s);
  o.stop_on_fall = !cl.has("--no-stop-on-fall");
  // Every number is checked against a finite range, so a run cannot silently overflow or never end.
  checkSimulationArguments(o, {"--duration", "--accuracy", "--fixed-step", "--record-interval", "--max-wall-time-s"});
  // The step actually taken (a neural delay shorter than the step caps it): in the header and in summary.yaml.
  const double requestedStep_s = o.fixed_step_s;
  o.fixed_step_s = fixedStepUsed(o, sim.controllers().maxStepSize());

  const FolderLock lock(out, "bioloco simulate");  // one writer per folder
  for (const std::string& f : removeStaleTemporaryFiles(out))  // left by a killed writer
    std::fprintf(stderr, "[simulate] removed a stale temporary file %s\n", f.c_str());
  prepareResultFolder(out);  // a stale summary must not vouch for this run
  o.stop_requested = installStopSignalHandlers();  // from here on Ctrl-C ends the run with a partial record
  char setting[192];
  if (isFixedStep(o.integrator))
    std::snprintf(setting, sizeof setting, "step %.4g s = 1/%.0f s%s", o.fixed_step_s, 1 / o.fixed_step_s,
                  o.fixed_step_s < requestedStep_s ? ", capped at the controller's smallest neural delay" : "");
  else std::snprintf(setting, sizeof setting, "accuracy %g", o.accuracy);
  std::fprintf(stderr, "[simulate] %s + %s: %.2f s with %s (%s)\n", model.c_str(), controller.c_str(), o.duration_s,
               toString(o.integrator).c_str(), setting);
  // Progress of long runs only (short runs, e.g. the tests', print nothing more): after 3 s of wall time, one line
  // every 5 simulated seconds.
  double nextProgress_s = 5;
  o.progress = [&](double t_s, double wall_s) {
    if (t_s + 1e-9 < nextProgress_s) return;
    nextProgress_s = (std::floor(t_s / 5 + 1e-9) + 1) * 5;
    if (wall_s < 3 || t_s >= o.duration_s - 1e-9) return;  // the final line says the rest
    const double rtf = t_s / wall_s;
    std::fprintf(stderr, "[simulate] t = %.1f s of %.1f s (%.0f %%), %.1fx real time, %.1f s wall, about %.0f s left\n",
                 t_s, o.duration_s, 100 * t_s / o.duration_s, rtf, wall_s, (o.duration_s - t_s) / rtf);
  };
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, o.record_interval_s > 0 ? &ts : nullptr);
  writeResultFolder(out, o.record_interval_s > 0 ? &ts : nullptr, makeResultSummary(s, model, controller, o));
  std::fprintf(stderr,
               "[simulate] %s: %.2f s simulated, %.2f m at %.3f m/s, %d steps, CoT %.2f J/(kg m), %.1fx real time "
               "(%.2f s wall)%s%s\n",
               s.status.c_str(), s.simulated_time_s, s.distance_m, s.mean_speed_mps, s.steps,
               s.cost_of_transport_J_per_kg_m, s.real_time_factor, s.wall_time_s, s.reason.empty() ? "" : ": ",
               s.reason.c_str());
  if (s.status == "interrupted") {
    std::fprintf(stderr, "[simulate] interrupted by a signal: the partial record of %.2f s is in %s (exit status %d)\n",
                 s.simulated_time_s, out.c_str(), kExitInterrupted);
    return kExitInterrupted;
  }
  return s.status == "unstable" || s.status == "over_budget" ? 1 : 0;
}

}  // namespace bioloco::cli
