// The colored plate scene (see SurfacePipeline.hpp).
#include "SurfacePipeline.hpp"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkLineSource.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkCoordinate.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "BodyMarks.hpp"
#include "CameraPresets.hpp"
#include "ColorMap.hpp"
#include "MidSurface.hpp"
#include "ModelMarks.hpp"
#include "SurfacePolyData.hpp"

namespace ancf::render {

namespace {

/// Several sampled surfaces as one (points appended, triangles renumbered, fields by name).
SampledSurface mergeSurfaces(std::vector<SampledSurface>& parts) {
  if (parts.size() == 1) return std::move(parts[0]);
  SampledSurface all;
  all.fieldNames = parts.at(0).fieldNames;
  all.fields.resize(all.fieldNames.size());
  for (const SampledSurface& p : parts) {
    const int offset = all.pointCount();
    all.points.insert(all.points.end(), p.points.begin(), p.points.end());
    for (int t : p.triangles) all.triangles.push_back(t + offset);
    for (size_t f = 0; f < all.fields.size(); ++f)
      all.fields[f].insert(all.fields[f].end(), p.fields[f].begin(), p.fields[f].end());
    all.sourceElement.insert(all.sourceElement.end(), p.sourceElement.begin(), p.sourceElement.end());
    all.sourceXi.insert(all.sourceXi.end(), p.sourceXi.begin(), p.sourceXi.end());
    all.sourceEta.insert(all.sourceEta.end(), p.sourceEta.begin(), p.sourceEta.end());
  }
  return all;
}

void append(SampledLines& all, const SampledLines& p) {
  const int offset = static_cast<int>(all.points.size() / 3);
  all.points.insert(all.points.end(), p.points.begin(), p.points.end());
  for (std::vector<int> line : p.lines) {
    for (int& i : line) i += offset;
    all.lines.push_back(std::move(line));
  }
}

void append(SampledQuads& all, const SampledQuads& p) {
  const int offset = static_cast<int>(all.points.size() / 3);
  all.points.insert(all.points.end(), p.points.begin(), p.points.end());
  for (int i : p.quads) all.quads.push_back(i + offset);
}

}  // namespace

struct PreparedFrame {
  vtkSmartPointer<vtkPolyData> surface, faces[2], walls, edges;  ///< faces, walls: null without thickness
  std::array<double, 6> bounds{};
  std::shared_ptr<const VecX> lastState;  ///< as drawn (the deformation scaled)
  double t = 0;
  int sampling = 0;
};

struct SurfacePipeline::Impl {
  const Model& model;
  RenderOptions opt;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkPolyDataNormals> normals, faceNormals[2];
  vtkSmartPointer<vtkPolyDataMapper> surfaceMapper, edgeMapper, glyphMapper[3], faceMapper[2], wallMapper;
  vtkSmartPointer<vtkActor> surfaceActor, edgeActor, glyphActor[3], faceActor[2], wallActor;
  vtkSmartPointer<vtkGlyph3D> glyph[3];
  vtkSmartPointer<vtkLookupTable> lut, barLut;  ///< barLut: the same colors over the labels' range
  std::string colorMap;                         ///< resolved for the field (never "auto")
  std::unique_ptr<ModelMarks> marks;
  std::unique_ptr<BodyMarks> bodies;
  vtkSmartPointer<vtkScalarBarActor> bar;
  vtkSmartPointer<vtkTextActor> text;
  bool cameraFixed = false;
  std::string timeLabel;  ///< empty: "t = … s"

  static void checkField(const std::string& field) {
    const auto& names = surfaceFieldNames();
    if (std::find(names.begin(), names.end(), field) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown field \"" + field + "\"; the fields are " + list);
    }
  }

