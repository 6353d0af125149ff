// The colored plate scene in a vtkRenderer: sampled surface → vtkPolyData (with normals) →
// mapper with a lookup table and scalar bar; element edges, nodal gradient arrows, top/bottom
// faces and side walls, annotation (scene, time, field), camera presets. Knows nothing of the
// window it is drawn in: OffscreenRenderer puts it in an OSMesa window, the GUI in a Qt widget.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ColorMap.hpp"
#include "Model.hpp"
#include "RenderOptions.hpp"

class vtkRenderer;  // VTK stays private: the GUI includes VTK itself to host the renderer

namespace ancf::render {

class ModelMarks;
class BodyMarks;
class BodySet;

/// A state sampled and turned into drawable data (VTK inside, opaque here): made on any thread
/// by prepare(), shown on the UI thread by show().
struct PreparedFrame;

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
  /// Sample state e with `sampling` points per element edge into a frame for show(). Only
  /// reads the model and the options fixed at construction (sampling, ζ, thickness, edges):
  /// safe to call on a worker thread while the UI thread renders.
  std::shared_ptr<const PreparedFrame> prepare(const VecX& e, double t, int sampling) const;
  /// The same with another thickness and deformation scale than the options' (the GUI's view
  /// settings, passed with each request so that the worker never reads what the UI changes).
  std::shared_ptr<const PreparedFrame> prepare(const VecX& e, double t, int sampling, const FrameGeometry& geometry) const;
  /// Show a prepared frame (refits an automatic color range; arrows: also the gradient arrows
  /// of the frame's state, else leave them to setArrows()).
  void show(const PreparedFrame& frame, bool arrows = true);
  /// The gradient arrows, node labels, constraint and load symbols at the nodes of e (the drawn
  /// state; the GUI moves them while a drag samples elsewhere).
  void setArrows(const VecX& e);
  /// Arrow of gradient g at node r: from r to r + arrowScale() g [m per unit gradient]:
  /// a quarter of the largest element side × the factor (1 by default).
  double arrowScale() const;
  void setArrowFactor(double factor);
  /// Show or hide the element edges (when the options drew them).
  void setEdgesVisible(bool on);
  /// The annotation's time line: "t = … s" by default, or "LABEL = …" (e.g. the load factor τ).
  void setTimeLabel(const std::string& label);
  void setAnnotation(double t);
  /// The active camera's world → clip-space transform for a viewport of aspect ratio w/h,
  /// row-major 4×4 (x_clip = M [x y z 1]ᵀ; divide by w for normalized device coordinates).
  std::array<double, 16> worldToClip(double aspect) const;
  /// The color range in use, and whether it follows each frame.
  std::array<double, 2> colorRange() const;
  bool autoRange() const;
  /// Light both faces of the sheet (the back face otherwise renders dark).
  void setTwoSidedLighting(bool on);
  /// Several states overlaid in one picture (the paper's "motion simulation" Figs. 7 and 9), the
  /// annotation giving their first and last time.
  void updateStrobe(const std::vector<VecX>& states, const std::vector<double>& times);
  void fitCamera(const std::vector<VecX>& states);
  void fitCamera(const std::array<double, 6>& bounds);
  /// Bounds (x0, x1, y0, y1, z0, z1) of the drawn surfaces of the states [m] (what fitCamera fits).
  std::array<double, 6> statesBounds(const std::vector<VecX>& states) const;
  /// The camera preset of the next fit: iso, top, bottom, front or side (throws std::invalid_argument
  /// for another name).
  void setCameraPreset(const std::string& name);
  /// Move the camera (direction and distance kept) so that it looks at the centre of the nodes
  /// of e: the view follows a plate that swings away.
  void centreCameraOn(const VecX& e);
  /// The active camera as plain numbers (position, focal point, view up, clipping range [m],
  /// view angle [deg], parallel scale, parallel projection), to put back after something else
  /// moved it.
  struct CameraState {
    std::array<double, 3> position{}, focalPoint{}, viewUp{};
    std::array<double, 2> clippingRange{0.01, 1000};
    double viewAngle = 30, parallelScale = 1;
    bool parallel = false;
  };
  CameraState camera() const;
  void setCamera(const CameraState& c);
  void setRange(double lo, double hi);
  void setAutoRange();
  /// While held (a drag), an automatic range only grows to take in each frame's values, so
  /// that the colors stay comparable and the scalar bar is not rebuilt at every step; released,
  /// the next frame fits it again.
  void holdRange(bool on);
  /// Color by another field (throws std::invalid_argument for an unknown one); with the color
  /// map "auto" the map follows the field (viridis, or cool-warm for a signed one).
  void setField(const std::string& field);
  /// "auto" or a name of colorMapNames() (throws std::invalid_argument otherwise).
  void setColorMap(const std::string& name);
  /// The map in use (resolved: never "auto"), its color at a field value, the scalar bar's labels.
  std::string colorMap() const;
  std::array<double, 3> colorAt(double value) const;
  ScalarBarLabels scalarBar() const;
  /// Bounds (x0, x1, y0, y1, z0, z1) of the surface shown [m], as drawn.
  std::array<double, 6> shownBounds() const;
  /// Node labels, constraint and load symbols (shown on the next setArrows / frame).
  ModelMarks& marks();
  /// Draw the rigid bodies and joints of a multibody scene (BodyMarks.hpp) in this renderer
  /// from now on; placed by bodies()->place(q) with each state.
  void setBodies(const BodySet& set);
  /// The bodies drawn, or null (a scene without bodies, or before setBodies).
  BodyMarks* bodies();
  /// The field's range over the states (symmetric about 0 for a diverging map, as the automatic range).
  std::array<double, 2> fieldRange(const std::vector<VecX>& states) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
