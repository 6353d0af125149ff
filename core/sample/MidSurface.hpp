// Mid-surface and material-point quantities of the deformed plate (Mikkola & Shabana 2000,
// Sec. 5): r, r_x, r_y, r_z; the first fundamental form E = r_x·r_x, F = r_x·r_y,
// G = r_y·r_y at ζ = 0 (Eq. 9–10); the norms and dot products of the gradients (Figs. 3–4);
// Green strain (the element's formulation's: docs/element.md#formulations), second Piola–Kirchhoff
// and von Mises stress at any ζ. Sampled on an n × n grid per element into plain arrays, shared
// element edges welded into one surface, so that render/ can draw them without knowing the element.
#pragma once
#include <string>
#include <vector>

#include "Errors.hpp"
#include "Model.hpp"

namespace ancf {

struct FundamentalForm {
  Vec3 r, rx, ry, rz;  ///< position [m] and gradients at (ξ, η, ζ = 0)
  double E, F, G;      ///< first fundamental form coefficients (dimensionless)
};

/// Eq. 9–10 at (ξ, η) of an element with nodal vectors Enodal.
FundamentalForm fundamentalForm(const ElementSize& size, const Mat3x16& Enodal, double xi, double eta);

/// At a material point, the strain of the element's formulation (docs/element.md#formulations):
/// "paper" ε = ½(FᵀF − I); "ans" the same with the tied transverse shear and thickness strains
/// (assumedGreenStrain, AssumedStrain.hpp); "ans-eas" those plus the condensed enhanced strains:
/// the strain whose energy the force differentiates.
struct MaterialPointStress {
  Mat3 F;            ///< deformation gradient J J0⁻¹ (compatible, of the displacement field)
  Mat3 greenStrain;  ///< ε of the formulation (½(FᵀF − I) for "paper"), reference frame
  Mat3 pk2;          ///< second Piola–Kirchhoff stress S(ε) [Pa]
  double vonMises;   ///< von Mises of the Cauchy stress σ = F S Fᵀ / det F [Pa]; kUndefinedStress where det F ≤ 0
};

/// The von Mises value written where the Cauchy stress is undefined (det F ≤ 0): −1, which no
/// von Mises stress can be, so that files hold only finite numbers.
constexpr double kUndefinedStress = -1.0;

/// Strain and stress at (ξ, η, ζ) of element el.
MaterialPointStress stressAt(const Model& m, const VecX& e, int el, double xi, double eta, double zeta);
/// The same for one element of reference ref and law mat at nodal coordinates En.
MaterialPointStress stressAt(const ElementReference& ref, const Material& mat, const Mat3x16& En, double xi, double eta,
                             double zeta);

/// Mid-surface sampled as one welded triangle mesh.
struct SampledSurface {
  std::vector<double> points;               ///< 3 per point, deformed mid-surface positions [m]
  std::vector<int> triangles;               ///< 3 point indices per triangle
  std::vector<std::string> fieldNames;      ///< E, F, G, norm_rx, …, von_mises, displacement
  std::vector<std::vector<double>> fields;  ///< one value per point for each field
  std::vector<int> sourceElement;           ///< per point: an element it was sampled in
  std::vector<double> sourceXi, sourceEta;  ///< and where in that element
  int pointCount() const { return static_cast<int>(points.size() / 3); }
  const std::vector<double>& field(const std::string& name) const;
};

/// Throws NumericalError(NotFinite) naming the field and the point where a sampled surface holds
/// a NaN or Inf (coordinates near the limits of double): nothing non-finite is written.
void requireFinite(const SampledSurface& s);

/// Names of the sampled fields, in order.
const std::vector<std::string>& surfaceFieldNames();

/// Sample every element on an n × n grid (n ≥ 2); stress and strain fields at ζ.
/// Points on shared edges are welded (fields averaged there). With faceScale > 0 the points lie
/// on the layer ζ instead of the mid-surface, its offset from the mid-surface multiplied by
/// faceScale (1: the true top or bottom face at ζ = ±½; more: an exaggerated thickness), and
/// displacement is that layer's.
SampledSurface sampleMidSurface(const Model& m, const VecX& e, int n, double zeta = 0.0, double faceScale = 0.0);

}  // namespace ancf
