#include "bioloco/render/GaitScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "bioloco/io/AtomicFile.h"
#include "bioloco/render/DisplayGuard.h"
#include "bioloco/core/Units.h"

namespace bioloco {

template <class T>
using Ptr = vtkSmartPointer<T>;
template <class T>
Ptr<T> make() { return Ptr<T>::New(); }

bool parseCameraMode(const std::string& t, CameraMode* out) {
  if (t == "side") *out = CameraMode::Side;
  else if (t == "follow") *out = CameraMode::Follow;
  else if (t == "front") *out = CameraMode::Front;
  else return false;
  return true;
}

const char* cameraModeName(CameraMode m) {
  switch (m) {
    case CameraMode::Side: return "side";
    case CameraMode::Follow: return "follow";
    case CameraMode::Front: return "front";
  }
  return "?";
}

namespace {

/** Polylines (or points) accumulated per frame, drawn as tubes (or spheres). */
struct Layer {
  Ptr<vtkPoints> points = make<vtkPoints>();
  Ptr<vtkCellArray> cells = make<vtkCellArray>();
  Ptr<vtkFloatArray> scalars;   // optional point scalars
  Ptr<vtkPolyData> data = make<vtkPolyData>();
  Ptr<vtkPolyDataMapper> mapper = make<vtkPolyDataMapper>();
  Ptr<vtkActor> actor = make<vtkActor>();
  bool lines = true;

