// bioloco export RESULT_DIR --format vtp|mot|sto|grf --out PATH
#include <cstdio>
#include <string>

#include "CommandLine.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/export/OpenSimExport.h"
#include "bioloco/export/VtpSeriesExport.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco export RESULT_DIR --format vtp|mot|sto|grf --out PATH [--model PATH] [--stride N]\n"
    "\n"
    "Exports a result folder of `bioloco simulate` (docs/rendering.md):\n"
    "  vtp  ParaView time series: PATH.pvd and PATH_frames/frame_NNNNN.vtp (segments as polylines, contact\n"
    "       points, MTUs as lines with activation / force_N / fiber_length_norm point data); --stride N keeps\n"
    "       every N-th recorded row\n"
    "  mot  OpenSim coordinates (inDegrees=yes; OpenSim names from the model's clinical_name: pelvis_tilt,\n"
    "       pelvis_tx, pelvis_ty, hip_flexion_r, knee_angle_r, ankle_angle_r, ...)\n"
    "  sto  OpenSim muscle states: /forceset/MTU/activation, fiber_length (m), normalized_fiber_length,\n"
    "       tendon_force (N)\n"
    "  grf  OpenSim ground reactions (ExternalLoads data): per leg r_ground_force_vx/vy/vz (N),\n"
    "       r_ground_force_px/py/pz (m, 3-D application point), r_ground_torque_x/y/z (0)\n"
    "Files are written atomically.\n";
}  // namespace

int runExport(int argc, char** argv) {
  CommandLine cl(argc, argv, 1, {"--format", "--out", "--model", "--stride"}, {"--help"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cl.positional().size() != 1) throw InputError("expected one result folder\n" + std::string(kHelp));
  const std::string format = cl.require("--format"), out = cl.require("--out");
  if (format != "vtp" && format != "mot" && format != "sto" && format != "grf")
    throw InputError("--format: expected vtp, mot, sto or grf, got '" + format + "'");
  const GaitResult result = loadGaitResult(cl.positional()[0], cl.get("--model", ""));
  if (format == "vtp") {
    const int n = writeVtpSeries(result, out, cl.getInt("--stride", 1));
    std::fprintf(stderr, "[export] %s: %d frames\n", out.c_str(), n);
  } else {
    writeOpenSimFile(result, format, out);
    std::fprintf(stderr, "[export] %s: %zu rows\n", out.c_str(), result.table.rows());
  }
  return 0;
}

}  // namespace bioloco::cli
