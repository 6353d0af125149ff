// Headless rendering: a SurfacePipeline drawn in an OsMesaWindow, and PNG files.
#include "Offscreen.hpp"

#include <GL/osmesa.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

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

void OffscreenRenderer::fitCamera(const std::vector<VecX>& states) {
  impl_->win.makeCurrent();
  impl_->pipe.fitCamera(states);
}

void OffscreenRenderer::fitCamera(const std::array<double, 6>& bounds) {
  impl_->win.makeCurrent();
  impl_->pipe.fitCamera(bounds);
}

const Frame& OffscreenRenderer::render(const VecX& e, double t) {
  impl_->win.makeCurrent();
  impl_->pipe.update(e, t);
  impl_->win.renderInto(impl_->frame);
  return impl_->frame;
}

const Frame& OffscreenRenderer::renderStrobe(const std::vector<VecX>& states, const std::vector<double>& times) {
  impl_->win.makeCurrent();
  impl_->pipe.updateStrobe(states, times);
  impl_->win.renderInto(impl_->frame);
  return impl_->frame;
}

std::string OffscreenRenderer::glRenderer() const {
  impl_->win.makeCurrent();
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace ancf::render
