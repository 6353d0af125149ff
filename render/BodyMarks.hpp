// The rigid bodies and joints of a multibody scene (core/multibody/, docs/multibody.md), drawn at
// a state: each body's `shape` (box with its edge lengths, cylinder along body z, sphere; centred
// on the centre of mass, in body axes) posed by r and A = [a1 a2 a3] of its natural coordinates,
// a frame triad per body (arrows along a1, a2, a3 in red, green, blue), and a marker per joint
// at its current point: spherical a ball, revolute a short cylinder along its current axis,
// prismatic a long thin box along it, fixed a cube; a joint to the ground also carries a dark
// cone whose tip touches the joint (the anchor). The joint's point and axis are carried by the
// body they were given in at t = 0 (body2, or body1 where body2 is the ground), as in
// Multibody::compile. Plain data here (tests check it); VTK stays in BodyMarks.cpp and
// private/BodyPolyData.hpp (VtkExport.hpp writes it as .vtp).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "Scene.hpp"

class vtkRenderer;

namespace ancf::render {

/// bodies[].shape: its extent along the body axes [m] (box: edges; cylinder: 2r, 2r, length;
/// sphere: 2r each); None where the body has no shape (only its triad is drawn).
struct BodyShape {
  enum class Kind { None, Box, Cylinder, Sphere };
  Kind kind = Kind::None;
  Vec3 size = Vec3::Zero();
};

/// A body at a state: centre of mass r and rotation A (body → world), from its natural coordinates.
struct BodyPose {
  Vec3 r = Vec3::Zero();
  Mat3 A = Mat3::Identity();
};

/// A joint at a state: its kind, world point and unit axis (revolute, prismatic; the carrying
/// body's a3 direction otherwise), and whether one side is the ground.
struct JointMark {
  JointKind kind = JointKind::Spherical;
  Vec3 at = Vec3::Zero(), axis = Vec3::UnitZ();
  bool grounded = false;
};

/// What the drawing of a scene's bodies needs, read once from the scene (it keeps no reference).
class BodySet {
 public:
  BodySet() = default;
  explicit BodySet(const Scene& scene);
  bool empty() const { return shapes_.empty() && joints_.empty(); }
  int bodyCount() const { return static_cast<int>(shapes_.size()); }
  const std::vector<BodyShape>& shapes() const { return shapes_; }
  /// The bodies' coordinates at t = 0 (Multibody::initialize): where an editor draws them.
  const VecX& initial() const { return q0_; }
  /// Body b at the bodies' coordinates q (State::bodies.q, 12 per body).
  BodyPose pose(const VecX& q, int b) const;
  std::vector<JointMark> joints(const VecX& q) const;
  /// The markers' length scale: the largest body extent, or the plate's markScale() where that
  /// is more [m]. Triads are 0.7 × their body's extent long (this scale for a body without shape).
  double scale() const { return scale_; }
  double triadLength(int b) const;
  /// Bounds (x0, x1, y0, y1, z0, z1) of everything drawn at q [m].
  std::array<double, 6> bounds(const VecX& q) const;

 private:
  struct Joint {
    JointKind kind;
    int carrier;  ///< body whose frame carries the point and axis (−1: none, both ground)
    bool grounded;
    Vec3 local, axisLocal;  ///< in the carrier's axes (world where carrier < 0)
  };
  std::vector<BodyShape> shapes_;
  std::vector<Joint> joints_;
  double scale_ = 1;
  VecX q0_;
};

/// The bodies in a vtkRenderer (one actor per state shown, colors by cell).
class BodyMarks {
 public:
  BodyMarks(BodySet set, vtkRenderer* renderer);
  ~BodyMarks();
  BodyMarks(const BodyMarks&) = delete;
  BodyMarks& operator=(const BodyMarks&) = delete;
  const BodySet& set() const;
  /// Draw the bodies at q (one state).
  void place(const VecX& q);
  /// Several states overlaid (a strobe picture): the older ones faded towards white, the last in
  /// full color and alone with its triads.
  void placeStrobe(const std::vector<VecX>& qs);
  void setVisible(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
