// The multibody layer: rigid bodies, joints between them (or to the ground), drivers, and plate
// nodes attached to bodies, for the implicit integrator and statics (docs/multibody.md).
// A rigid body is described by natural coordinates q = [r, a1, a2, a3] (García de Jalón & Bayo
// 1994; the "rigid ANCF" body of Shabana): r the centre of mass, a_k the body axes in the world
// frame (the columns of the rotation matrix A, body → world), 12 numbers held to a rotation by
// the six rigidity conditions a_i · a_j = δ_ij. The mass matrix is then constant,
// T = ½ m |ṙ|² + ½ Σ J̄_ij ȧ_i · ȧ_j with J̄ = ∫ ρ X Xᵀ dV = ½ tr(I) 1 − I, there is no
// quadratic-velocity force, and every constraint is at most quadratic (Constraint.hpp), as the
// plate's own equations have a constant mass matrix. Constraints enter by Lagrange multipliers
// (index 3); the plate coordinates fixed by constraints[] stay eliminated exactly.
#pragma once
#include <string>
#include <vector>

#include "Constraint.hpp"
#include "EnumNames.hpp"
#include "Model.hpp"
#include "SparseMatrix.hpp"
#include "State.hpp"

namespace ancf {

/// bodies[]: what a scene says of one rigid body.
struct RigidBodySpec {
  std::string name;
  double mass = 1;                          ///< [kg]
  Mat3 inertia = Mat3::Identity();          ///< about the centre of mass, body axes [kg m²]
  Vec3 position = Vec3::Zero();             ///< centre of mass at t = 0, world [m]
  Eigen::Vector4d orientation{1, 0, 0, 0};  ///< unit quaternion [w, x, y, z], body → world
  Vec3 velocity = Vec3::Zero();             ///< of the centre of mass at t = 0 [m/s]
  Vec3 angularVelocity = Vec3::Zero();      ///< world frame [rad/s]
};

enum class JointKind { Spherical, Revolute, Prismatic, Fixed };
inline constexpr std::array<EnumName<JointKind>, 4> kJointKinds{{{JointKind::Spherical, "spherical"},
                                                                 {JointKind::Revolute, "revolute"},
                                                                 {JointKind::Prismatic, "prismatic"},
                                                                 {JointKind::Fixed, "fixed"}}};

/// joints[]: between body1 and body2 (−1: the ground), at the world point `at` and about or
/// along the world `axis` at t = 0; `motion` (driven) prescribes the relative angle [rad]
/// (revolute, right-handed about the axis) or slide [m] (prismatic, along it) as f(t) − f(0).
struct JointSpec {
  std::string name;
  JointKind kind = JointKind::Spherical;
  int body1 = -1, body2 = -1;
  Vec3 at = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  bool driven = false;
  TimeFunction motion;
};

enum class AttachmentKind { Spherical, Clamp, ClampNormal };
inline constexpr std::array<EnumName<AttachmentKind>, 3> kAttachmentKinds{
    {{AttachmentKind::Spherical, "spherical"},
     {AttachmentKind::Clamp, "clamp"},
     {AttachmentKind::ClampNormal, "clamp_normal"}}};

/// attachments[]: plate nodes tied to a body (−1: the ground) as they are at t = 0: r follows
/// the body point (spherical), r, r_x, r_y follow the body frame (clamp), or all 12 (clamp_normal).
struct AttachmentSpec {
  std::vector<int> nodes;
  int body = -1;
  AttachmentKind kind = AttachmentKind::Spherical;
};

struct MultibodySpec {
  std::vector<RigidBodySpec> bodies;
  std::vector<JointSpec> joints;
  std::vector<AttachmentSpec> attachments;
  bool empty() const { return bodies.empty() && joints.empty() && attachments.empty(); }
};

/// The compiled multibody system of a model: the constraint equations and the bodies' mass.
class Multibody {
 public:
  Multibody() = default;
  /// The constraints of a spec whose graph a scene reader has checked (names, node ids, axes).
  static Multibody compile(const MultibodySpec& spec, const Model& m);

