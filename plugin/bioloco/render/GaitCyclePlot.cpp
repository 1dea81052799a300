#include "bioloco/render/GaitCyclePlot.h"
#include "bioloco/render/DisplayGuard.h"


#include <cstdlib>
#include <filesystem>

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChart.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>
#include <vtkWindowToImageFilter.h>

namespace bioloco {

bool plotDisplayAvailable(std::string* why) {
  // The same check as `bioloco render` (DISPLAY set, local X socket present), with no Xlib calls: an earlier
  // probe that dlopen'ed libX11 and opened and closed a display crashed now and then under parallel tests.
  try {
    requireDisplay();
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

namespace {
vtkSmartPointer<vtkDoubleArray> column(const char* name, const std::vector<double>& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  for (double x : v) a->InsertNextValue(x);
  return a;
}

void addBand(vtkChart* chart, const std::vector<double>& mean, const std::vector<double>& sd, double r, double g,
             double b, double alpha) {
  vtkNew<vtkTable> t;
  std::vector<double> x(mean.size()), lo(mean.size()), hi(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i) x[i] = double(i), lo[i] = mean[i] - sd[i], hi[i] = mean[i] + sd[i];
  t->AddColumn(column("x", x));
  t->AddColumn(column("lo", lo));
  t->AddColumn(column("hi", hi));
  auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
  area->SetInputData(t);
  area->SetInputArray(0, "x");
  area->SetInputArray(1, "lo");
  area->SetInputArray(2, "hi");
  area->GetBrush()->SetColorF(r, g, b, alpha);
  area->SetLabel("± 1 SD");
}

void addLine(vtkChart* chart, const std::vector<double>& y, const char* label, unsigned char r, unsigned char g,
             unsigned char b, float width, bool dashed) {
  vtkNew<vtkTable> t;
  std::vector<double> x(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) x[i] = double(i);
  t->AddColumn(column("x", x));
  t->AddColumn(column(label, y));
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(t, 0, 1);
  line->SetColor(r, g, b, 255);
  line->SetWidth(width);
  if (dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
}
}  // namespace

void writeGaitCyclePlot(const std::vector<CyclePanel>& panels, int columns, const std::string& png_path, int width,
                        int height) {
  std::string why;
  if (!plotDisplayAvailable(&why)) throw NoDisplayError("gait-cycle plot " + png_path + ": " + why);
  if (panels.empty() || columns < 1) throw std::invalid_argument("writeGaitCyclePlot: no panels");
  const int rows = (int(panels.size()) + columns - 1) / columns;

  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  vtkNew<vtkChartMatrix> matrix;
  view->GetScene()->AddItem(matrix);
  matrix->SetSize(vtkVector2i(columns, rows));
  matrix->SetGutter(vtkVector2f(60.f, 60.f));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const CyclePanel& p = panels[k];
    vtkChart* chart = matrix->GetChart(vtkVector2i(int(k) % columns, rows - 1 - int(k) / columns));
    chart->SetTitle(p.title);
    chart->GetTitleProperties()->SetFontSize(14);
    if (!p.human_mean.empty() && p.human_sd.size() == p.human_mean.size())
      addBand(chart, p.human_mean, p.human_sd, 0.55, 0.55, 0.55, 0.35);
    if (!p.sim_mean.empty() && p.sim_sd.size() == p.sim_mean.size())
      addBand(chart, p.sim_mean, p.sim_sd, 0.85, 0.3, 0.3, 0.25);
    if (!p.human_mean.empty()) addLine(chart, p.human_mean, "human mean", 0, 0, 0, 2.0f, true);
    if (!p.sim_mean.empty()) addLine(chart, p.sim_mean, "simulation", 200, 20, 20, 2.5f, false);
    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    x->SetTitle("% gait cycle");
    x->SetBehavior(vtkAxis::FIXED);
    x->SetRange(0, 100);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    y->SetTitle(p.y_label);
    if (p.y_max > p.y_min) {
      y->SetBehavior(vtkAxis::FIXED);
      y->SetRange(p.y_min, p.y_max);
    }
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png_path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (!std::filesystem::is_regular_file(png_path) || std::filesystem::file_size(png_path) == 0)
    throw std::runtime_error("gait-cycle plot: could not write " + png_path);
}

}  // namespace bioloco
