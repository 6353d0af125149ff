// The constraint equations of the multibody layer in natural coordinates (Multibody.hpp;
// García de Jalón & Bayo 1994, ch. 3): rigidity a_i · a_j = δ_ij, the joints' point and axis
// conditions, drivers, and the attachments of plate nodal vectors to a body frame.
#include "Multibody.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "Assembly.hpp"

namespace ancf {

Mat3 quaternionMatrix(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

namespace {

/// Slot of body coordinate vector k (0: r, 1–3: a_k) of body b.
int bodySlot(int dofs, int b, int k) { return dofs + 12 * b + 3 * k; }

/// The world point of body b (−1: ground) whose body-frame position is X: r + Σ X_k a_k.
LinearVector bodyPoint(int dofs, int b, const Vec3& X) {
  LinearVector p;
  if (b < 0) {
    p.constant = X;
    return p;
  }
  p.terms = {{bodySlot(dofs, b, 0), 1.0},
             {bodySlot(dofs, b, 1), X[0]},
             {bodySlot(dofs, b, 2), X[1]},
             {bodySlot(dofs, b, 3), X[2]}};
  return p;
}

/// The world vector of body b (−1: ground) whose body-frame components are s: Σ s_k a_k.
LinearVector bodyVector(int dofs, int b, const Vec3& s) {
  LinearVector p;
  if (b < 0) {
    p.constant = s;
    return p;
  }
  p.terms = {{bodySlot(dofs, b, 1), s[0]}, {bodySlot(dofs, b, 2), s[1]}, {bodySlot(dofs, b, 3), s[2]}};
  return p;
}

LinearVector difference(const LinearVector& u, const LinearVector& w) {
  LinearVector d = u;
  for (const auto& [slot, c] : w.terms) d.terms.push_back({slot, -c});
  d.constant -= w.constant;
  return d;
}

LinearVector constantVector(const Vec3& c) {
  LinearVector v;
  v.constant = c;
  return v;
}

ScalarConstraint dot(const LinearVector& u, const LinearVector& w, double rhs = 0) {
  ScalarConstraint k;
  k.terms.push_back({Coefficient{}, u, w});
  k.rhs = rhs;
  return k;
}

/// Unit vectors v, w with (u, v, w) right-handed orthonormal.
std::pair<Vec3, Vec3> perpendiculars(const Vec3& u) {
  Eigen::Index k = 0;
  u.cwiseAbs().minCoeff(&k);
  const Vec3 v = u.cross(Vec3::Unit(k)).normalized();
  return {v, u.cross(v)};
}

}  // namespace

Multibody Multibody::compile(const MultibodySpec& spec, const Model& m) {
  Multibody mb;
  mb.spec_ = spec;
  mb.dofs_ = m.dofCount();
  const int n = mb.dofs_;
  std::vector<Mat3> A0;
  std::vector<Vec3> r0;
  for (const RigidBodySpec& b : spec.bodies) {
    A0.push_back(quaternionMatrix(b.orientation));
    r0.push_back(b.position);
    mb.euler_.push_back(0.5 * b.inertia.trace() * Mat3::Identity() - b.inertia);
  }
  auto frame = [&](int b) { return b < 0 ? Mat3(Mat3::Identity()) : A0[static_cast<size_t>(b)]; };
  auto origin = [&](int b) { return b < 0 ? Vec3(Vec3::Zero()) : r0[static_cast<size_t>(b)]; };
  // Body-frame components of a world point / vector at t = 0.
  auto localPoint = [&](int b, const Vec3& x) { return Vec3(frame(b).transpose() * (x - origin(b))); };
  auto localVector = [&](int b, const Vec3& x) { return Vec3(frame(b).transpose() * x); };
  std::vector<ScalarConstraint>& rows = mb.constraints_;
  auto vectorRows = [&](const LinearVector& d) {
    for (int c = 0; c < 3; ++c) rows.push_back(dot(d, constantVector(Vec3::Unit(c))));
  };
  // Rigidity: a_i · a_j = δ_ij.
  for (int b = 0; b < mb.bodyCount(); ++b)
    for (int i = 1; i <= 3; ++i)
      for (int j = i; j <= 3; ++j)
        rows.push_back(dot(bodyVector(n, b, Vec3::Unit(i - 1)), bodyVector(n, b, Vec3::Unit(j - 1)), i == j ? 1.0 : 0.0));
  for (const JointSpec& j : spec.joints) {
    const int first = mb.constraintCount();
    const int b1 = j.body1, b2 = j.body2;
    const Vec3 u = j.axis.normalized();
    const auto [v, w] = perpendiculars(u);
    const LinearVector p1 = bodyPoint(n, b1, localPoint(b1, j.at)), p2 = bodyPoint(n, b2, localPoint(b2, j.at));
    auto vec1 = [&](const Vec3& x) { return bodyVector(n, b1, localVector(b1, x)); };
    auto vec2 = [&](const Vec3& x) { return bodyVector(n, b2, localVector(b2, x)); };
    int driver = -1;
    if (j.driven) {
      driver = static_cast<int>(mb.drivers_.size());
      mb.drivers_.push_back(j.motion);
    }
    switch (j.kind) {
      case JointKind::Spherical: vectorRows(difference(p2, p1)); break;
      case JointKind::Fixed: {
        vectorRows(difference(p2, p1));
        const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
        rows.push_back(dot(vec1(x), vec2(y)));
        rows.push_back(dot(vec1(x), vec2(z)));
        rows.push_back(dot(vec1(y), vec2(z)));
        break;
      }
      case JointKind::Revolute: {
        vectorRows(difference(p2, p1));
        rows.push_back(dot(vec1(u), vec2(v)));
        rows.push_back(dot(vec1(u), vec2(w)));
        if (driver >= 0) {
          // Body 2 turned by θ about u relative to body 1: A2 v2 = cos θ A1 v1 + sin θ A1 w1, so
          // A2 v2 · (cos θ A1 w1 − sin θ A1 v1) = 0.
          ScalarConstraint k;
          k.terms.push_back({Coefficient{1.0, driver, false}, vec2(v), vec1(w)});
          k.terms.push_back({Coefficient{-1.0, driver, true}, vec2(v), vec1(v)});
          rows.push_back(k);
        }
        break;
      }
      case JointKind::Prismatic: {
        const LinearVector d = difference(p2, p1);
        rows.push_back(dot(vec1(u), vec2(v)));
        rows.push_back(dot(vec1(u), vec2(w)));
        rows.push_back(dot(vec1(v), vec2(w)));
        rows.push_back(dot(d, vec1(v)));
        rows.push_back(dot(d, vec1(w)));
        if (driver >= 0) {
          ScalarConstraint k = dot(d, vec1(u));
          k.driver = driver;
          k.offsetScale = 1.0;
          rows.push_back(k);
        }
        break;
      }
    }
    mb.jointRows_.push_back({first, mb.constraintCount() - first});
    mb.jointLocal_.push_back(b2 >= 0 ? localPoint(b2, j.at) : localPoint(b1, j.at));
  }
  const VecX& e0 = m.initialPositions;
  for (const AttachmentSpec& a : spec.attachments) {
    const int vectors = a.kind == AttachmentKind::Spherical ? 1 : a.kind == AttachmentKind::Clamp ? 3 : 4;
    for (int node : a.nodes)
      for (int q = 0; q < vectors; ++q) {
        const int slot = coordinateIndex(node, q, 0);
        const Vec3 x = e0.segment<3>(slot);
        LinearVector plate;
        plate.terms = {{slot, 1.0}};
        vectorRows(difference(plate, q == 0 ? bodyPoint(n, a.body, localPoint(a.body, x))
                                            : bodyVector(n, a.body, localVector(a.body, x))));
      }
  }
  return mb;
}

void Multibody::initialize(State& s) const {
  const int nb = bodyCount();
  s.bodies.q = VecX::Zero(12 * nb);
  s.bodies.v = VecX::Zero(12 * nb);
  s.bodies.a = VecX::Zero(12 * nb);
  for (int b = 0; b < nb; ++b) {
    const RigidBodySpec& sp = spec_.bodies[static_cast<size_t>(b)];
    const Mat3 A = quaternionMatrix(sp.orientation);
    s.bodies.q.segment<3>(12 * b) = sp.position;
    s.bodies.v.segment<3>(12 * b) = sp.velocity;
    for (int k = 0; k < 3; ++k) {
      s.bodies.q.segment<3>(12 * b + 3 + 3 * k) = A.col(k);
      s.bodies.v.segment<3>(12 * b + 3 + 3 * k) = sp.angularVelocity.cross(A.col(k));
    }
  }
  s.bodies.lambda = VecX::Zero(constraintCount());
  s.bodies.residual.resize(0);
}

SlotReader Multibody::reader(const VecX& x, const VecX& y) const {
  const int n = dofs_;
  return [&x, &y, n](int slot) -> Vec3 { return slot < n ? Vec3(x.segment<3>(slot)) : Vec3(y.segment<3>(slot - n)); };
}

Mat3 Multibody::rotation(const VecX& q, int b) const {
  Mat3 A;
  for (int k = 0; k < 3; ++k) A.col(k) = q.segment<3>(12 * b + 3 + 3 * k);
  return A;
}

Eigen::Vector4d Multibody::quaternion(const VecX& q, int b) const {
  // The rotation nearest to A (polar factor by SVD), then its quaternion.
  const Eigen::JacobiSVD<Mat3> svd(rotation(q, b), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Quaterniond r(Mat3(svd.matrixU() * svd.matrixV().transpose()));
  Eigen::Vector4d out(r.w(), r.x(), r.y(), r.z());
  return out[0] < 0 ? Eigen::Vector4d(-out) : out;
}

Vec3 Multibody::angularVelocity(const VecX& q, const VecX& v, int b) const {
  Vec3 w = Vec3::Zero();
  for (int k = 0; k < 3; ++k) w += q.segment<3>(12 * b + 3 + 3 * k).cross(v.segment<3>(12 * b + 3 + 3 * k));
  return 0.5 * w;
}

VecX Multibody::massTimes(const VecX& x) const {
  VecX y = VecX::Zero(x.size());
  for (int b = 0; b < bodyCount(); ++b) {
    y.segment<3>(12 * b) = spec_.bodies[static_cast<size_t>(b)].mass * x.segment<3>(12 * b);
    const Mat3& J = euler_[static_cast<size_t>(b)];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) y.segment<3>(12 * b + 3 + 3 * i) += J(i, j) * x.segment<3>(12 * b + 3 + 3 * j);
  }
  return y;
}

VecX Multibody::gravityForce(const Model& m, double t, bool statics) const {
  VecX Q = VecX::Zero(coordinateCount());
  for (const Load& l : m.loads)
    if (l.kind == Load::Kind::Gravity)
      for (int b = 0; b < bodyCount(); ++b)
        Q.segment<3>(12 * b) += loadScale(l, t, statics) * spec_.bodies[static_cast<size_t>(b)].mass * l.vector;
  return Q;
}

double Multibody::gravityPotential(const Model& m, const VecX& q, double t, bool statics) const {
  return -gravityForce(m, t, statics).dot(q);
}

VecX Multibody::values(const VecX& e, const VecX& q, double t) const {
  const SlotReader x = reader(e, q);
  VecX phi(constraintCount());
  for (int k = 0; k < constraintCount(); ++k) phi[k] = constraints_[static_cast<size_t>(k)].value(x, t, drivers_);
  return phi;
}

int Multibody::column(const Model& m, int slot) const {
  return slot < dofs_ ? m.freeIndex[static_cast<size_t>(slot)] : m.freeCount() + slot - dofs_;
}

SparseMatrix Multibody::jacobian(const Model& m, const VecX& e, const VecX& q, double t) const {
  const SlotReader x = reader(e, q);
  std::vector<Eigen::Triplet<double>> trip;
  for (int k = 0; k < constraintCount(); ++k)
    constraints_[static_cast<size_t>(k)].gradient(x, t, drivers_, [&](int slot, const Vec3& g) {
      for (int c = 0; c < 3; ++c) {
        const int col = column(m, slot + c);
        if (col >= 0) trip.emplace_back(k, col, g[c]);
      }
    });
  SparseMatrix G(constraintCount(), m.freeCount() + coordinateCount());
  G.setFromTriplets(trip.begin(), trip.end());
  return G;
}

void Multibody::addForce(const VecX& e, const VecX& q, double t, const VecX& lambda, VecX& plate, VecX& body) const {
  const SlotReader x = reader(e, q);
  for (int k = 0; k < constraintCount(); ++k)
    constraints_[static_cast<size_t>(k)].gradient(x, t, drivers_, [&](int slot, const Vec3& g) {
      if (slot < dofs_) plate.segment<3>(slot) += lambda[k] * g;
      else body.segment<3>(slot - dofs_) += lambda[k] * g;
    });
}

std::pair<Vec3, Vec3> Multibody::jointReaction(const VecX& e, const VecX& q, double t, const VecX& lambda, int j) const {
  const JointSpec& js = spec_.joints[static_cast<size_t>(j)];
  const int b = js.body2 >= 0 ? js.body2 : js.body1;
  const double sign = js.body2 >= 0 ? 1.0 : -1.0;
  const SlotReader x = reader(e, q);
  const int base = dofs_ + 12 * b;
  std::array<Vec3, 4> f{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // on r, a1, a2, a3
  const auto [first, count] = jointRows_[static_cast<size_t>(j)];
  for (int k = first; k < first + count; ++k)
    constraints_[static_cast<size_t>(k)].gradient(x, t, drivers_, [&](int slot, const Vec3& g) {
      if (slot >= base && slot < base + 12) f[static_cast<size_t>((slot - base) / 3)] -= lambda[k] * g;
    });
  const Vec3 r = position(q, b);
  Vec3 moment = Vec3::Zero();
  for (int k = 0; k < 3; ++k) moment += q.segment<3>(12 * b + 3 + 3 * k).cross(f[static_cast<size_t>(k + 1)]);
  const Vec3 p = r + rotation(q, b) * jointLocal_[static_cast<size_t>(j)];
  return {sign * f[0], sign * (moment - (p - r).cross(f[0]))};
}

}  // namespace ancf
