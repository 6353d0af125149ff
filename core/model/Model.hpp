// The constant model of a plate structure (mesh, material, quadrature, element reference
// data, constraints, loads, damping) kept apart from the mutable State (solve/State.hpp), so that a snapshot is
// one copy (the MuJoCo split). Constraints fix or prescribe individual nodal coordinates and
// are eliminated exactly: the equations are solved on the free coordinates only.
#pragma once
#include <string>
#include <vector>

#include "Element.hpp"
#include "Loads.hpp"
#include "Mesh.hpp"
#include "TimeFunction.hpp"

namespace ancf {

/// A coordinate whose value is its initial value plus f(t) (f ≡ 0 for a fixed coordinate).
struct PrescribedCoordinate {
  int dof = 0;
  TimeFunction offset;
};

/// Rayleigh damping: Q_d = α M ė + β K(e) ė.
struct Damping {
  double mass = 0;       ///< α [1/s]
  double stiffness = 0;  ///< β [s]
};

/// A material point of the mid-surface or volume to track: element + (ξ, η, ζ).
struct TrackedPoint {
  std::string name;
  int element = 0;
  double xi = 0, eta = 0, zeta = 0;
};

struct Model {
  Mesh mesh;
  Material material;
  QuadratureOrder quadrature;
  std::vector<ElementReference> elements;  ///< one per mesh element
  std::vector<Load> loads;
  Damping damping;
  std::vector<PrescribedCoordinate> prescribed;  ///< sorted by dof, unique
  VecX initialPositions;                         ///< e at t = 0 (may differ from the reference)
  VecX initialVelocities;                        ///< ė at t = 0

  // Derived by finalize():
  std::vector<int> freeDofs;   ///< global index of each free coordinate
  std::vector<int> freeIndex;  ///< global → free index, −1 where constrained
  std::vector<double> prescribedOffset0;

  int dofCount() const { return mesh.dofCount(); }
  int freeCount() const { return static_cast<int>(freeDofs.size()); }
  bool hasFollowerLoads() const;

  /// Build element reference data and the free/constrained partition. Throws SceneError
  /// or InvertedElementError (with the element index) for a bad reference mesh.
  void finalize();

  /// The free coordinates of a global vector, in free order.
  VecX freePart(const VecX& x) const;
  /// x[free i] = f[i] (set) or x[free i] += s f[i] (add).
  void setFree(VecX& x, const VecX& f) const;
  void addFree(VecX& x, const VecX& f, double s = 1.0) const;

  /// Overwrite the prescribed coordinates of (e, v, a) with their values at time t.
  void applyPrescribed(double t, VecX& e, VecX* v, VecX* a) const;
};

/// Mass-matrix product y = M x for global vectors (element by element, M̄ ⊗ I₃).
VecX massTimes(const Model& m, const VecX& x);

/// Kinetic energy ½ ėᵀ M ė [J].
double kineticEnergy(const Model& m, const VecX& v);

/// Position r, and r_x, r_y, r_z (columns of J) at a material point of element el.
Vec3 materialPosition(const Model& m, const VecX& e, int el, double xi, double eta, double zeta);

}  // namespace ancf
