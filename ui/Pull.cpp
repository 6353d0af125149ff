// The pull gesture, its picking and its mailbox (Pull.hpp).
#include "Pull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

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
  std::optional<MaterialPick> under;  // in a sampled cell's screen triangle: the mouse is on the plate
  double underDepth = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> s(n * n);
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double xi = i / double(n - 1), eta = j / double(n - 1);
        const Vec3 p = midSurfacePoint(m, e, el, xi, eta);
        s[n * i + j] = project(vp, p);
        const double d = (s[n * i + j].head<2>() - mouse).norm(), depth = s[n * i + j].z();
        if (depth < -1 || depth > 1) continue;  // outside the view's depth range
        if (d < bestDistance - 1e-9 || (d <= bestDistance + 1e-9 && depth < bestDepth)) {
          bestDistance = d;
          bestDepth = depth;
          best = MaterialPick{el, xi, eta, p};
        }
      }
    // Each cell of the sampling as two screen triangles: where one holds the mouse, the
    // material point there (barycentric in (ξ, η)), the nearest to the camera; so that a press
    // anywhere on a zoomed-in plate grabs it, however far the samples lie apart on screen.
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j + 1 < n; ++j) {
        const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
        for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
          const Eigen::Vector3d& a = s[n * corner[tri[0]][0] + corner[tri[0]][1]];
          const Eigen::Vector3d& b = s[n * corner[tri[1]][0] + corner[tri[1]][1]];
          const Eigen::Vector3d& c = s[n * corner[tri[2]][0] + corner[tri[2]][1]];
          Eigen::Matrix2d T;
          T << b.x() - a.x(), c.x() - a.x(), b.y() - a.y(), c.y() - a.y();
          if (std::abs(T.determinant()) < 1e-12) continue;  // seen edge-on
          const Eigen::Vector2d uv = T.inverse() * (mouse - a.head<2>());
          if (uv.minCoeff() < -1e-9 || uv.sum() > 1 + 1e-9) continue;
          const double depth = a.z() + uv[0] * (b.z() - a.z()) + uv[1] * (c.z() - a.z());
          if (depth < -1 || depth > 1 || depth >= underDepth) continue;
          underDepth = depth;
          auto at = [&](int k, int q) { return corner[tri[k]][q] / double(n - 1); };
          const double xi = at(0, 0) + uv[0] * (at(1, 0) - at(0, 0)) + uv[1] * (at(2, 0) - at(0, 0));
          const double eta = at(0, 1) + uv[0] * (at(1, 1) - at(0, 1)) + uv[1] * (at(2, 1) - at(0, 1));
          under = MaterialPick{el, std::clamp(xi, 0.0, 1.0), std::clamp(eta, 0.0, 1.0), Vec3::Zero()};
        }
      }
  }
  if (!best) best = under;  // a sample within the radius keeps the old pick (where it grabbed, it still does)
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
