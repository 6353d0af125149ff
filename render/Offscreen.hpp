// Headless rendering of a plate model through OSMesa (no X server, DISPLAY may be unset):
// sampled mid-surfaces colored by a field (E, F, G, gradient norms and dot products, strain,
// von Mises, displacement), a scalar bar, an annotation, optional element edges and nodal
// gradient arrows. VTK stays private: this header is plain C++.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "BodyMarks.hpp"
#include "Frame.hpp"
#include "Model.hpp"
#include "RenderOptions.hpp"

namespace ancf::render {

/// The image sizes the headless renderer draws, each side in pixels: OSMesa's window checks
/// them, and `ancf render --size` and ancf.render_png refuse others before anything runs.
constexpr int kImageSideMin = 16, kImageSideMax = 8192;

/// Renders frames of one model into an OSMesa buffer. Not thread-safe; one per thread.
class OffscreenRenderer {
 public:
  OffscreenRenderer(const Model& model, RenderOptions options);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draw the rigid bodies and joints of a multibody scene with every frame from now on
  /// (nothing for an empty set); each frame then takes the bodies' coordinates State::bodies.q.
  void setBodies(const BodySet& set);
  /// Sample the surface at coordinates e and render; the annotation shows time t; the bodies
  /// (where set) at their coordinates q.
  const Frame& render(const VecX& e, double t, const VecX& q = VecX());
  /// Several states overlaid in one frame (a strobe picture of a motion); the bodies at qs (one
  /// per state, where set), the older ones faded.
  const Frame& renderStrobe(const std::vector<VecX>& states, const std::vector<double>& times,
                            const std::vector<VecX>& qs = {});
  /// Fit the camera to the bounds of the given states (call before a movie, so that it holds
  /// still), and of the bodies at qs where set.
  void fitCamera(const std::vector<VecX>& states, const std::vector<VecX>& qs = {});
  /// Fit the camera to a box (xmin, xmax, ymin, ymax, zmin, zmax) [m].
  void fitCamera(const std::array<double, 6>& bounds);
  /// Fix the color range for the next frames (a movie keeps one range).
  void setRange(double lo, double hi);
  /// The field's range over the given states.
  std::array<double, 2> fieldRange(const std::vector<VecX>& states) const;
  /// Renderer string of the GL driver (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string glRenderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
