// The constant model of a plate structure (mesh, material, quadrature, element reference
// data, constraints, loads, damping) kept apart from the mutable State (solve/State.hpp), so
// that a snapshot is one copy (the MuJoCo split of mjModel and mjData). A ModelSpec is what a
// scene says; Model::compile() derives the rest once, and every field of a Model is const:
// an edit (the GUI's, say) changes a spec and compiles it again, so derived data can never go
// stale. Constraints fix or prescribe individual nodal coordinates and are eliminated exactly:
// the equations are solved on the free coordinates only.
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

/// What a scene says about the structure, before anything is derived from it.
struct ModelSpec {
  Mesh mesh;
  Material material;
  QuadratureOrder quadrature;
  std::vector<Load> loads;
  Damping damping;
  std::vector<PrescribedCoordinate> prescribed;  ///< any order; compile() sorts them
  VecX initialPositions;                         ///< e at t = 0; empty: the reference
  VecX initialVelocities;                        ///< ė at t = 0; empty: zero
  /// element.formulation
  ElementFormulation formulation = ElementFormulation::Paper;
};

class Model {
 public:
  /// Check the spec and derive element reference data and the free/constrained partition.
  /// Throws SceneError, or InvertedElementError (with the element index) for a bad reference
  /// mesh.
  static Model compile(ModelSpec spec);
  /// A copy of what the model was compiled from: change it and compile() again.
  ModelSpec spec() const;

  const Mesh mesh;
  const Material material;
  const QuadratureOrder quadrature;
  const std::vector<Load> loads;
  const Damping damping;
  const std::vector<PrescribedCoordinate> prescribed;  ///< sorted by dof, unique
  const VecX initialPositions;                         ///< e at t = 0 (may differ from the reference)
  const VecX initialVelocities;                        ///< ė at t = 0
  const ElementFormulation formulation;                ///< how every element forms its strains
  // Derived by compile():
  const std::vector<ElementReference> elements;  ///< one per mesh element
  const std::vector<int> freeDofs;               ///< global index of each free coordinate
  const std::vector<int> freeIndex;              ///< global → free index, −1 where constrained
  const std::vector<double> prescribedOffset0;   ///< f(0) of each prescribed coordinate

  int dofCount() const { return mesh.dofCount(); }
  int freeCount() const { return static_cast<int>(freeDofs.size()); }
  /// Loads whose force depends on e and so carry a load stiffness ∂Q_e/∂e: follower pressure
  /// (unsymmetric) and moments (symmetric, but solved with the general LU all the same).
  bool hasFollowerLoads() const;
  /// E t L: the elastic force of a unit strain over a cross-section of the plate [N] (largest
  /// thickness and element side). Relative residuals are measured against at least 1e-12 of it,
  /// so that a model with no load (all forces at roundoff) counts as in equilibrium.
  double elasticForceScale() const;
  /// E V: twice the strain energy of a unit strain in the whole plate [J]; energy errors are
  /// measured against at least 1e-24 of it (the energy of a strain of about 1e-12).
  double elasticEnergyScale() const;

  /// The free coordinates of a global vector, in free order.
  VecX freePart(const VecX& x) const;
  /// x[free i] = f[i] (set) or x[free i] += s f[i] (add).
  void setFree(VecX& x, const VecX& f) const;
  void addFree(VecX& x, const VecX& f, double s = 1.0) const;

  /// Overwrite the prescribed coordinates of (e, v, a) with their values at time t.
  void applyPrescribed(double t, VecX& e, VecX* v, VecX* a) const;

 private:
  struct Derived {
    std::vector<ElementReference> elements;
    std::vector<int> freeDofs, freeIndex;
    std::vector<double> prescribedOffset0;
  };
  Model(ModelSpec&& spec, Derived&& derived);
};

/// Mass-matrix product y = M x for global vectors (element by element, M̄ ⊗ I₃).
VecX massTimes(const Model& m, const VecX& x);
/// The same into y (resized; its storage reused from call to call: no allocation per step).
void massTimes(const Model& m, const VecX& x, VecX& y);

/// Kinetic energy ½ ėᵀ M ė [J].
double kineticEnergy(const Model& m, const VecX& v);

/// Position r, and r_x, r_y, r_z (columns of J) at a material point of element el.
Vec3 materialPosition(const Model& m, const VecX& e, int el, double xi, double eta, double zeta);

}  // namespace ancf