  Impl(const Model& m, RenderOptions o) : model(m), opt(std::move(o)) {
    checkField(opt.field);
    checkColorMap(opt.colorMap);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(1, 1, 1);
    renderer->SetBackground2(0.82, 0.86, 0.92);
    renderer->GradientBackgroundOn();

    renderer->SetTwoSidedLighting(true);  // the back face of the sheet lit as the front
    lut = vtkSmartPointer<vtkLookupTable>::New();
    barLut = vtkSmartPointer<vtkLookupTable>::New();
    fillColors();
    auto empty = vtkSmartPointer<vtkPolyData>::New();  // until the first update()
    addSurface(empty);
    addThickness(empty);
    addEdges(empty);
    addGradientArrows(empty);
    addScalarBarAndText();
    marks = std::make_unique<ModelMarks>(model, renderer);
    marks->setNodeLabels(opt.nodeLabels);
    marks->setConstraints(opt.constraints);
    marks->setLoads(opt.loads);
    applyRange(opt.range[0], opt.range[1]);
  }

  /// The mid-surface, smoothly shaded and colored by the field.
  void addSurface(vtkPolyData* empty) {
    normals = vtkSmartPointer<vtkPolyDataNormals>::New();  // smooth shading of the curved sheet
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->ComputePointNormalsOn();
    normals->SetInputData(empty);
    surfaceMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    surfaceMapper->SetInputConnection(normals->GetOutputPort());
    surfaceMapper->SetLookupTable(lut);
    surfaceMapper->SetScalarModeToUsePointFieldData();
    surfaceMapper->SelectColorArray(opt.field.c_str());
    surfaceMapper->SetColorModeToMapScalars();
    surfaceMapper->ScalarVisibilityOn();
    surfaceMapper->SetResolveCoincidentTopologyToPolygonOffset();
    surfaceMapper->SetScalarRange(opt.range[0], opt.range[1]);
    lut->SetRange(opt.range[0], opt.range[1]);
    surfaceMapper->UseLookupTableScalarRangeOff();
    surfaceActor = vtkSmartPointer<vtkActor>::New();
    surfaceActor->SetMapper(surfaceMapper);
    surfaceActor->GetProperty()->SetInterpolationToGouraud();
    surfaceActor->GetProperty()->BackfaceCullingOff();
    renderer->AddActor(surfaceActor);
  }

  /// The faces and walls of a thickness (hidden until a frame has them).
  void addThickness(vtkPolyData* empty) {
    for (int k = 0; k < 2; ++k) {  // bottom (ζ = −½) and top (ζ = +½) faces, same coloring
      faceNormals[k] = vtkSmartPointer<vtkPolyDataNormals>::New();
      faceNormals[k]->SplittingOff();
      faceNormals[k]->ConsistencyOn();
      faceNormals[k]->SetInputData(empty);
      faceMapper[k] = vtkSmartPointer<vtkPolyDataMapper>::New();
      faceMapper[k]->SetInputConnection(faceNormals[k]->GetOutputPort());
      faceMapper[k]->SetLookupTable(lut);
      faceMapper[k]->SetScalarModeToUsePointFieldData();
      faceMapper[k]->SelectColorArray(opt.field.c_str());
      faceMapper[k]->SetColorModeToMapScalars();
      faceMapper[k]->UseLookupTableScalarRangeOn();
      faceActor[k] = vtkSmartPointer<vtkActor>::New();
      faceActor[k]->SetMapper(faceMapper[k]);
      faceActor[k]->GetProperty()->SetInterpolationToGouraud();
      faceActor[k]->SetVisibility(false);
      renderer->AddActor(faceActor[k]);
    }
    wallMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    wallMapper->ScalarVisibilityOff();
    wallMapper->SetInputData(empty);
    wallActor = vtkSmartPointer<vtkActor>::New();
    wallActor->SetMapper(wallMapper);
    wallActor->GetProperty()->SetColor(0.55, 0.57, 0.6);
    wallActor->SetVisibility(false);
    renderer->AddActor(wallActor);
  }

  /// The element edges (at the mid-surface).
  void addEdges(vtkPolyData* empty) {
    edgeMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    edgeMapper->ScalarVisibilityOff();
    edgeMapper->SetInputData(empty);
    edgeActor = vtkSmartPointer<vtkActor>::New();
    edgeActor->SetMapper(edgeMapper);
    edgeActor->GetProperty()->SetColor(0.1, 0.1, 0.1);
    // Wide lines take a geometry shader: one pixel wide on big meshes, where they are many.
    edgeActor->GetProperty()->SetLineWidth(model.mesh.nodeCount() > 100 ? 1.0 : 1.5);
    edgeActor->GetProperty()->LightingOff();
    edgeActor->SetVisibility(opt.edges);
    renderer->AddActor(edgeActor);
  }

