#pragma once
/** @file
 * Gait-cycle charts (as Figures 6 and 7 of Wang et al. 2012) rendered offscreen with VTK charts
 * (vtkChartMatrix of vtkChartXY in a vtkContextView) and written to PNG: per panel the simulated mean curve
 * (red; optional ± 1 SD band across cycles) and the human mean (dashed black) with its ± 1 SD band (grey).
 *
 * VTK 9.1 on Debian renders through X even offscreen: run under `xvfb-run -a` when there is no display.
 * Without a display that X can open, writeGaitCyclePlot throws NoDisplayError (instead of VTK aborting).
 * Built only with VTK (BIOLOCO_WITH_VTK).
 */
#include <stdexcept>
#include <string>
#include <vector>

namespace bioloco {

class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** One chart over 0..100 % of the gait cycle; vectors have 101 points (or are empty: not drawn). */
struct CyclePanel {
  std::string title, y_label;
  std::vector<double> sim_mean, sim_sd;
  std::vector<double> human_mean, human_sd;
  double y_min = 0, y_max = 0;  ///< fixed y range when y_max > y_min, else automatic
};

/** True when an X display can be opened ($DISPLAY set and XOpenDisplay succeeds); else false and `why`. */
bool plotDisplayAvailable(std::string* why = nullptr);

/** Renders `panels` in a grid of `columns` columns (row by row from the top) to `png_path`.
 *  Throws NoDisplayError without a display, std::runtime_error if the PNG cannot be written. */
void writeGaitCyclePlot(const std::vector<CyclePanel>& panels, int columns, const std::string& png_path,
                        int width = 1500, int height = 450);

}  // namespace bioloco
