// The colored mid-surface pipeline: sampled surface → vtkPolyData → mapper with a lookup table
// and scalar bar, element edges, gradient glyphs, annotation; rendered in an OsMesaWindow.
#include "Offscreen.hpp"

#include <GL/osmesa.h>
#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "MidSurface.hpp"
#include "OsMesaWindow.hpp"
#include "SurfacePolyData.hpp"

namespace ancf::render {

struct OffscreenRenderer::Impl {
  const Model& model;
  RenderOptions opt;
  std::unique_ptr<OsMesaWindow> win;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkPolyDataNormals> normals, faceNormals[2];
  vtkSmartPointer<vtkPolyDataMapper> surfaceMapper, edgeMapper, glyphMapper[3], faceMapper[2], wallMapper;
  vtkSmartPointer<vtkActor> surfaceActor, edgeActor, glyphActor[3], faceActor[2], wallActor;
  vtkSmartPointer<vtkGlyph3D> glyph[3];
  vtkSmartPointer<vtkLookupTable> lut;
  vtkSmartPointer<vtkScalarBarActor> bar;
  vtkSmartPointer<vtkTextActor> text;
  bool cameraFixed = false;
  Frame frame;

  Impl(const Model& m, RenderOptions o) : model(m), opt(std::move(o)) {
    const auto& names = surfaceFieldNames();
    if (std::find(names.begin(), names.end(), opt.field) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown field \"" + opt.field + "\"; the fields are " + list);
    }
    win = std::make_unique<OsMesaWindow>(opt.width, opt.height);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(1, 1, 1);
    renderer->SetBackground2(0.82, 0.86, 0.92);
    renderer->GradientBackgroundOn();
    win->window()->AddRenderer(renderer);

    lut = vtkSmartPointer<vtkLookupTable>::New();
    lut->SetHueRange(0.667, 0.0);  // blue → red
    lut->SetNumberOfTableValues(256);
    lut->Build();
    normals = vtkSmartPointer<vtkPolyDataNormals>::New();  // smooth shading of the curved sheet
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->ComputePointNormalsOn();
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
    if (opt.thickness > 0) {
      surfaceActor->SetVisibility(false);
      for (int k = 0; k < 2; ++k) {  // bottom (ζ = −½) and top (ζ = +½) faces, same coloring
        faceNormals[k] = vtkSmartPointer<vtkPolyDataNormals>::New();
        faceNormals[k]->SplittingOff();
        faceNormals[k]->ConsistencyOn();
        faceMapper[k] = vtkSmartPointer<vtkPolyDataMapper>::New();
        faceMapper[k]->SetInputConnection(faceNormals[k]->GetOutputPort());
        faceMapper[k]->SetLookupTable(lut);
        faceMapper[k]->SetScalarModeToUsePointFieldData();
        faceMapper[k]->SelectColorArray(opt.field.c_str());
        faceMapper[k]->SetColorModeToMapScalars();
        faceMapper[k]->UseLookupTableScalarRangeOn();
        faceActor[k] = vtkSmartPointer<vtkActor>::New();
        faceActor[k]->SetMapper(faceMapper[k]);
        renderer->AddActor(faceActor[k]);
      }
      wallMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      wallMapper->ScalarVisibilityOff();
      wallActor = vtkSmartPointer<vtkActor>::New();
      wallActor->SetMapper(wallMapper);
      wallActor->GetProperty()->SetColor(0.55, 0.57, 0.6);
      renderer->AddActor(wallActor);
    }

    edgeMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    edgeMapper->ScalarVisibilityOff();
    edgeActor = vtkSmartPointer<vtkActor>::New();
    edgeActor->SetMapper(edgeMapper);
    edgeActor->GetProperty()->SetColor(0.1, 0.1, 0.1);
    edgeActor->GetProperty()->SetLineWidth(1.5);
    edgeActor->GetProperty()->LightingOff();
    edgeActor->SetVisibility(opt.edges);
    renderer->AddActor(edgeActor);

