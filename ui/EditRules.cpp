// The edit rules of the window (see EditRules.hpp).
#include "EditRules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "Manipulation.hpp"

namespace ancf::ui {

namespace fs = std::filesystem;

const char* const kRunShownRefusal =
    "a run is shown (running, paused or finished): Reset run to edit the initial shape";

bool coordinateFixed(const Model& m, int node, int k) { return !freeComponents(m, node, vectorOf(k))[componentOf(k)]; }

namespace {

/// The size against which a position is judged [m]: the largest element side, or the farthest
/// reference coordinate where the plate sits far from the origin.
double modelSize(const Model& m) {
  double size = m.mesh.lengthScale();
  const VecX ref = m.mesh.referenceVector();
  for (int n = 0; n < m.mesh.nodeCount(); ++n)
    for (int c = 0; c < 3; ++c) size = std::max(size, std::abs(ref[positionIndex(n) + c]));
  return size > 0 && std::isfinite(size) ? size : 1.0;
}

}  // namespace

std::optional<std::string> coordinateRefusal(const Model& m, int node, int k, double v) {
  const std::string what = nodeName(m, node) + " " + coordinateName(vectorOf(k), componentOf(k));
  if (coordinateFixed(m, node, k))
    return what + " is fixed by a constraint (a grey square in the view): it cannot be edited";
  char buf[200];
  if (!std::isfinite(v)) {
    std::snprintf(buf, sizeof buf, "%g is not a finite number", v);
    return what + ": " + buf;
  }
  const bool position = isPosition(k);
  const double limit = kMaxCoordinateFactor * (position ? modelSize(m) : 1.0);
  if (std::abs(v) > limit) {
    std::snprintf(buf, sizeof buf, "%g is beyond %g %s (1e6 × %s)", v, limit, position ? "m" : "(dimensionless)",
                  position ? "the model's size" : "a unit gradient");
    return what + ": " + buf;
  }
  return std::nullopt;
}

bool inShippedFolder(const std::string& path, const std::string& scenesDir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path dir = fs::weakly_canonical(fs::absolute(scenesDir, ec), ec);
  if (dir.empty()) return false;
  auto pi = p.begin();
  for (auto di = dir.begin(); di != dir.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

std::optional<std::string> openRefusal(const std::string& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);  // follows symlinks, opens nothing
  if (!fs::exists(s)) return path + ": no such file";
  if (fs::is_directory(s)) return path + ": is a folder, not a scene file";
  if (!fs::is_regular_file(s))
    return path + ": not a regular file (a FIFO, a device or a socket), which could be read without end: not opened";
  return std::nullopt;
}

}  // namespace ancf::ui