  bool active() const { return !spec_.empty(); }
  const MultibodySpec& spec() const { return spec_; }
  int bodyCount() const { return static_cast<int>(spec_.bodies.size()); }
  int coordinateCount() const { return 12 * bodyCount(); }
  int constraintCount() const { return static_cast<int>(constraints_.size()); }
  const std::vector<ScalarConstraint>& constraints() const { return constraints_; }
  const std::vector<TimeFunction>& drivers() const { return drivers_; }
  /// The rows of joint j in the constraint list: [first, first + count).
  std::pair<int, int> jointRows(int j) const { return jointRows_[static_cast<size_t>(j)]; }
  /// J̄ = ½ tr(I) 1 − I of body b (body axes) [kg m²].
  const Mat3& eulerTensor(int b) const { return euler_[static_cast<size_t>(b)]; }

  /// q and v of the bodies at t = 0 (s.bodies; the rest of s as it is).
  void initialize(State& s) const;
  /// Reads slots (Constraint.hpp) from the plate vector x and the body vector y.
  SlotReader reader(const VecX& x, const VecX& y) const;

  Vec3 position(const VecX& q, int b) const { return q.segment<3>(12 * b); }
  Mat3 rotation(const VecX& q, int b) const;
  /// [w, x, y, z] with w ≥ 0, of the rotation nearest to A.
  Eigen::Vector4d quaternion(const VecX& q, int b) const;
  /// ω (world) from Ȧ = ω̃ A: ω = ½ Σ a_k × ȧ_k.
  Vec3 angularVelocity(const VecX& q, const VecX& v, int b) const;

  /// y = M_b x on the body coordinates.
  VecX massTimes(const VecX& x) const;
  double kineticEnergy(const VecX& v) const { return 0.5 * v.dot(massTimes(v)); }
  /// The gravity loads of the model on the bodies (on r), at t (or load level τ in statics).
  VecX gravityForce(const Model& m, double t, bool statics) const;
  /// Gravity's potential −Σ scale m g · r of the bodies at t [J].
  double gravityPotential(const Model& m, const VecX& q, double t, bool statics) const;

  /// Φ(e, q, t) of every constraint.
  VecX values(const VecX& e, const VecX& q, double t) const;
  /// Newton column of slot component `slot` (the plate's free index, or nf + body coordinate);
  /// −1 where the plate coordinate is prescribed (it is not an unknown).
  int column(const Model& m, int slot) const;
  /// Φ_x (constraints × [plate free, bodies]).
  SparseMatrix jacobian(const Model& m, const VecX& e, const VecX& q, double t) const;
  /// Σ λ_k ∇Φ_k onto every plate coordinate (plate, dofCount) and body coordinate (body).
  void addForce(const VecX& e, const VecX& q, double t, const VecX& lambda, VecX& plate, VecX& body) const;
  /// The reaction of joint j: the force and the moment about the joint's point (world) that
  /// body1 exerts on body2 through it; where body2 is the ground, minus those on body1 (the
  /// constraint force on a body is −Φ_qᵀλ; on natural coordinates its moment about the centre
  /// of mass is Σ a_k × f_k).
  std::pair<Vec3, Vec3> jointReaction(const VecX& e, const VecX& q, double t, const VecX& lambda, int j) const;

 private:
  MultibodySpec spec_;
  int dofs_ = 0;  ///< plate coordinates: body slots start here
  std::vector<ScalarConstraint> constraints_;
  std::vector<TimeFunction> drivers_;
  std::vector<std::pair<int, int>> jointRows_;
  std::vector<Vec3> jointLocal_;  ///< the joint's point in the frame of body2 (body1 where body2 is the ground)
  std::vector<Mat3> euler_;
};

/// Rotation matrix of a unit quaternion [w, x, y, z].
Mat3 quaternionMatrix(const Eigen::Vector4d& q);

}  // namespace ancf