  /// Arrows of the nodal gradients r_x (red), r_y (green), r_z (blue) at the nodes.
  void addGradientArrows(vtkPolyData* empty) {
    const double colors[3][3] = {{0.85, 0.1, 0.1}, {0.1, 0.6, 0.1}, {0.1, 0.2, 0.85}};
    // Thousands of arrows (more than 100 nodes): each a line from the node to the tip, whose
    // handle is its head. Cones of even 4 facets were 30 triangles an arrow, glyphed again and
    // rasterized at every drag step: a fifth of a frame on a 32 × 32 plate.
    vtkSmartPointer<vtkPolyDataAlgorithm> arrow;
    if (model.mesh.nodeCount() > 100) {
      auto line = vtkSmartPointer<vtkLineSource>::New();
      line->SetPoint1(0, 0, 0);
      line->SetPoint2(1, 0, 0);
      arrow = line;
    } else {
      arrow = vtkSmartPointer<vtkArrowSource>::New();
    }
    for (int q = 0; q < 3; ++q) {
      glyph[q] = vtkSmartPointer<vtkGlyph3D>::New();
      glyph[q]->SetSourceConnection(arrow->GetOutputPort());
      glyph[q]->SetVectorModeToUseVector();
      glyph[q]->SetScaleModeToScaleByVector();
      glyph[q]->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, kNodalVectorNames[q + 1]);
      glyph[q]->OrientOn();
      glyph[q]->SetInputData(empty);
      glyphMapper[q] = vtkSmartPointer<vtkPolyDataMapper>::New();
      glyphMapper[q]->SetInputConnection(glyph[q]->GetOutputPort());
      glyphMapper[q]->ScalarVisibilityOff();
      glyphActor[q] = vtkSmartPointer<vtkActor>::New();
      glyphActor[q]->SetMapper(glyphMapper[q]);
      glyphActor[q]->GetProperty()->SetColor(colors[q][0], colors[q][1], colors[q][2]);
      if (model.mesh.nodeCount() > 100) glyphActor[q]->GetProperty()->LightingOff();  // lines
      glyphActor[q]->SetVisibility(opt.gradients);
      renderer->AddActor(glyphActor[q]);
    }
  }

  /// The scalar bar of the field (right) and the text of time and field (top left).
  void addScalarBarAndText() {
    bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(barLut);
    bar->SetTitle(opt.field.c_str());
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%-#6.3g");
    // Room for labels of up to 6 significant digits right of a narrow bar.
    bar->SetPosition(0.855, 0.08);
    bar->SetWidth(0.135);
    bar->SetBarRatio(0.22);
    bar->SetHeight(0.74);
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(std::max(12, opt.height / 32));
    bar->GetLabelTextProperty()->SetFontSize(std::max(10, opt.height / 45));
    bar->GetTitleTextProperty()->SetColor(0, 0, 0);
    bar->GetLabelTextProperty()->SetColor(0, 0, 0);
    bar->GetTitleTextProperty()->ShadowOff();
    bar->GetLabelTextProperty()->ShadowOff();
    bar->GetTitleTextProperty()->ItalicOff();
    bar->GetLabelTextProperty()->ItalicOff();
    renderer->AddViewProp(bar);
    text = vtkSmartPointer<vtkTextActor>::New();
    text->GetTextProperty()->SetColor(0, 0, 0);
    text->GetTextProperty()->SetFontSize(std::max(12, opt.height / 40));
    text->GetTextProperty()->SetVerticalJustificationToTop();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();  // any window size
    text->GetPositionCoordinate()->SetValue(0.01, 0.985);
    renderer->AddViewProp(text);
  }

  /// The lookup tables of the color map for the field (colorMapColor at 256 values).
  void fillColors() {
    colorMap = resolveColorMap(opt.colorMap, opt.field);
    for (vtkLookupTable* t : {lut.Get(), barLut.Get()}) {
      t->SetNumberOfTableValues(256);
      for (int i = 0; i < 256; ++i) {
        const auto c = colorMapColor(colorMap, i / 255.0);
        t->SetTableValue(i, c[0], c[1], c[2], 1.0);
      }
      t->Modified();
    }
  }

  /// The color range [lo, hi] on the surface and faces, and the scalar bar's labels for it.
  void applyRange(double lo, double hi) {
    surfaceMapper->SetScalarRange(lo, hi);
    lut->SetRange(lo, hi);
    barLabels = scalarBarLabels(opt.field, lo, hi, 5);
    barLut->SetRange(lo - barLabels.offset, hi - barLabels.offset);
    bar->SetLabelFormat(barLabels.format.c_str());
    bar->SetTitle(barLabels.title.c_str());
  }
  ScalarBarLabels barLabels;

  void placeCamera(const double bounds[6]) {
    vtkCamera* cam = renderer->GetActiveCamera();
    const double cx = 0.5 * (bounds[0] + bounds[1]), cy = 0.5 * (bounds[2] + bounds[3]),
                 cz = 0.5 * (bounds[4] + bounds[5]);
    const CameraPreset& preset = cameraPreset(opt.camera);
    const auto& dir = preset.direction;
    double up[3] = {preset.up[0], preset.up[1], preset.up[2]};
    cam->SetFocalPoint(cx, cy, cz);
    cam->SetPosition(cx + dir[0], cy + dir[1], cz + dir[2]);
    cam->SetViewUp(up);
    renderer->ResetCamera(const_cast<double*>(bounds));
    // Leave room for the scalar bar on the right.
    cam->Zoom(0.92);
  }

  /// Gradient arrows at the nodes of e: arrow length = |gradient| × arrowScale().
  void setArrows(const VecX& e) {
    marks->place(e);
    if (!opt.gradients) return;
    auto nodes = nodalPoints(model, e);
    for (int q = 0; q < 3; ++q) {
      glyph[q]->SetInputData(nodes);
      glyph[q]->SetScaleFactor(arrowScale());
    }
  }
  double arrowScale() const { return 0.25 * arrowFactor * model.mesh.lengthScale(); }
  double arrowFactor = 1.0;

  /// Show a prepared frame (UI thread): VTK data in the mappers, the automatic range.
  void showFrame(const PreparedFrame& f, bool arrows) {
    surfaceMapper->SetInputData(f.surface);
    if (opt.autoRange) fitRange(f.surface);
    const bool thick = f.faces[0] != nullptr;
    surfaceActor->SetVisibility(!thick);
    for (int k = 0; k < 2; ++k) {
      faceActor[k]->SetVisibility(thick);
      if (thick) faceMapper[k]->SetInputData(f.faces[k]);
    }
    wallActor->SetVisibility(thick);
    if (thick) wallMapper->SetInputData(f.walls);
    if (opt.edges) edgeMapper->SetInputData(f.edges);
    if (arrows) setArrows(*f.lastState);
    if (!cameraFixed) placeCamera(f.bounds.data());
  }

  void fitRange(vtkPolyData* pd) {
    vtkDataArray* a = pd->GetPointData()->GetArray(opt.field.c_str());
    if (!a || a->GetNumberOfTuples() == 0) return;
    auto r = colorRangeFor(colorMap, opt.field, a->GetRange()[0], a->GetRange()[1]);
    if (rangeHeld && heldField == opt.field) {
      const double* now = lut->GetRange();
      if (r[0] >= now[0] && r[1] <= now[1]) return;
      r = {std::min(r[0], now[0]), std::max(r[1], now[1])};
    }
    applyRange(r[0], r[1]);
  }
  bool rangeHeld = false;
  std::string heldField;  ///< the field the range was held for (another field fits afresh)
  vtkPolyData* shownSurface() const { return vtkPolyData::SafeDownCast(surfaceMapper->GetInput()); }
};