    const double colors[3][3] = {{0.85, 0.1, 0.1}, {0.1, 0.6, 0.1}, {0.1, 0.2, 0.85}};
    const char* vec[3] = {"r_x", "r_y", "r_z"};
    auto arrow = vtkSmartPointer<vtkArrowSource>::New();
    for (int q = 0; q < 3; ++q) {
      glyph[q] = vtkSmartPointer<vtkGlyph3D>::New();
      glyph[q]->SetSourceConnection(arrow->GetOutputPort());
      glyph[q]->SetVectorModeToUseVector();
      glyph[q]->SetScaleModeToScaleByVector();
      glyph[q]->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vec[q]);
      glyph[q]->OrientOn();
      glyphMapper[q] = vtkSmartPointer<vtkPolyDataMapper>::New();
      glyphMapper[q]->SetInputConnection(glyph[q]->GetOutputPort());
      glyphMapper[q]->ScalarVisibilityOff();
      glyphActor[q] = vtkSmartPointer<vtkActor>::New();
      glyphActor[q]->SetMapper(glyphMapper[q]);
      glyphActor[q]->GetProperty()->SetColor(colors[q][0], colors[q][1], colors[q][2]);
      glyphActor[q]->SetVisibility(opt.gradients);
      renderer->AddActor(glyphActor[q]);
    }

    bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(lut);
    bar->SetTitle(opt.field.c_str());
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%-#6.3g");
    bar->SetPosition(0.89, 0.08);
    bar->SetWidth(0.07);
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
    text->SetDisplayPosition(12, opt.height - 12);
    renderer->AddViewProp(text);
  }

  ~Impl() {
    win->makeCurrent();
    renderer = nullptr;
  }

  void makeCurrent() { win->makeCurrent(); }

  std::vector<double> samplePoints(const VecX& e, int n) const {
    return sampleMidSurface(model, e, n).points;
  }

  void placeCamera(const double bounds[6]) {
    vtkCamera* cam = renderer->GetActiveCamera();
    const double cx = 0.5 * (bounds[0] + bounds[1]), cy = 0.5 * (bounds[2] + bounds[3]),
                 cz = 0.5 * (bounds[4] + bounds[5]);
    double dir[3] = {1.0, -1.3, 0.9}, up[3] = {0, 0, 1};
    if (opt.camera == "top") { dir[0] = 0; dir[1] = 0; dir[2] = 1; up[0] = 0; up[1] = 1; up[2] = 0; }
    if (opt.camera == "front") { dir[0] = 0; dir[1] = -1; dir[2] = 0; }
    if (opt.camera == "side") { dir[0] = 1; dir[1] = 0; dir[2] = 0; }
    cam->SetFocalPoint(cx, cy, cz);
    cam->SetPosition(cx + dir[0], cy + dir[1], cz + dir[2]);
    cam->SetViewUp(up);
    renderer->ResetCamera(const_cast<double*>(bounds));
    // Leave room for the scalar bar on the right.
    cam->Zoom(0.92);
  }

  void setSurface(const VecX& e) {
    const SampledSurface s = sampleMidSurface(model, e, opt.sampling, opt.zeta);
    auto pd = toPolyData(s);
    normals->SetInputData(pd);
    if (opt.autoRange) {
      const auto& f = s.field(opt.field);
      double lo = *std::min_element(f.begin(), f.end()), hi = *std::max_element(f.begin(), f.end());
      if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        lo -= 0.5 * std::max(1e-6, std::abs(lo) * 1e-3);
        hi += 0.5 * std::max(1e-6, std::abs(hi) * 1e-3);
      }
      surfaceMapper->SetScalarRange(lo, hi);
      lut->SetRange(lo, hi);
    }
    if (opt.thickness > 0) {
      for (int k = 0; k < 2; ++k)
        faceNormals[k]->SetInputData(toPolyData(sampleMidSurface(model, e, opt.sampling, k ? 0.5 : -0.5, opt.thickness)));
      wallMapper->SetInputData(sideWalls(model, e, opt.sampling, opt.thickness));
    }
    if (opt.edges)
      edgeMapper->SetInputData(elementEdges(model, e, std::max(2, opt.sampling), 0.5, opt.thickness));
    if (opt.gradients) {
      auto nodes = nodalPoints(model, e);
      double L = 0;
      for (const MeshElement& el : model.mesh.elements) L = std::max({L, el.size.a, el.size.b});
      for (int q = 0; q < 3; ++q) {
        glyph[q]->SetInputData(nodes);
        glyph[q]->SetScaleFactor(0.25 * L);
      }
    }
    if (!cameraFixed) {
      double b[6];
      pd->GetBounds(b);
      placeCamera(b);
    }
  }
};

