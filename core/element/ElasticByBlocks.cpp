// Mikkola & Shabana 2000, Eq. 14–17 point by point: the elastic force in the continuum form
// Q_k = ∫ P : ∂F/∂e dV0 with P = F S (first Piola–Kirchhoff), and its tangent K = ∂Q_k/∂e,
// material plus geometric parts, in 3×3 blocks per pair of shape functions; the paper's K1..K6
// of Eq. 19 is the same derivative written with b_i matrices. The straightforward form, kept as
// the reference of the batched kernel (ElasticKernel.cpp) in tests and benchmarks. The law is
// St. Venant–Kirchhoff, S = λ tr(ε) I + 2 μ ε on the Green–Lagrange strain ε = ½(FᵀF − I)
// (SvkLaw, Material.hpp: its one home).
#include <cmath>
#include <stdexcept>

#include "Element.hpp"
#include "Errors.hpp"

namespace ancf {

void elasticTermsByBlocks(const ElementReference& ref, const Material& mat, const Mat3x16& E, double* U, Vec48* Q,
                          Mat48* K, int elementId, InversionCount* inversions) {
  if (!mat.isotropic()) throw std::logic_error("elasticTermsByBlocks is the \"svk\" reference only");
  if (ref.formulation != ElementFormulation::Paper)
    throw std::logic_error("elasticTermsByBlocks is the \"paper\" formulation only");
  const SvkLaw law(mat);
  const double lam = law.lambda, mu = law.mu;  // the material tangent C = λ I ⊗ I + 2 μ 𝕀
  const PointBasis& basis = *ref.basis;
  double energy = 0;
  Mat3x16 Qm = Mat3x16::Zero();
  if (K) K->setZero();
  for (int p = 0; p < basis.n; ++p) {
    const Mat16x3 G = basis.gradientAt(p);
    const Vec3& at = basis.at[p];
    const Mat3 F = E * G;
    const double detF = F.determinant();
    if (!std::isfinite(detF))
      throw NumericalError(NumericalError::Kind::NotFinite,
                           "the deformation gradient of element " + std::to_string(elementId) +
                               " is NaN or Inf: the coordinates are beyond what double precision can evaluate");
    if (!(detF > 0)) {
      if (!inversions) throw InvertedElementError(elementId, at.x(), at.y(), at.z(), detF);
      inversions->add(elementId, at.x(), at.y(), at.z(), detF);
    }
    const Mat3 eps = greenStrain(F);
    const Mat3 S = mat.secondPiolaKirchhoff(eps);
    const double w = basis.weight(p);
    if (U) energy += law.energy(SymmetricTensor::of(eps), w);
    if (Q) Qm.noalias() += w * (F * S) * G.transpose();
    if (K) {
      // With g_k = row k of G and h_k = F g_k, the 3×3 block (k, l) of the tangent is
      //   λ h_k h_lᵀ + μ h_l h_kᵀ + μ (g_k·g_l) F Fᵀ   (material part, isotropic SVK)
      //   + (g_kᵀ S g_l) I                           (geometric part).
      const Mat3x16 H = F * G.transpose();
      const Mat16 GG = G * G.transpose();
      const Mat16 GSG = G * S * G.transpose();
      const Mat3 FFt = mu * F * F.transpose();
      const Mat3x16 Hl = (w * lam) * H, Hm = (w * mu) * H;
      for (int l = 0; l < 16; ++l)
        for (int k = 0; k <= l; ++k) {
          Mat3 blk = Hl.col(k) * H.col(l).transpose() + Hm.col(l) * H.col(k).transpose() + (w * GG(k, l)) * FFt;
          blk.diagonal().array() += w * GSG(k, l);
          K->block<3, 3>(3 * k, 3 * l) += blk;
        }
    }
  }
  if (U) *U = energy;
  if (Q) *Q = asVector(Qm);
  if (K) {
    for (int l = 0; l < 16; ++l)
      for (int k = 0; k < l; ++k) K->block<3, 3>(3 * l, 3 * k) = K->block<3, 3>(3 * k, 3 * l).transpose();
  }
}

}  // namespace ancf