/// The surface (with faces, walls and edges as the options say) of one state, or of several
/// overlaid in one picture (a strobe of a motion); gradient arrows of the last one only.
/// Only reads the model and the options fixed at construction: safe on any thread.
/// Smooth-shading normals of a curved sheet (computed with the frame, off the UI thread).
static vtkSmartPointer<vtkPolyData> withNormals(vtkSmartPointer<vtkPolyData> pd) {
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->ComputePointNormalsOn();
  normals->SetInputData(pd);
  normals->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(normals->GetOutput());
  return out;
}

/// The drawn state of e: e0 + s (e − e0) (positions and gradients are linear in e, so every
/// drawn point is X0 + s (r − X0)).
static VecX drawnState(const Model& model, const VecX& e, double scale) {
  if (scale == 1) return e;
  const VecX e0 = model.mesh.referenceVector();
  return e0 + scale * (e - e0);
}

/// The fields of e on the points of the drawn state (the same points in the same order: the
/// sampler welds by reference position).
static SampledSurface sampleDrawn(const Model& model, const VecX& e, const VecX& drawn, int sampling, double zeta,
                                  double faceScale) {
  SampledSurface s = sampleMidSurface(model, e, sampling, zeta, faceScale);
  if (&drawn != &e) s.points = sampleMidSurface(model, drawn, sampling, zeta, faceScale).points;
  return s;
}