OffscreenRenderer::OffscreenRenderer(const Model& model, RenderOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))) {}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::setRange(double lo, double hi) {
  impl_->opt.autoRange = false;
  impl_->opt.range = {lo, hi};
  impl_->surfaceMapper->SetScalarRange(lo, hi);
  impl_->lut->SetRange(lo, hi);
}

std::array<double, 2> OffscreenRenderer::fieldRange(const std::vector<VecX>& states) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const VecX& e : states) {
    const SampledSurface s = sampleMidSurface(impl_->model, e, impl_->opt.sampling, impl_->opt.zeta);
    for (double v : s.field(impl_->opt.field)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  return {lo, hi};
}

void OffscreenRenderer::fitCamera(const std::vector<VecX>& states) {
  double b[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (const VecX& e : states) {
    const std::vector<double> p = impl_->samplePoints(e, 5);
    for (size_t i = 0; i < p.size(); i += 3)
      for (int c = 0; c < 3; ++c) {
        b[2 * c] = std::min(b[2 * c], p[i + c]);
        b[2 * c + 1] = std::max(b[2 * c + 1], p[i + c]);
      }
  }
  impl_->makeCurrent();
  impl_->placeCamera(b);
  impl_->cameraFixed = true;
}

void OffscreenRenderer::fitCamera(const std::array<double, 6>& bounds) {
  impl_->makeCurrent();
  impl_->placeCamera(bounds.data());
  impl_->cameraFixed = true;
}

const Frame& OffscreenRenderer::render(const VecX& e, double t) {
  Impl& d = *impl_;
  d.makeCurrent();
  d.setSurface(e);
  std::ostringstream ann;
  if (!d.opt.title.empty()) ann << d.opt.title << "\n";
  ann.precision(4);
  ann << "t = " << std::fixed << t << " s\nfield: " << d.opt.field;
  d.text->SetInput(ann.str().c_str());
  d.win->renderInto(d.frame);
  return d.frame;
}

std::string OffscreenRenderer::glRenderer() const {
  impl_->makeCurrent();
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

void writePng(const Frame& f, const std::string& path) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(f.width, f.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  const size_t row = static_cast<size_t>(f.width) * 3;
  for (int y = 0; y < f.height; ++y)  // VTK images are bottom-up
    std::copy(f.rgb.begin() + (f.height - 1 - y) * row, f.rgb.begin() + (f.height - y) * row, dst + y * row);
  const std::string tmp = path + ".tmp.png";
  auto w = vtkSmartPointer<vtkPNGWriter>::New();
  w->SetFileName(tmp.c_str());
  w->SetInputData(img);
  w->Write();
  if (w->GetErrorCode() != 0) throw std::runtime_error("cannot write " + path);
  std::filesystem::rename(tmp, path);
}

ImageDifference comparePng(const std::string& a, const std::string& b) {
  auto read = [](const std::string& p) {
    if (!std::filesystem::exists(p)) throw std::runtime_error("no image at " + p);
    auto r = vtkSmartPointer<vtkPNGReader>::New();
    r->SetFileName(p.c_str());
    r->Update();
    vtkSmartPointer<vtkImageData> img = r->GetOutput();
    return img;
  };
  auto A = read(a), B = read(b);
  int da[3], db[3];
  A->GetDimensions(da);
  B->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1]) throw std::runtime_error("images differ in size: " + a + " and " + b);
  const int ca = A->GetNumberOfScalarComponents(), cb = B->GetNumberOfScalarComponents();
  const auto* pa = static_cast<const unsigned char*>(A->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(B->GetScalarPointer());
  const size_t n = static_cast<size_t>(da[0]) * da[1];
  double sum = 0;
  size_t changed = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(pa[i * ca + c]) - int(pb[i * cb + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    if (worst > 16) ++changed;
  }
  return {sum / (3.0 * n), double(changed) / n};
}

}  // namespace ancf::render
