// A force drawn in the view (issue 19, docs/gui.md "Dragging a static equilibrium"): an arrow
// from the point the force acts on, along the force, and its magnitude in N as a label at the
// tip. The arrow's length is relative to the model's size: `longest` (StaticDragTool: 1.5
// render::markScale(), the load symbols' scale) for the largest force of the gesture so far,
// in proportion below it, so that a growing reaction keeps the arrow on screen and a shrinking
// one shows it shrinking. The static drag draws its reaction with it; the pull's rubber band
// (PullTool) labels its force in the same style (styleForceLabel).
#pragma once
#include <memory>
#include <string>

#include "Types.hpp"

class vtkActor;
class vtkRenderer;
class vtkTextActor;

namespace ancf::ui {

/// Where the arrow of force F [N] acting at p [m] is drawn: from p along F, `longest` [m] ×
/// |F| / largest long (largest: the largest |F| of the gesture so far, ≥ |F|; F = 0: no length),
/// with the label "<name> = |F| N" (3 significant digits).
struct ForceArrowGeometry {
  Vec3 tail = Vec3::Zero(), tip = Vec3::Zero();
  Vec3 force = Vec3::Zero();
  std::string label;
};
ForceArrowGeometry forceArrowGeometry(const Vec3& p, const Vec3& F, double largest, double longest,
                                      const std::string& name);

/// The label of a force in the view: bold, 14 pt, in the given color, placed in world coordinates.
void styleForceLabel(vtkTextActor* label, double red, double green, double blue);

/// The arrow and its label in a renderer: added at construction, removed at destruction.
class ForceArrow {
 public:
  ForceArrow(vtkRenderer* renderer, const Vec3& color);
  ~ForceArrow();
  ForceArrow(const ForceArrow&) = delete;
  ForceArrow& operator=(const ForceArrow&) = delete;
  /// Draw it there (a force of zero length: the label only).
  void place(const ForceArrowGeometry& g);
  const ForceArrowGeometry& geometry() const { return geometry_; }
  vtkActor* actor() const;
  vtkTextActor* label() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ForceArrowGeometry geometry_;
};

}  // namespace ancf::ui