static std::shared_ptr<PreparedFrame> prepareStates(const Model& model, const RenderOptions& opt,
                                                    const std::vector<const VecX*>& states, int sampling,
                                                    const FrameGeometry& g) {
  auto f = std::make_shared<PreparedFrame>();
  std::vector<VecX> drawnCopies;
  drawnCopies.reserve(states.size());
  std::vector<const VecX*> drawn;
  for (const VecX* e : states) {
    if (g.deformationScale == 1) drawn.push_back(e);
    else drawn.push_back(&drawnCopies.emplace_back(drawnState(model, *e, g.deformationScale)));
  }
  std::vector<SampledSurface> parts;
  for (size_t i = 0; i < states.size(); ++i)
    parts.push_back(sampleDrawn(model, *states[i], *drawn[i], sampling, opt.zeta, 0));
  const SampledSurface s = mergeSurfaces(parts);
  if (opt.requireFinite) requireFinite(s);
  f->surface = withNormals(toPolyData(s));
  f->sampling = sampling;
  if (g.thickness > 0) {
    for (int k = 0; k < 2; ++k) {
      std::vector<SampledSurface> faces;
      for (size_t i = 0; i < states.size(); ++i)
        faces.push_back(sampleDrawn(model, *states[i], *drawn[i], sampling, k ? 0.5 : -0.5, g.thickness));
      f->faces[k] = withNormals(toPolyData(mergeSurfaces(faces)));
    }
    SampledQuads walls;
    for (const VecX* e : drawn) append(walls, sampleSideWalls(model, *e, sampling, g.thickness));
    f->walls = toPolyData(walls);
  }
  if (opt.edges) {
    SampledLines edges;
    for (const VecX* e : drawn) append(edges, sampleElementEdges(model, *e, std::max(2, sampling), 0.5, g.thickness));
    f->edges = toPolyData(edges);
  }
  f->surface->GetBounds(f->bounds.data());
  f->lastState = std::make_shared<const VecX>(*drawn.back());
  return f;
}

SurfacePipeline::SurfacePipeline(const Model& model, RenderOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))) {}

SurfacePipeline::~SurfacePipeline() = default;

vtkRenderer* SurfacePipeline::renderer() { return impl_->renderer; }

const RenderOptions& SurfacePipeline::options() const { return impl_->opt; }

void SurfacePipeline::updateStrobe(const std::vector<VecX>& states, const std::vector<double>& times) {
  if (states.empty() || states.size() != times.size())
    throw std::invalid_argument("a strobe picture needs one time per state, and at least one state");
  Impl& d = *impl_;
  std::vector<const VecX*> ptrs;
  for (const VecX& e : states) ptrs.push_back(&e);
  d.showFrame(*prepareStates(d.model, d.opt, ptrs, d.opt.sampling, d.opt.geometry()), true);
  std::ostringstream ann;
  if (!d.opt.title.empty()) ann << d.opt.title << "\n";
  ann.precision(3);
  ann << states.size() << " configurations, t = " << std::fixed << times.front() << " to " << times.back()
      << " s\nfield: " << d.opt.field;
  d.text->SetInput(ann.str().c_str());
}

void SurfacePipeline::update(const VecX& e, double t) {
  auto f = prepare(e, t, impl_->opt.sampling);
  show(*f);
}

