// bioloco: command-line entry point. Exit status: 0 success, 1 runtime failure, 2 bad input, 130 interrupted.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "CommandLine.h"

namespace {

const bioloco::cli::Command kCommands[] = {
    {"simulate", "simulate a model with a controller (reflex, PD servos, compositions); writes time series and summary.yaml",
     bioloco::cli::runSimulate},
    {"optimize", "optimize controller parameters of a scenario with CMA-ES (threads, checkpoints, --resume)",
     bioloco::cli::runOptimize},
    {"mtu-experiment", "muscle experiments (activation step, twitch, force-length, quick release) on a muscle set",
     bioloco::cli::runMtuExperiment},
    {"metabolics", "metabolic energy rates for muscle states read from CSV (cross-checks)",
     bioloco::cli::runMetabolics},
    {"validate", "standard scores against human gait data; table.md/.csv and report.html with plots", bioloco::cli::runValidate},
    {"render", "render a result with VTK: PNG frames, an Ogg/Theora movie or a gait-cycle filmstrip", bioloco::cli::runRender},
    {"export", "export a result: ParaView time series (.pvd/.vtp), OpenSim coordinates (.mot) or muscle states (.sto)", bioloco::cli::runExport},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: bioloco COMMAND [ARGS]   (bioloco COMMAND --help for details)\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-16s %s\n", c.name, c.summary);
  std::fprintf(out,
               "\nexit status (docs/reliability.md):\n"
               "  0    done (simulate: the run finished, fallen or not)\n"
               "  1    the run failed (simulate: unstable or over its --max-wall-time-s; optimize: a runtime error)\n"
               "  2    bad input (a file, a key, a command-line value or a folder that cannot be used)\n"
               "  130  interrupted by SIGINT (Ctrl-C) or SIGTERM: simulate wrote the partial record\n"
               "       (status: interrupted), optimize its checkpoint (continue with --resume)\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const bioloco::InputError& e) {
      std::fprintf(stderr, "bioloco %s: error: %s\n", c.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bioloco %s: failed: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "bioloco: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}
