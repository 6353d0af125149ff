// Direct-manipulation maths (see Manipulation.hpp): pinhole projection by the camera's
// 4×4 world → clip matrix, rays through pixels by its inverse, and closest points of lines.
#include "Manipulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ancf::ui {

ViewProjection ViewProjection::fromRowMajor(const std::array<double, 16>& m, double width, double height) {
  ViewProjection vp;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) vp.worldToClip(i, j) = m[4 * i + j];
  vp.width = width;
  vp.height = height;
  return vp;
}

Eigen::Vector3d project(const ViewProjection& vp, const Vec3& p) {
  const Eigen::Vector4d c = vp.worldToClip * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const double w = std::abs(c.w()) > 1e-300 ? c.w() : 1e-300;
  return {(c.x() / w + 1) * 0.5 * vp.width, (1 - c.y() / w) * 0.5 * vp.height, c.z() / w};
}

namespace {

Vec3 unproject(const Eigen::Matrix4d& inv, double nx, double ny, double nz) {
  const Eigen::Vector4d p = inv * Eigen::Vector4d(nx, ny, nz, 1.0);
  return p.head<3>() / p.w();
}

/// Parameter s of the point anchor + s·a (a unit) nearest the ray.
double nearestOnLine(const Vec3& anchor, const Vec3& a, const Ray& ray) {
  const Vec3 w0 = anchor - ray.origin;
  const double b = a.dot(ray.direction), d = a.dot(w0), e = ray.direction.dot(w0);
  const double den = 1 - b * b;
  if (den < 0.01) return 0;  // within 6° of the line of sight: seen end on, no change
  return (b * e - d) / den;
}

}  // namespace

Ray pixelRay(const ViewProjection& vp, double x, double y) {
  const Eigen::Matrix4d inv = vp.worldToClip.inverse();
  const double nx = 2 * x / vp.width - 1, ny = 1 - 2 * y / vp.height;
  const Vec3 nearP = unproject(inv, nx, ny, -1), farP = unproject(inv, nx, ny, 1);
  return {nearP, (farP - nearP).normalized()};
}

Vec3 viewDirection(const ViewProjection& vp) { return pixelRay(vp, 0.5 * vp.width, 0.5 * vp.height).direction; }

int pickNearest(const ViewProjection& vp, const std::vector<Vec3>& handles, double x, double y, double radius) {
  int best = -1;
  double bestDist = radius, bestDepth = 2;
  for (size_t i = 0; i < handles.size(); ++i) {
    const Eigen::Vector3d s = project(vp, handles[i]);
    if (!(s.z() >= -1 && s.z() <= 1)) continue;  // behind the camera or clipped
    const double dist = std::hypot(s.x() - x, s.y() - y);
    if (dist > radius) continue;
    // Nearer on screen wins; within half a pixel, nearer to the camera wins.
    if (best < 0 || dist < bestDist - 0.5 || (dist <= bestDist + 0.5 && s.z() < bestDepth)) {
      best = static_cast<int>(i);
      bestDist = dist;
      bestDepth = s.z();
    }
  }
  return best;
}

Vec3 dragInViewPlane(const ViewProjection& vp, const Vec3& anchor, double fromX, double fromY, double toX, double toY) {
  const Vec3 n = viewDirection(vp);
  auto hit = [&](double x, double y) {
    const Ray r = pixelRay(vp, x, y);
    const double den = r.direction.dot(n);
    if (std::abs(den) < 1e-12) return anchor;
    return Vec3(r.origin + r.direction * ((anchor - r.origin).dot(n) / den));
  };
  return anchor + hit(toX, toY) - hit(fromX, fromY);
}

Vec3 dragAlongAxis(const ViewProjection& vp, const Vec3& anchor, int axis, double fromX, double fromY, double toX,
                   double toY) {
  const Vec3 a = Vec3::Unit(axis);
  const double s0 = nearestOnLine(anchor, a, pixelRay(vp, fromX, fromY));
  const double s1 = nearestOnLine(anchor, a, pixelRay(vp, toX, toY));
  return anchor + (s1 - s0) * a;
}

Vec3 sphereDrag(const ViewProjection& vp, const Vec3& centre, double radius, double x, double y, bool front) {
  const Ray r = pixelRay(vp, x, y);
  const Vec3 oc = r.origin - centre;
  const double b = oc.dot(r.direction), c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc >= 0) {
    const double t = front ? -b - std::sqrt(disc) : -b + std::sqrt(disc);
    return r.origin + t * r.direction;
  }
  const Vec3 p = r.origin - b * r.direction;  // the ray's point nearest the centre
  return centre + radius * (p - centre).normalized();
}

