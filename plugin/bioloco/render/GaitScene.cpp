#include "bioloco/render/GaitScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCapsuleSource.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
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

  Layer(const std::vector<vtkRenderer*>& renderers, bool as_lines, double radius, const double rgb[3], bool with_scalars,
        int sides = 14)
      : lines(as_lines) {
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
    for (vtkRenderer* r : renderers) r->AddActor(actor);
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

/** One body of one pose: its drawing volume (unit geometry scaled and placed by the actor's matrix). */
struct SegmentActor {
  std::string body;
  SegmentShape::Kind kind = SegmentShape::Kind::Capsule;
  SimTK::Vec3 half_size{-1};
  int side = -1;
  Ptr<vtkActor> actor = make<vtkActor>();
  Ptr<vtkPolyDataMapper> mapper = make<vtkPolyDataMapper>();
  Ptr<vtkMatrix4x4> matrix = make<vtkMatrix4x4>();

  /** Geometry of the shape in its own frame S (capsule and box at their size; ellipsoid a unit sphere). */
  void build(const SegmentShape& s) {
    vtkAlgorithm* src = nullptr;
    Ptr<vtkCapsuleSource> capsule;
    Ptr<vtkSphereSource> sphere;
    Ptr<vtkCubeSource> box;
    switch (s.kind) {
      case SegmentShape::Kind::Capsule:
        capsule = make<vtkCapsuleSource>();
        capsule->SetRadius(s.half_size_m[0]);
        capsule->SetCylinderLength(2 * s.half_size_m[1]);
        capsule->SetThetaResolution(20);
        capsule->SetPhiResolution(12);
        src = capsule;
        break;
      case SegmentShape::Kind::Ellipsoid:
        sphere = make<vtkSphereSource>();
        sphere->SetRadius(1.0);
        sphere->SetThetaResolution(28);
        sphere->SetPhiResolution(20);
        src = sphere;
        break;
      case SegmentShape::Kind::Box:
        box = make<vtkCubeSource>();
        box->SetXLength(2 * s.half_size_m[0]);
        box->SetYLength(2 * s.half_size_m[1]);
        box->SetZLength(2 * s.half_size_m[2]);
        src = box;
        break;
    }
    mapper->SetInputConnection(src->GetOutputPort());
    mapper->ScalarVisibilityOff();
    actor->SetMapper(mapper);
    actor->SetUserMatrix(matrix);
    kind = s.kind;
    half_size = s.half_size_m;
  }
  /** Places the actor: Ground ← S, with the ellipsoid's semi-axes as the scale of its columns. */
  void place(const SegmentShape& s, const SimTK::Vec3& offset) {
    const SimTK::Rotation& R = s.frame.R();
    const SimTK::Vec3 p = s.frame.p() + offset;
    const SimTK::Vec3 scale = s.kind == SegmentShape::Kind::Ellipsoid ? s.half_size_m : SimTK::Vec3(1);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) matrix->SetElement(i, j, R[i][j] * scale[j]);
      matrix->SetElement(i, 3, p[i]);
    }
    matrix->Modified();
    actor->Modified();
  }
};

}  // namespace

SimTK::Vec3 segmentColor(const PoseSegment& s) {
  if (s.side == 0) return {0.93, 0.86, 0.72};
  if (s.side > 0) return {0.56, 0.49, 0.41};
  if (s.root) return {0.55, 0.55, 0.58};
  if (s.has_children) return {0.70, 0.70, 0.74};
  return {0.86, 0.76, 0.66};
}

struct GaitScene::Impl {
  SceneOptions o;
  Ptr<vtkRenderWindow> window = make<vtkRenderWindow>();
  std::vector<Ptr<vtkRenderer>> renderers;
  std::vector<vtkRenderer*> raw;
  Ptr<vtkLookupTable> lut = make<vtkLookupTable>();
  std::unique_ptr<Layer> joints, contacts, mtus, grf, com, trail;
  std::vector<std::unique_ptr<SegmentActor>> segments;   // pool: the first `used` are shown
  std::size_t used = 0;
  Ptr<vtkTextActor> label = make<vtkTextActor>();
  std::vector<Ptr<vtkTextActor>> titles;
  Ptr<vtkWindowToImageFilter> grab = make<vtkWindowToImageFilter>();
};

