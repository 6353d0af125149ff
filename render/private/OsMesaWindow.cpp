#include "OsMesaWindow.hpp"

#include <GL/osmesa.h>

#include <vtkLogger.h>
#include <vtkObject.h>

#include <stdexcept>
#include <string>

namespace ancf::render {

void silenceVtkLog() {
  // VTK's log lines ("ERR| vtkContext2D ...", "WARN| vtkMath::Jacobi ...") are not messages for
  // our users: what goes wrong is checked and said by us (issue 23, item 18).
  // Each time (a QuietVtk around a writer may have restored the display since).
  vtkObject::GlobalWarningDisplayOff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

OsMesaWindow::OsMesaWindow(int width, int height) : width_(width), height_(height) {
  silenceVtkLog();
  if (width < kImageSideMin || height < kImageSideMin || width > kImageSideMax || height > kImageSideMax)
    throw std::invalid_argument("image size must be between " + std::to_string(kImageSideMin) + "x" +
                                std::to_string(kImageSideMin) + " and " + std::to_string(kImageSideMax) + "x" +
                                std::to_string(kImageSideMax));
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesa could not create an OpenGL context");
  buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  makeCurrent();
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetSize(width, height);
  window_->SetMultiSamples(0);
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetReadyForRendering(true);
  window_->SetIsCurrent(true);
  window_->InitializeFromCurrentContext();
  pixels_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
}

OsMesaWindow::~OsMesaWindow() {
  if (!ctx_) return;
  makeCurrent();
  window_->Finalize();
  window_ = nullptr;
  OSMesaDestroyContext(ctx_);
}

void OsMesaWindow::makeCurrent() {
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
}

void OsMesaWindow::renderInto(Frame& f) {
  makeCurrent();
  window_->Render();
  window_->GetPixelData(0, 0, width_ - 1, height_ - 1, 0, pixels_, 0);
  f.width = width_;
  f.height = height_;
  f.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
  const unsigned char* src = pixels_->GetPointer(0);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)  // GL rows are bottom-up
    std::copy(src + (height_ - 1 - y) * row, src + (height_ - y) * row, f.rgb.begin() + y * row);
}

}  // namespace ancf::render