  Layer(vtkRenderer* r, bool as_lines, double radius, const double rgb[3], bool with_scalars, int sides = 14) : lines(as_lines) {
    data->SetPoints(points);
    if (with_scalars) {
      scalars = make<vtkFloatArray>();
      scalars->SetName("activation");
      data->GetPointData()->SetScalars(scalars);
    }
    if (lines) {
      data->SetLines(cells);
      auto tube = make<vtkTubeFilter>();
      tube->SetInputData(data);
      tube->SetRadius(radius);
      tube->SetNumberOfSides(sides);
      tube->CappingOn();
      mapper->SetInputConnection(tube->GetOutputPort());
    } else {
      auto sphere = make<vtkSphereSource>();
      sphere->SetRadius(radius);
      sphere->SetThetaResolution(16);
      sphere->SetPhiResolution(12);
      auto glyph = make<vtkGlyph3D>();
      glyph->SetInputData(data);
      glyph->SetSourceConnection(sphere->GetOutputPort());
      glyph->SetScaleModeToDataScalingOff();
      mapper->SetInputConnection(glyph->GetOutputPort());
    }
    if (!with_scalars) mapper->ScalarVisibilityOff();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetSpecular(0.2);
    r->AddActor(actor);
  }
  void clear() {
    points->Reset();
    cells->Reset();
    if (scalars) scalars->Reset();
    modified();
  }
  void modified() {
    points->Modified();
    cells->Modified();
    if (scalars) scalars->Modified();
    data->Modified();
  }
  void addLine(const std::vector<SimTK::Vec3>& pts, double scalar = 0) {
    if (pts.size() < 2) return;
    cells->InsertNextCell(vtkIdType(pts.size()));
    for (const auto& p : pts) {
      cells->InsertCellPoint(points->InsertNextPoint(p[0], p[1], p[2]));
      if (scalars) scalars->InsertNextValue(float(scalar));
    }
  }
  void addPoint(const SimTK::Vec3& p) { points->InsertNextPoint(p[0], p[1], p[2]); }
};

}  // namespace

struct GaitScene::Impl {
  SceneOptions o;
  Ptr<vtkRenderWindow> window = make<vtkRenderWindow>();
  Ptr<vtkRenderer> renderer = make<vtkRenderer>();
  Ptr<vtkLookupTable> lut = make<vtkLookupTable>();
  std::unique_ptr<Layer> trunk, leg0, leg1, joints, contacts, mtus, grf, com, trail;
  Ptr<vtkTextActor> label = make<vtkTextActor>();
  Ptr<vtkWindowToImageFilter> grab = make<vtkWindowToImageFilter>();
};

GaitScene::GaitScene(const SceneOptions& o) : impl_(std::make_unique<Impl>()) {
  requireDisplay();
  Impl& m = *impl_;
  m.o = o;
  m.window->SetOffScreenRendering(1);
  m.window->SetSize(o.width, o.height);
  m.window->SetMultiSamples(0);
  m.window->AddRenderer(m.renderer);
  m.renderer->SetBackground(0.97, 0.97, 0.99);
  m.renderer->SetBackground2(0.78, 0.84, 0.92);
  m.renderer->GradientBackgroundOn();

  // Activation colors: blue-grey (0) to red (1).
  m.lut->SetNumberOfTableValues(256);
  m.lut->SetTableRange(0, 1);
  for (int i = 0; i < 256; ++i) {
    const double s = i / 255.0;
    m.lut->SetTableValue(i, 0.55 + 0.40 * s, 0.62 - 0.52 * s, 0.85 - 0.75 * s, 1.0);
  }
  m.lut->Build();

  const double trunk_rgb[] = {0.55, 0.55, 0.58}, leg0_rgb[] = {0.90, 0.84, 0.72}, leg1_rgb[] = {0.60, 0.54, 0.46},
               joint_rgb[] = {0.25, 0.25, 0.28}, contact_rgb[] = {0.85, 0.15, 0.1}, grf_rgb[] = {0.1, 0.65, 0.2},
               com_rgb[] = {0.95, 0.8, 0.05}, trail_rgb[] = {0.85, 0.6, 0.0}, none[] = {1, 1, 1};
  vtkRenderer* r = m.renderer;
  m.trunk = std::make_unique<Layer>(r, true, 0.07, trunk_rgb, false, 20);
  m.leg0 = std::make_unique<Layer>(r, true, 0.035, leg0_rgb, false);
  m.leg1 = std::make_unique<Layer>(r, true, 0.035, leg1_rgb, false);
  m.joints = std::make_unique<Layer>(r, false, 0.045, joint_rgb, false);
  m.contacts = std::make_unique<Layer>(r, false, 0.02, contact_rgb, false);
  m.mtus = std::make_unique<Layer>(r, true, 0.012, none, true, 10);
  m.mtus->mapper->SetLookupTable(m.lut);
  m.mtus->mapper->SetScalarRange(0, 1);
  m.mtus->mapper->SetScalarModeToUsePointData();
  m.grf = std::make_unique<Layer>(r, true, 0.012, grf_rgb, false, 10);
  m.com = std::make_unique<Layer>(r, false, 0.05, com_rgb, false);
  m.trail = std::make_unique<Layer>(r, true, 0.006, trail_rgb, false, 8);
  m.grf->actor->SetVisibility(o.grf_arrows);
  m.trail->actor->SetVisibility(o.com_trail);
  m.com->actor->SetVisibility(o.com_trail);

  // Ground: a light plane and a 0.5 m grid of lines on it.
  const double g = o.ground_height_m, z0 = o.grid_z_min_m, z1 = o.grid_z_max_m;
  auto plane = make<vtkPlaneSource>();
  plane->SetOrigin(o.grid_x_min_m, g - 0.002, z0);
  plane->SetPoint1(o.grid_x_min_m, g - 0.002, z1);   // point order: normal +y (lit from above)
  plane->SetPoint2(o.grid_x_max_m, g - 0.002, z0);
  auto plane_mapper = make<vtkPolyDataMapper>();
  plane_mapper->SetInputConnection(plane->GetOutputPort());
  auto plane_actor = make<vtkActor>();
  plane_actor->SetMapper(plane_mapper);
  plane_actor->GetProperty()->SetColor(0.88, 0.87, 0.82);
  plane_actor->GetProperty()->SetAmbient(0.85);  // the headlight grazes the ground
  plane_actor->GetProperty()->SetDiffuse(0.15);
  r->AddActor(plane_actor);
  auto grid = make<vtkPlaneSource>();
  grid->SetOrigin(o.grid_x_min_m, g, z0);
  grid->SetPoint1(o.grid_x_min_m, g, z1);
  grid->SetPoint2(o.grid_x_max_m, g, z0);
  grid->SetResolution(int(std::lround((z1 - z0) / 0.5)), int(std::lround((o.grid_x_max_m - o.grid_x_min_m) / 0.5)));
  auto grid_mapper = make<vtkPolyDataMapper>();
  grid_mapper->SetInputConnection(grid->GetOutputPort());
  auto grid_actor = make<vtkActor>();
  grid_actor->SetMapper(grid_mapper);
  grid_actor->GetProperty()->SetRepresentationToWireframe();
  grid_actor->GetProperty()->SetColor(0.55, 0.55, 0.55);
  grid_actor->GetProperty()->SetLighting(false);
  r->AddActor(grid_actor);

  if (o.color_bar) {
    auto bar = make<vtkScalarBarActor>();
    bar->SetLookupTable(m.lut);
    bar->SetTitle("activation");
    bar->SetNumberOfLabels(3);
    bar->SetOrientationToVertical();
    bar->SetWidth(0.06);
    bar->SetHeight(0.35);
    bar->SetPosition(0.92, 0.55);
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetTitleTextProperty()->SetFontSize(14);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->UnconstrainedFontSizeOn();
    r->AddActor2D(bar);
  }
  m.label->GetTextProperty()->SetFontSize(std::max(12, o.height / 30));
  m.label->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
  m.label->SetPosition(12, 12);
  m.label->SetVisibility(o.time_label);
  r->AddActor2D(m.label);
  m.grab->SetInput(m.window);
  m.grab->SetInputBufferTypeToRGB();
  m.grab->ReadFrontBufferOff();
}

GaitScene::~GaitScene() = default;

int GaitScene::width() const { return impl_->o.width; }
int GaitScene::height() const { return impl_->o.height; }

void GaitScene::clearPoses() {
  Impl& m = *impl_;
  for (Layer* l : {m.trunk.get(), m.leg0.get(), m.leg1.get(), m.joints.get(), m.contacts.get(), m.mtus.get(),
                   m.grf.get(), m.com.get()})
    l->clear();
}

void GaitScene::addPose(const BodyPose& p, const SimTK::Vec3& off) {
  Impl& m = *impl_;
  auto shifted = [&](std::vector<SimTK::Vec3> v) {
    for (auto& x : v) x += off;
    return v;
  };
  for (const auto& s : p.segments) {
    Layer* l = s.leg < 0 ? m.trunk.get() : s.leg == 0 ? m.leg0.get() : m.leg1.get();
    l->addLine(shifted(s.points));
  }
  for (const auto& j : p.joints) m.joints->addPoint(j.position + off);
  for (const auto& c : p.contacts) m.contacts->addPoint(c.position + off);
  for (const auto& u : p.mtus) m.mtus->addLine(shifted({u.origin, u.insertion}), u.activation);
  for (const auto& g : p.grfs) {
    if (g.force_N.norm() < 1.0) continue;
    m.grf->addLine(shifted({g.point, g.point + g.force_N / m.o.body_weight_N}));
  }
  m.com->addPoint(p.com + off);
  for (Layer* l : {m.trunk.get(), m.leg0.get(), m.leg1.get(), m.joints.get(), m.contacts.get(), m.mtus.get(),
                   m.grf.get(), m.com.get()})
    l->modified();
}

void GaitScene::setComTrail(const std::vector<SimTK::Vec3>& pts) {
  impl_->trail->clear();
  impl_->trail->addLine(pts);
  impl_->trail->modified();
}

void GaitScene::setLabel(const std::string& text) { impl_->label->SetInput(text.c_str()); }

void GaitScene::setCamera(CameraMode mode, const SimTK::Vec3& f, double x_min, double x_max) {
  vtkCamera* c = impl_->renderer->GetActiveCamera();
  const double view_angle = 30.0, aspect = double(impl_->o.width) / impl_->o.height;
  c->SetViewAngle(view_angle);
  const double t = std::tan(view_angle / 2 * kRadPerDeg);
  switch (mode) {
    case CameraMode::Side: {
      const double cx = 0.5 * (x_min + x_max), w = std::max(x_max - x_min + 1.2, 2.0);
      const double d = std::max(w / aspect, 2.0) / (2 * t);
      c->SetFocalPoint(cx, 0.8, f[2]);
      c->SetPosition(cx, 1.0, f[2] + d);
      break;
    }
    case CameraMode::Follow: {
      const double d = std::max(3.5 / aspect, 2.1) / (2 * t);
      c->SetFocalPoint(f[0], 0.85, f[2]);
      c->SetPosition(f[0], 1.05, f[2] + d);
      break;
    }
    case CameraMode::Front: {
      const double d = 2.1 / (2 * t) + 0.2;
      c->SetFocalPoint(f[0], 0.85, f[2]);
      c->SetPosition(f[0] + d, 1.25, f[2]);
      break;
    }
  }
  c->SetViewUp(0, 1, 0);
  impl_->renderer->ResetCameraClippingRange();
}

vtkImageData* GaitScene::capture() {
  Impl& m = *impl_;
  m.window->Render();
  m.grab->Modified();
  m.grab->Update();
  return m.grab->GetOutput();
}

std::vector<unsigned char> GaitScene::captureRgb() {
  vtkImageData* img = capture();
  int dims[3];
  img->GetDimensions(dims);
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  const int comps = img->GetNumberOfScalarComponents();
  std::vector<unsigned char> rgb(std::size_t(dims[0]) * dims[1] * 3);
  for (std::size_t i = 0; i < std::size_t(dims[0]) * dims[1]; ++i)
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = p[comps * i + std::min(k, comps - 1)];
  return rgb;
}

void GaitScene::writePng(const std::string& path) {
  vtkImageData* img = capture();
  auto w = make<vtkPNGWriter>();
  w->SetInputData(img);
  w->WriteToMemoryOn();
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  writeFileAtomically(path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                        std::size_t(bytes->GetNumberOfTuples() * bytes->GetNumberOfComponents())));
}

}  // namespace bioloco