std::shared_ptr<const PreparedFrame> SurfacePipeline::prepare(const VecX& e, double t, int sampling) const {
  return prepare(e, t, sampling, impl_->opt.geometry());
}

std::shared_ptr<const PreparedFrame> SurfacePipeline::prepare(const VecX& e, double t, int sampling,
                                                              const FrameGeometry& geometry) const {
  auto f = prepareStates(impl_->model, impl_->opt, {&e}, std::max(2, sampling), geometry);
  f->t = t;
  return f;
}

void SurfacePipeline::show(const PreparedFrame& f, bool arrows) {
  Impl& d = *impl_;
  d.showFrame(f, arrows);
  setAnnotation(f.t);
}

void SurfacePipeline::setAnnotation(double t) {
  Impl& d = *impl_;
  std::ostringstream ann;
  if (!d.opt.title.empty()) ann << d.opt.title << "\n";
  ann.precision(4);
  if (!d.timeLabel.empty()) ann << d.timeLabel << " = " << std::fixed << t;
  else ann << "t = " << std::fixed << t << " s";
  ann << "\nfield: " << d.opt.field;
  d.text->SetInput(ann.str().c_str());
}

void SurfacePipeline::setTimeLabel(const std::string& label) { impl_->timeLabel = label; }

void SurfacePipeline::setArrows(const VecX& e) { impl_->setArrows(e); }

double SurfacePipeline::arrowScale() const { return impl_->arrowScale(); }

void SurfacePipeline::setArrowFactor(double f) {
  if (!(f > 0)) throw std::invalid_argument("the arrow factor must be > 0");
  impl_->arrowFactor = f;
  for (auto& g : impl_->glyph) g->SetScaleFactor(impl_->arrowScale());
}

void SurfacePipeline::setEdgesVisible(bool on) { impl_->edgeActor->SetVisibility(on && impl_->opt.edges); }

std::array<double, 16> SurfacePipeline::worldToClip(double aspect) const {
  vtkMatrix4x4* m = impl_->renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  std::array<double, 16> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[4 * i + j] = m->GetElement(i, j);
  return out;
}

SurfacePipeline::CameraState SurfacePipeline::camera() const {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  CameraState c;
  cam->GetPosition(c.position.data());
  cam->GetFocalPoint(c.focalPoint.data());
  cam->GetViewUp(c.viewUp.data());
  cam->GetClippingRange(c.clippingRange.data());
  c.viewAngle = cam->GetViewAngle();
  c.parallelScale = cam->GetParallelScale();
  c.parallel = cam->GetParallelProjection() != 0;
  return c;
}

void SurfacePipeline::setCamera(const CameraState& c) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  cam->SetPosition(c.position.data());
  cam->SetFocalPoint(c.focalPoint.data());
  cam->SetViewUp(c.viewUp.data());
  cam->SetViewAngle(c.viewAngle);
  cam->SetParallelScale(c.parallelScale);
  cam->SetParallelProjection(c.parallel);
  cam->SetClippingRange(c.clippingRange.data());
}

std::array<double, 2> SurfacePipeline::colorRange() const {
  const double* r = impl_->lut->GetRange();
  return {r[0], r[1]};
}

bool SurfacePipeline::autoRange() const { return impl_->opt.autoRange; }

void SurfacePipeline::setTwoSidedLighting(bool on) { impl_->renderer->SetTwoSidedLighting(on); }

void SurfacePipeline::setRange(double lo, double hi) {
  impl_->opt.autoRange = false;
  impl_->opt.range = {lo, hi};
  impl_->applyRange(lo, hi);
}

void SurfacePipeline::holdRange(bool on) {
  impl_->rangeHeld = on;
  impl_->heldField = impl_->opt.field;
}

void SurfacePipeline::setAutoRange() {
  impl_->opt.autoRange = true;
  if (auto pd = impl_->shownSurface()) impl_->fitRange(pd);
}

void SurfacePipeline::setCameraPreset(const std::string& name) {
  cameraPreset(name);  // throws for an unknown name
  impl_->opt.camera = name;
}

