// The colored plate scene in a vtkRenderer: sampled surface → vtkPolyData (with normals) →
// mapper with a lookup table and scalar bar; element edges, nodal gradient arrows, top/bottom
// faces and side walls, annotation (scene, time, field), camera presets. Knows nothing of the
// window it is drawn in: OffscreenRenderer puts it in an OSMesa window, the GUI in a Qt widget.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "Model.hpp"
#include "RenderOptions.hpp"

class vtkRenderer;  // VTK stays private: the GUI includes VTK itself to host the renderer

namespace ancf::render {

class SurfacePipeline {
 public:
  /// Throws std::invalid_argument for an unknown field.
  SurfacePipeline(const Model& model, RenderOptions options);
  ~SurfacePipeline();
  SurfacePipeline(const SurfacePipeline&) = delete;
  SurfacePipeline& operator=(const SurfacePipeline&) = delete;

  vtkRenderer* renderer();
  const RenderOptions& options() const;
  /// Re-sample the surface at e and set the annotation for time t (no rendering).
  void update(const VecX& e, double t);
  /// Several states overlaid in one picture (the paper's "motion simulation" Figs. 7 and 9), the
  /// annotation giving their first and last time.
  void updateStrobe(const std::vector<VecX>& states, const std::vector<double>& times);
  void fitCamera(const std::vector<VecX>& states);
  void fitCamera(const std::array<double, 6>& bounds);
  /// Let the camera follow the surface's bounds again at the next update.
  void releaseCamera();
  void setRange(double lo, double hi);
  void setAutoRange();
  /// Color by another field (throws std::invalid_argument for an unknown one).
  void setField(const std::string& field);
  std::array<double, 2> fieldRange(const std::vector<VecX>& states) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
