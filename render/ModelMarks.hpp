// What the model says besides the shape, drawn on it: node labels (the paper's A–D for one
// element, node ids otherwise), a symbol at every constrained node (a cube where r, r_x and r_y
// are fixed — a clamp — a sphere where fewer are, e.g. a spherical joint fixing r), and the
// loads: point and line loads as arrows whose tip touches the loaded point (the largest
// 0.6 markScale() long), pressure as arrows of 0.5 markScale() along the normals of the loaded
// elements (at most one per cell of an 8 × 8 × 8 grid over the loaded area), pushing on the side
// the pressure acts, a follower pressure in a darker color; gravity as one teal arrow of
// 0.8 markScale() from the centre of the nodes along g; a moment per length along an edge as
// the engineers' double-headed arrow (right-hand rule) from the edge's midpoint, blue, the
// largest 0.6 markScale() long. Follows the drawn state; VTK stays private.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "Model.hpp"

class vtkRenderer;

namespace ancf::render {

/// The symbols' geometry, plain data (tests check it): one arrow per load symbol.
struct LoadArrow {
  enum class Kind { Force, Pressure, FollowerPressure, Gravity, Moment };
  Vec3 tail = Vec3::Zero(), tip = Vec3::Zero();
  Kind kind = Kind::Force;
  /// A moment's second head: an arrow from tail to tail + 0.78 (tip − tail) drawn with it.
  bool doubleHead = false;
};
/// Nodes with a constrained coordinate: node id and whether r, r_x and r_y are all fixed (a clamp).
struct ConstraintMark {
  int node = 0;
  bool clamped = false;
};
std::vector<ConstraintMark> constraintMarks(const Model& m);
/// The length of the symbols: the largest element side, or an eighth of the reference mesh's
/// diagonal where that is more (so that the symbols of a fine mesh can still be seen) [m].
double markScale(const Model& m);
std::vector<LoadArrow> loadArrows(const Model& m, const VecX& e);
/// The loads as drawn: the model's, each pressure's elements thinned to the spread-out few.
std::vector<Load> drawnLoads(const Model& m);
std::vector<LoadArrow> loadArrows(const Model& m, const std::vector<Load>& drawn, const VecX& e);
/// "A".."D" for a one-element model, else the node id.
std::string nodeLabel(const Model& m, int node);

class ModelMarks {
 public:
  /// Adds its (hidden) actors to `renderer`.
  ModelMarks(const Model& model, vtkRenderer* renderer);
  ~ModelMarks();
  ModelMarks(const ModelMarks&) = delete;
  ModelMarks& operator=(const ModelMarks&) = delete;
  void setNodeLabels(bool on);
  void setConstraints(bool on);
  void setLoads(bool on);
  bool nodeLabels() const;
  bool constraints() const;
  bool loads() const;
  /// Place every visible mark on the drawn state e.
  void place(const VecX& e);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