GaitScene::GaitScene(const SceneOptions& o) : impl_(std::make_unique<Impl>()) {
  requireDisplay();
  Impl& m = *impl_;
  m.o = o;
  m.window->SetOffScreenRendering(1);
  m.window->SetSize(o.width, o.height);
  m.window->SetMultiSamples(0);
  m.window->SetAlphaBitPlanes(1);
  const int views = std::clamp(o.viewports, 1, 2);
  for (int v = 0; v < views; ++v) {
    auto r = make<vtkRenderer>();
    r->SetViewport(double(v) / views, 0, double(v + 1) / views, 1);
    r->SetBackground(0.97, 0.97, 0.99);
    r->SetBackground2(0.78, 0.84, 0.92);
    r->GradientBackgroundOn();
    r->SetUseDepthPeeling(1);   // translucent segment volumes drawn in depth order
    r->SetMaximumNumberOfPeels(6);
    r->SetOcclusionRatio(0.05);
    m.window->AddRenderer(r);
    m.renderers.push_back(r);
    m.raw.push_back(r);
    auto title = make<vtkTextActor>();
    title->GetTextProperty()->SetFontSize(std::max(12, o.height / 30));
    title->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
    title->GetTextProperty()->SetVerticalJustificationToTop();
    title->SetPosition(12, o.height - 12);
    title->SetVisibility(false);
    r->AddActor2D(title);
    m.titles.push_back(title);
  }

  // Activation colors: blue-grey (0) to red (1).
  m.lut->SetNumberOfTableValues(256);
  m.lut->SetTableRange(0, 1);
  for (int i = 0; i < 256; ++i) {
    const double s = i / 255.0;
    m.lut->SetTableValue(i, 0.55 + 0.40 * s, 0.62 - 0.52 * s, 0.85 - 0.75 * s, 1.0);
  }
  m.lut->Build();

  const double joint_rgb[] = {0.25, 0.25, 0.28}, contact_rgb[] = {0.85, 0.15, 0.1}, grf_rgb[] = {0.1, 0.65, 0.2},
               com_rgb[] = {0.95, 0.8, 0.05}, trail_rgb[] = {0.85, 0.6, 0.0}, none[] = {1, 1, 1};
  const std::vector<vtkRenderer*>& r = m.raw;
  m.joints = std::make_unique<Layer>(r, false, 0.028, joint_rgb, false);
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
  for (vtkRenderer* v : r) v->AddActor(plane_actor);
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
  for (vtkRenderer* v : r) v->AddActor(grid_actor);

  if (o.color_bar) {
    auto bar = make<vtkScalarBarActor>();
    bar->SetLookupTable(m.lut);
    bar->SetTitle("activation");
    bar->SetNumberOfLabels(3);
    bar->SetOrientationToVertical();
    bar->SetWidth(0.06);
    bar->SetHeight(0.35);
    bar->SetPosition(views == 2 ? 0.84 : 0.92, 0.55);   // two viewports: room for the title in the half
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetTitleTextProperty()->SetFontSize(14);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->UnconstrainedFontSizeOn();
    r.back()->AddActor2D(bar);
  }
  m.label->GetTextProperty()->SetFontSize(std::max(12, o.height / 30));
  m.label->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
  m.label->SetPosition(12, 12);
  m.label->SetVisibility(o.time_label);
  r.front()->AddActor2D(m.label);
  m.grab->SetInput(m.window);
  m.grab->SetInputBufferTypeToRGB();
  m.grab->ReadFrontBufferOff();
}

GaitScene::~GaitScene() = default;

int GaitScene::width() const { return impl_->o.width; }
int GaitScene::height() const { return impl_->o.height; }

void GaitScene::clearPoses() {
  Impl& m = *impl_;
  for (Layer* l : {m.joints.get(), m.contacts.get(), m.mtus.get(), m.grf.get(), m.com.get()}) l->clear();
  for (auto& a : m.segments) a->actor->SetVisibility(false);
  m.used = 0;
}

