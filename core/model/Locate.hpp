// Material points of the reference mid-surface found by position: the (element, ξ, η) with
// r0(ξ, η, ζ = 0) = X (Mikkola & Shabana 2000, Eq. 5 at ζ = 0), by Gauss–Newton in each element
// near X. Lets a scene place tracked points by where they are, so that they stay at the same
// place when the mesh changes.
#pragma once
#include <optional>

#include "Mesh.hpp"

namespace ancf {

struct MaterialPoint {
  int element = -1;
  double xi = 0, eta = 0;
};

/// The first element (lowest index) whose reference mid-surface passes within tolerance [m]
/// of X, and the point of it nearest X; none where no element does.
std::optional<MaterialPoint> locateOnMidSurface(const Mesh& mesh, const Vec3& X, double tolerance);

/// The same for a position a scene gives (`output.points[].at`, `loads[].at`): within 1e-6 of
/// the mesh's length scale, as read and as written back.
inline std::optional<MaterialPoint> locateScenePosition(const Mesh& mesh, const Vec3& X) {
  return locateOnMidSurface(mesh, X, 1e-6 * mesh.lengthScale());
}

}  // namespace ancf
