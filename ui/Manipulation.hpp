// The maths of direct manipulation in the 3D view, without a window (so that tests reach it):
// projection of world points to widget pixels and back (rays), picking the handle nearest the
// mouse, dragging a node in the view plane or along an axis, swinging a gradient's arrow tip on
// a sphere around its node (or changing its length only), snapping to 0.05, and the size of a
// table-drag step for the model at hand. Pixels: Qt widget coordinates, origin top-left, y down.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "Model.hpp"
#include "Types.hpp"

namespace ancf::ui {

/// The camera as a world → clip transform for a viewport of width × height pixels.
struct ViewProjection {
  Eigen::Matrix4d worldToClip = Eigen::Matrix4d::Identity();
  double width = 1, height = 1;
  /// From SurfacePipeline::worldToClip (row-major).
  static ViewProjection fromRowMajor(const std::array<double, 16>& m, double width, double height);
};

/// Pixel position (x, y) and normalized depth (−1 near … 1 far) of world point p.
Eigen::Vector3d project(const ViewProjection& vp, const Vec3& p);

struct Ray {
  Vec3 origin, direction;  ///< direction unit, away from the camera
};
/// The line of world points that project onto pixel (x, y).
Ray pixelRay(const ViewProjection& vp, double x, double y);
/// The camera's viewing direction (unit, into the screen).
Vec3 viewDirection(const ViewProjection& vp);

/// Index of the handle whose projection lies nearest pixel (x, y) within radius pixels (the
/// nearest to the camera among those equally near), or −1.
int pickNearest(const ViewProjection& vp, const std::vector<Vec3>& handles, double x, double y, double radius);

/// Node drag in the view plane through `anchor` (the node's r when the drag began): the new r,
/// such that the pixel `from` (where the drag began) maps to anchor and `to` to the result.
Vec3 dragInViewPlane(const ViewProjection& vp, const Vec3& anchor, double fromX, double fromY, double toX, double toY);
/// Node drag along a world axis (0 x, 1 y, 2 z) through anchor: the point of that line nearest
/// the mouse ray, offset as it was at the start of the drag (no change where the axis is within
/// 6° of the line of sight: the mouse cannot say how far).
Vec3 dragAlongAxis(const ViewProjection& vp, const Vec3& anchor, int axis, double fromX, double fromY, double toX,
                   double toY);

/// Where the mouse ray through pixel (x, y) meets the sphere (centre, radius) on the side facing
/// the camera (front) or away from it; where it misses, the sphere's point nearest the ray.
Vec3 sphereDrag(const ViewProjection& vp, const Vec3& centre, double radius, double x, double y, bool front = true);
/// Parameter s of the point centre + s·direction (direction unit) nearest the mouse ray.
double lineParameter(const ViewProjection& vp, const Vec3& centre, const Vec3& direction, double x, double y);

/// Round to the nearest multiple of step.
double snap(double value, double step);
Vec3 snap(const Vec3& v, double step);
constexpr double kSnapStep = 0.05;

/// A gradient dragged by its arrow tip: the gradient g0 at node r, arrow tip r + scale·g.
/// lengthOnly (Shift): g keeps its direction, its length follows the mouse along the arrow;
/// otherwise g keeps its length and points at the mouse on the sphere around r. snapped (Ctrl):
/// components (or the length) in steps of kSnapStep.
Vec3 dragGradient(const ViewProjection& vp, const Vec3& r, const Vec3& g0, double scale, double x, double y,
                  bool lengthOnly, bool snapped);

/// Table drag: change of coordinate k (0..11 of a node) per pixel: positions 0.01 of the
/// model's length scale (largest element side), gradients (dimensionless) 0.01; fine: a tenth.
double tableDragStep(int k, double lengthScale, bool fine);

/// Of the three coordinates of vector q (0 r, 1 r_x, 2 r_y, 3 r_z) of node n, which are free.
std::array<bool, 3> freeComponents(const Model& m, int node, int q);
/// Keep the fixed components at their old values.
Vec3 keepFixed(const std::array<bool, 3>& free, const Vec3& before, const Vec3& after);

/// One handle: node n, vector q; its index in the list handlePositions() gives is nodalColumn(n, q) = 4 n + q.
struct HandleId {
  int node = -1, vector = 0;
  bool valid() const { return node >= 0; }
  int index() const { return nodalColumn(node, vector); }
  static HandleId at(int index) { return {nodeOfColumn(index), vectorOfColumn(index)}; }
};
/// World positions of the 4 handles of each node of e: r, r + scale r_x, r + scale r_y, r + scale r_z.
std::vector<Vec3> handlePositions(const VecX& e, int nodes, double scale);
/// "node B (1)" (paper's letters for a one-element mesh) or "node 17".
std::string nodeName(const Model& m, int node);
/// The tooltip of a handle: node, vector, its value (and length for a gradient), fixed or not.
std::string handleDescription(const Model& m, const VecX& e, HandleId h);

/// Playback at `speed` × real time: the index of the last stored snapshot whose time is at most
/// tStart + speed × elapsed (times ascending; 0 where none is). speed ≤ 0: the newest.
int playbackIndex(const std::vector<double>& times, double tStart, double speed, double elapsed);

}  // namespace ancf::ui
