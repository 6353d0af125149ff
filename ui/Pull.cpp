// The pull gesture, its picking and its mailbox (Pull.hpp).
#include "Pull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ShapeFunctions.hpp"

namespace ancf::ui {

namespace {

Vec3 midSurfacePoint(const Model& m, const VecX& e, int el, double xi, double eta) {
  return pullPoint(m, {el, xi, eta, Vec3::Zero(), 0, 0}, e);
}

Eigen::Vector2d pixel(const ViewProjection& vp, const Vec3& p) { return project(vp, p).head<2>(); }

}  // namespace

std::optional<MaterialPick> pickMaterialPoint(const Model& m, const VecX& e, const ViewProjection& vp, double x,
                                              double y, double radius) {
  constexpr int n = 9;
  const Eigen::Vector2d mouse(x, y);
  std::optional<MaterialPick> best;
  double bestDistance = radius, bestDepth = std::numeric_limits<double>::infinity();
  for (int el = 0; el < m.mesh.elementCount(); ++el)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double xi = i / double(n - 1), eta = j / double(n - 1);
        const Vec3 p = midSurfacePoint(m, e, el, xi, eta);
        const Eigen::Vector3d s = project(vp, p);
        const double d = (s.head<2>() - mouse).norm(), depth = s.z();
        if (depth < -1 || depth > 1) continue;  // outside the view's depth range
        if (d < bestDistance - 1e-9 || (d <= bestDistance + 1e-9 && depth < bestDepth)) {
          bestDistance = d;
          bestDepth = depth;
          best = MaterialPick{el, xi, eta, p};
        }
      }
  if (!best) return best;
  // Gauss–Newton on (ξ, η): the screen position of the point onto the mouse (a few iterations,
  // central differences, clamped to the element).
  MaterialPick& b = *best;
  for (int it = 0; it < 6; ++it) {
    const Eigen::Vector2d r = pixel(vp, midSurfacePoint(m, e, b.element, b.xi, b.eta)) - mouse;
    if (r.norm() < 1e-3) break;
    constexpr double h = 1e-5;
    Eigen::Matrix2d J;
    J.col(0) = (pixel(vp, midSurfacePoint(m, e, b.element, b.xi + h, b.eta)) -
                pixel(vp, midSurfacePoint(m, e, b.element, b.xi - h, b.eta))) /
               (2 * h);
    J.col(1) = (pixel(vp, midSurfacePoint(m, e, b.element, b.xi, b.eta + h)) -
                pixel(vp, midSurfacePoint(m, e, b.element, b.xi, b.eta - h))) /
               (2 * h);
    if (std::abs(J.determinant()) < 1e-12) break;  // the element seen edge-on
    const Eigen::Vector2d step = -(J.inverse() * r);
    b.xi = std::clamp(b.xi + step[0], 0.0, 1.0);
    b.eta = std::clamp(b.eta + step[1], 0.0, 1.0);
  }
  b.point = midSurfacePoint(m, e, b.element, b.xi, b.eta);
  return best;
}

std::optional<PullRequest> PullGesture::grab(const VecX& e, const ViewProjection& vp, double x, double y,
                                             double strength, double dampingRatio) {
  const std::optional<MaterialPick> p = pickMaterialPoint(m_, e, vp, x, y);
  if (!p) return std::nullopt;
  spring_ = rule_.spring(p->element, p->xi, p->eta, strength, dampingRatio);
  pull_ = {p->element, p->xi, p->eta, p->point, spring_.stiffness, spring_.damping};
  anchor_ = p->point;
  fromX_ = x;
  fromY_ = y;
  active_ = true;
  return PullRequest{PullEvent::Kind::Start, pull_};
}

std::optional<PullRequest> PullGesture::move(const ViewProjection& vp, double x, double y) {
  if (!active_) return std::nullopt;
  const Vec3 target = dragInViewPlane(vp, anchor_, fromX_, fromY_, x, y);
  if (target == pull_.target) return std::nullopt;
  pull_.target = target;
  return PullRequest{PullEvent::Kind::Move, pull_};
}

std::optional<PullRequest> PullGesture::release() {
  if (!active_) return std::nullopt;
  active_ = false;
  return PullRequest{PullEvent::Kind::Release, pull_};
}

Vec3 PullGesture::springForce(const VecX& e) const { return pullForceVector(m_, pull_, e, nullptr); }

}  // namespace ancf::ui