void GaitScene::addPose(const BodyPose& p, const SimTK::Vec3& off) {
  Impl& m = *impl_;
  auto shifted = [&](std::vector<SimTK::Vec3> v) {
    for (auto& x : v) x += off;
    return v;
  };
  for (const auto& s : p.segments) {
    if (m.used == m.segments.size()) {
      auto a = std::make_unique<SegmentActor>();
      for (vtkRenderer* r : m.raw) r->AddActor(a->actor);
      m.segments.push_back(std::move(a));
    }
    SegmentActor& a = *m.segments[m.used++];
    if (a.kind != s.shape.kind || a.half_size != s.shape.half_size_m) a.build(s.shape);
    a.body = s.body;
    a.side = s.side;
    const SimTK::Vec3 rgb = segmentColor(s);
    vtkProperty* prop = a.actor->GetProperty();
    prop->SetColor(rgb[0], rgb[1], rgb[2]);
    prop->SetOpacity(m.o.segment_opacity);
    prop->SetSpecular(0.15);
    prop->SetSpecularPower(20);
    a.place(s.shape, off);
    a.actor->SetVisibility(true);
  }
  for (const auto& j : p.joints) m.joints->addPoint(j.position + off);
  for (const auto& c : p.contacts) m.contacts->addPoint(c.position + off);
  for (const auto& u : p.mtus) m.mtus->addLine(shifted({u.origin, u.insertion}), u.activation);
  for (const auto& g : p.grfs) {
    if (g.force_N.norm() < 1.0) continue;
    m.grf->addLine(shifted({g.point, g.point + g.force_N / m.o.body_weight_N}));
  }
  m.com->addPoint(p.com + off);
  for (Layer* l : {m.joints.get(), m.contacts.get(), m.mtus.get(), m.grf.get(), m.com.get()}) l->modified();
}

void GaitScene::setComTrail(const std::vector<SimTK::Vec3>& pts) {
  impl_->trail->clear();
  impl_->trail->addLine(pts);
  impl_->trail->modified();
}

void GaitScene::setLabel(const std::string& text) { impl_->label->SetInput(text.c_str()); }

void GaitScene::setCamera(CameraMode mode, const SimTK::Vec3& f, double lo, double hi, int viewport, bool parallel) {
  Impl& m = *impl_;
  if (viewport < 0 || viewport >= int(m.renderers.size())) return;
  vtkRenderer* r = m.renderers[viewport];
  double vp[4];
  r->GetViewport(vp);
  const double aspect = (vp[2] - vp[0]) * m.o.width / ((vp[3] - vp[1]) * m.o.height);
  const CameraPlacement p = placeCamera(mode, f, lo, hi, aspect, parallel);
  vtkCamera* c = r->GetActiveCamera();
  c->SetViewAngle(p.view_angle_deg);
  c->SetParallelProjection(p.parallel_half_height_m > 0);
  if (p.parallel_half_height_m > 0) c->SetParallelScale(p.parallel_half_height_m);
  c->SetFocalPoint(p.focal_point[0], p.focal_point[1], p.focal_point[2]);
  c->SetPosition(p.position[0], p.position[1], p.position[2]);
  c->SetViewUp(p.view_up[0], p.view_up[1], p.view_up[2]);
  r->ResetCameraClippingRange();
}

CameraPlacement GaitScene::camera(int viewport) const {
  CameraPlacement p;
  if (viewport < 0 || viewport >= int(impl_->renderers.size())) return p;
  vtkCamera* c = impl_->renderers[viewport]->GetActiveCamera();
  double v[3];
  c->GetPosition(v);
  p.position = {v[0], v[1], v[2]};
  c->GetFocalPoint(v);
  p.focal_point = {v[0], v[1], v[2]};
  c->GetViewUp(v);
  p.view_up = {v[0], v[1], v[2]};
  p.view_angle_deg = c->GetViewAngle();
  p.parallel_half_height_m = c->GetParallelProjection() ? c->GetParallelScale() : 0.0;
  return p;
}

void GaitScene::setViewTitle(int viewport, const std::string& text) {
  if (viewport < 0 || viewport >= int(impl_->titles.size())) return;
  impl_->titles[viewport]->SetInput(text.c_str());
  impl_->titles[viewport]->SetVisibility(!text.empty());
}

std::vector<SceneSegment> GaitScene::segments() const {
  std::vector<SceneSegment> out;
  for (std::size_t i = 0; i < impl_->used; ++i) {
    const SegmentActor& a = *impl_->segments[i];
    SceneSegment s;
    s.body = a.body;
    s.kind = a.kind;
    s.side = a.side;
    a.actor->GetBounds(s.bounds);
    double rgb[3];
    a.actor->GetProperty()->GetColor(rgb);
    s.rgb = {rgb[0], rgb[1], rgb[2]};
    s.opacity = a.actor->GetProperty()->GetOpacity();
    out.push_back(s);
  }
  return out;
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
