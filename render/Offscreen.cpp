// Headless rendering: a SurfacePipeline drawn in an OsMesaWindow, and PNG files.
#include "Offscreen.hpp"

#include <GL/osmesa.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "AtomicFile.hpp"
#include "OsMesaWindow.hpp"
#include "SurfacePipeline.hpp"

namespace ancf::render {

struct OffscreenRenderer::Impl {
  OsMesaWindow win;
  SurfacePipeline pipe;
  Frame frame;
  Impl(const Model& m, RenderOptions o) : win(o.width, o.height), pipe(m, o) {
    win.window()->AddRenderer(pipe.renderer());
  }
  ~Impl() { win.makeCurrent(); }
};

namespace {

RenderOptions forFiles(RenderOptions o) {
  o.requireFinite = true;  // a picture or movie frame never shows a NaN surface as blank
  return o;
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const Model& model, RenderOptions options)
    : impl_(std::make_unique<Impl>(model, forFiles(std::move(options)))) {}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::setRange(double lo, double hi) { impl_->pipe.setRange(lo, hi); }

std::array<double, 2> OffscreenRenderer::fieldRange(const std::vector<VecX>& states) const {
  return impl_->pipe.fieldRange(states);
}

void OffscreenRenderer::setBodies(const BodySet& set) { impl_->pipe.setBodies(set); }

void OffscreenRenderer::fitCamera(const std::vector<VecX>& states, const std::vector<VecX>& qs) {
  impl_->win.makeCurrent();
  BodyMarks* bodies = impl_->pipe.bodies();
  if (!bodies || qs.empty()) return impl_->pipe.fitCamera(states);
  std::array<double, 6> b = impl_->pipe.statesBounds(states);
  for (const VecX& q : qs) {
    const std::array<double, 6> c = bodies->set().bounds(q);
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], c[2 * k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], c[2 * k + 1]);
    }
  }
  impl_->pipe.fitCamera(b);
}

void OffscreenRenderer::fitCamera(const std::array<double, 6>& bounds) {
  impl_->win.makeCurrent();
  impl_->pipe.fitCamera(bounds);
}

const Frame& OffscreenRenderer::render(const VecX& e, double t, const VecX& q) {
  impl_->win.makeCurrent();
  impl_->pipe.update(e, t);
  if (BodyMarks* bodies = impl_->pipe.bodies()) bodies->place(q);
  impl_->win.renderInto(impl_->frame);
  return impl_->frame;
}

const Frame& OffscreenRenderer::renderStrobe(const std::vector<VecX>& states, const std::vector<double>& times,
                                             const std::vector<VecX>& qs) {
  impl_->win.makeCurrent();
  impl_->pipe.updateStrobe(states, times);
  if (BodyMarks* bodies = impl_->pipe.bodies()) bodies->placeStrobe(qs);
  impl_->win.renderInto(impl_->frame);
  return impl_->frame;
}

std::string OffscreenRenderer::glRenderer() const {
  impl_->win.makeCurrent();
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace ancf::render
