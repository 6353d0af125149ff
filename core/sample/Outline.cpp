#include "Outline.hpp"

#include <algorithm>
#include <map>

#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

/// Corners A, B, C, D, A in (ξ, η): edge c runs from corner c to corner c + 1 (AB, BC, CD, DA).
constexpr double kCorners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};

void edgePoint(int c, double u, double& xi, double& eta) {
  xi = kCorners[c][0] + u * (kCorners[c + 1][0] - kCorners[c][0]);
  eta = kCorners[c][1] + u * (kCorners[c + 1][1] - kCorners[c][1]);
}

int push(std::vector<double>& points, const Vec3& r) {
  points.insert(points.end(), {r.x(), r.y(), r.z()});
  return static_cast<int>(points.size() / 3 - 1);
}

}  // namespace

Vec3 layerPoint(const ElementSize& size, const Mat3x16& E, double xi, double eta, double zeta, double faceScale) {
  const Vec3 mid = position(shapeFunctions(size, xi, eta, 0), E);
  if (faceScale <= 0) return mid;
  return mid + faceScale * (position(shapeFunctions(size, xi, eta, zeta), E) - mid);
}

SampledLines sampleElementEdges(const Model& m, const VecX& e, int samples, double zeta, double faceScale) {
  SampledLines out;
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const Mat3x16 E = m.mesh.gather(el, e);
    const ElementSize& size = m.mesh.elements[el].size;
    std::vector<int> line;
    line.reserve(4 * (samples - 1) + 1);
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < samples - 1 + (c == 3 ? 1 : 0); ++k) {
        double xi, eta;
        edgePoint(c, double(k) / (samples - 1), xi, eta);
        line.push_back(push(out.points, layerPoint(size, E, xi, eta, zeta, faceScale)));
      }
    out.lines.push_back(std::move(line));
  }
  return out;
}

SampledQuads sampleSideWalls(const Model& m, const VecX& e, int samples, double faceScale) {
  // Boundary edges: node pairs used by one element only.
  std::map<std::pair<int, int>, int> uses;
  for (const MeshElement& el : m.mesh.elements)
    for (int c = 0; c < 4; ++c) {
      const int a = el.nodes[c], b = el.nodes[nextNode(c)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  SampledQuads out;
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const MeshElement& me = m.mesh.elements[el];
    const Mat3x16 E = m.mesh.gather(el, e);
    for (int c = 0; c < 4; ++c) {
      const int a = me.nodes[c], b = me.nodes[nextNode(c)];
      if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      int prevTop = -1, prevBottom = -1;
      for (int k = 0; k < samples; ++k) {
        double xi, eta;
        edgePoint(c, double(k) / (samples - 1), xi, eta);
        const int top = push(out.points, layerPoint(me.size, E, xi, eta, 0.5, faceScale));
        const int bottom = push(out.points, layerPoint(me.size, E, xi, eta, -0.5, faceScale));
        if (k > 0) out.quads.insert(out.quads.end(), {prevBottom, bottom, top, prevTop});
        prevTop = top;
        prevBottom = bottom;
      }
    }
  }
  return out;
}

}  // namespace ancf
