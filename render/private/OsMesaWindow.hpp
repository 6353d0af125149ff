// An OSMesa context with a vtkGenericOpenGLRenderWindow rendering into it (docs/building.md#osmesa): the
// context is ours, current on our buffer; VTK renders into its own framebuffer and does not
// blit, and frames are read back from it. Internal to render/.
#pragma once
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <vector>

#include "Offscreen.hpp"

typedef struct osmesa_context* OSMesaContext;

namespace ancf::render {

/// Switch VTK's warnings and its logger's stderr lines off (called by every OsMesaWindow).
void silenceVtkLog();

class OsMesaWindow {
 public:
  OsMesaWindow(int width, int height);
  ~OsMesaWindow();
  OsMesaWindow(const OsMesaWindow&) = delete;
  OsMesaWindow& operator=(const OsMesaWindow&) = delete;
  vtkGenericOpenGLRenderWindow* window() { return window_; }
  void makeCurrent();
  /// Render and read the frame back (rows from the top).
  void renderInto(Frame& f);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkUnsignedCharArray> pixels_;
};

}  // namespace ancf::render