double lineParameter(const ViewProjection& vp, const Vec3& centre, const Vec3& direction, double x, double y) {
  return nearestOnLine(centre, direction, pixelRay(vp, x, y));
}

double snap(double value, double step) {
  const double v = std::round(value / step) * step;
  return v == 0 ? 0.0 : v;  // no −0
}

Vec3 snap(const Vec3& v, double step) { return {snap(v.x(), step), snap(v.y(), step), snap(v.z(), step)}; }

Vec3 dragGradient(const ViewProjection& vp, const Vec3& r, const Vec3& g0, double scale, double x, double y,
                  bool lengthOnly, bool snapped) {
  const double len0 = g0.norm();
  if (!(len0 > 0) || !(scale > 0)) return g0;  // a zero gradient has no arrow to swing
  const Vec3 dir = g0 / len0;
  if (lengthOnly) {
    double len = std::max(lineParameter(vp, r, dir, x, y) / scale, 1e-3);
    if (snapped) len = std::max(snap(len, kSnapStep), kSnapStep);
    return dir * len;
  }
  const bool front = g0.dot(viewDirection(vp)) <= 0;  // the tip faces the camera: stay on that side
  Vec3 g = (sphereDrag(vp, r, scale * len0, x, y, front) - r) / scale;
  if (snapped) g = snap(g, kSnapStep);
  return g;
}

double tableDragStep(int k, double lengthScale, bool fine) {
  const double base = isPosition(k) ? 0.01 * (lengthScale > 0 ? lengthScale : 1.0) : 0.01;
  return fine ? 0.1 * base : base;
}

std::array<bool, 3> freeComponents(const Model& m, int node, int q) {
  std::array<bool, 3> f{};
  for (int c = 0; c < 3; ++c) f[c] = m.freeIndex.at(coordinateIndex(node, q, c)) >= 0;
  return f;
}

Vec3 keepFixed(const std::array<bool, 3>& free, const Vec3& before, const Vec3& after) {
  Vec3 v = after;
  for (int c = 0; c < 3; ++c)
    if (!free[c]) v[c] = before[c];
  return v;
}

std::vector<Vec3> handlePositions(const VecX& e, int nodes, double scale) {
  std::vector<Vec3> h;
  h.reserve(kVectorsPerNode * nodes);
  for (int n = 0; n < nodes; ++n) {  // at index nodalColumn(n, q)
    const Vec3 r = e.segment<3>(positionIndex(n));
    h.push_back(r);
    for (int q = 1; q <= 3; ++q) h.push_back(r + scale * e.segment<3>(coordinateIndex(n, q)));
  }
  return h;
}

std::string nodeName(const Model& m, int node) {
  if (m.mesh.elementCount() == 1)
    for (int k = 0; k < 4; ++k)
      if (m.mesh.elements[0].nodes[k] == node)
        return std::string("node ") + kElementNodeNames[k] + " (" + std::to_string(node) + ")";
  return "node " + std::to_string(node);
}

std::string handleDescription(const Model& m, const VecX& e, HandleId h) {
  const auto& names = kNodalVectorNames;
  const Vec3 v = e.segment<3>(coordinateIndex(h.node, h.vector));
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s = (%.6g, %.6g, %.6g)", names[h.vector], v.x(), v.y(), v.z());
  std::string s = nodeName(m, h.node) + ", " + buf;
  if (h.vector > 0) {
    std::snprintf(buf, sizeof buf, ", |%s| = %.6g", names[h.vector], v.norm());
    s += buf;
  }
  const auto free = freeComponents(m, h.node, h.vector);
  const int nFree = free[0] + free[1] + free[2];
  if (nFree == 0) s += "; fixed by a constraint";
  else if (nFree < 3) {
    s += "; fixed:";
    for (int c = 0; c < 3; ++c)
      if (!free[c]) s += std::string(" ") + kComponentNames[c];
  }
  return s;
}

int playbackIndex(const std::vector<double>& times, double tStart, double speed, double elapsed) {
  if (times.empty()) return -1;
  if (!(speed > 0)) return static_cast<int>(times.size()) - 1;
  const double target = tStart + speed * elapsed;
  const auto it = std::upper_bound(times.begin(), times.end(), target + 1e-12 * std::max(1.0, std::abs(target)));
  return std::max(0, static_cast<int>(it - times.begin()) - 1);
}

}  // namespace ancf::ui