void SurfacePipeline::centreCameraOn(const VecX& e) {
  const int n = impl_->model.mesh.nodeCount();
  if (n == 0) return;
  Vec3 lo = e.segment<3>(positionIndex(0)), hi = lo;
  for (int i = 1; i < n; ++i) {
    lo = lo.cwiseMin(Vec3(e.segment<3>(positionIndex(i))));
    hi = hi.cwiseMax(Vec3(e.segment<3>(positionIndex(i))));
  }
  const Vec3 c = 0.5 * (lo + hi);
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  double f[3], p[3];
  cam->GetFocalPoint(f);
  cam->GetPosition(p);
  cam->SetFocalPoint(c.x(), c.y(), c.z());
  cam->SetPosition(p[0] + c.x() - f[0], p[1] + c.y() - f[1], p[2] + c.z() - f[2]);
  impl_->renderer->ResetCameraClippingRange();
}

void SurfacePipeline::setField(const std::string& field) {
  Impl& d = *impl_;
  d.checkField(field);
  d.opt.field = field;
  d.surfaceMapper->SelectColorArray(field.c_str());
  for (auto& fm : d.faceMapper)
    if (fm) fm->SelectColorArray(field.c_str());
  d.fillColors();
  if (d.opt.autoRange) {
    if (auto pd = d.shownSurface()) d.fitRange(pd);
  } else {
    d.applyRange(d.opt.range[0], d.opt.range[1]);
  }
}

void SurfacePipeline::setColorMap(const std::string& name) {
  Impl& d = *impl_;
  checkColorMap(name);
  d.opt.colorMap = name;
  d.fillColors();
  if (d.opt.autoRange) {
    if (auto pd = d.shownSurface()) d.fitRange(pd);
  } else {
    d.applyRange(d.opt.range[0], d.opt.range[1]);
  }
}

std::string SurfacePipeline::colorMap() const { return impl_->colorMap; }

std::array<double, 3> SurfacePipeline::colorAt(double value) const {
  double rgb[3];
  impl_->lut->GetColor(value, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

ScalarBarLabels SurfacePipeline::scalarBar() const { return impl_->barLabels; }

std::array<double, 6> SurfacePipeline::shownBounds() const {
  std::array<double, 6> b{};
  if (auto pd = impl_->shownSurface()) pd->GetBounds(b.data());
  return b;
}

ModelMarks& SurfacePipeline::marks() { return *impl_->marks; }

std::array<double, 2> SurfacePipeline::fieldRange(const std::vector<VecX>& states) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const VecX& e : states) {
    const SampledSurface s = sampleMidSurface(impl_->model, e, impl_->opt.sampling, impl_->opt.zeta);
    for (double v : s.field(impl_->opt.field)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(hi > lo) && !(isDiverging(impl_->colorMap) && isSignedField(impl_->opt.field))) {
    lo -= 0.5;
    hi += 0.5;
  }
  return colorRangeFor(impl_->colorMap, impl_->opt.field, lo, hi);
}

void SurfacePipeline::setBodies(const BodySet& set) {
  impl_->bodies.reset();
  if (!set.empty()) impl_->bodies = std::make_unique<BodyMarks>(set, impl_->renderer);
}

BodyMarks* SurfacePipeline::bodies() { return impl_->bodies.get(); }

void SurfacePipeline::fitCamera(const std::vector<VecX>& states) {
  impl_->placeCamera(statesBounds(states).data());
  impl_->cameraFixed = true;
}

std::array<double, 6> SurfacePipeline::statesBounds(const std::vector<VecX>& states) const {
  std::array<double, 6> b = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (const VecX& e : states) {
    const std::vector<double> p =
        sampleMidSurface(impl_->model, drawnState(impl_->model, e, impl_->opt.deformationScale), 5).points;
    for (size_t i = 0; i < p.size(); i += 3)
      for (int c = 0; c < 3; ++c) {
        b[2 * c] = std::min(b[2 * c], p[i + c]);
        b[2 * c + 1] = std::max(b[2 * c + 1], p[i + c]);
      }
  }
  return b;
}

void SurfacePipeline::fitCamera(const std::array<double, 6>& bounds) {
  impl_->placeCamera(bounds.data());
  impl_->cameraFixed = true;
}

}  // namespace ancf::render
