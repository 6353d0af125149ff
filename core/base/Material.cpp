// The material laws of Material.hpp (hyperelastic in the Green–Lagrange strain ε = ½(FᵀF − I)):
// "svk", S = λ tr(ε) I + 2 μ ε (SvkLaw, Material.hpp), and the Voigt stiffness of
// "svk-decoupled-thickness" built in the mid-surface frame (t₁, t₂, n) and rotated into the
// reference frame.
#include "Material.hpp"

#include <cmath>

namespace ancf {

const char* Material::lawName(MaterialLaw law) { return nameOf(kMaterialLaws, law); }

Vec6 voigtStrain(const Mat3& e) {
  Vec6 v;
  v << e(0, 0), e(1, 1), e(2, 2), 2 * e(0, 1), 2 * e(0, 2), 2 * e(1, 2);
  return v;
}

Mat3 stressTensor(const Vec6& s) {
  Mat3 S;
  S << s(0), s(3), s(4), s(3), s(1), s(5), s(4), s(5), s(2);
  return S;
}

Mat6 Material::voigtStiffness(const Vec3& normal) const {
  Mat6 C = Mat6::Zero();
  const double lam = lambda(), m = mu();
  if (law == MaterialLaw::Svk) {
    C.topLeftCorner<3, 3>().setConstant(lam);
    C.topLeftCorner<3, 3>().diagonal().array() += 2 * m;
    C.bottomRightCorner<3, 3>().diagonal().setConstant(m);
    return C;
  }
  // In the local frame (t₁, t₂, n): plane stress in-plane, E on the normal, μ on the shears.
  Mat6 L = Mat6::Zero();
  const double Ebar = E / (1 - nu * nu);
  L(0, 0) = L(1, 1) = Ebar;
  L(0, 1) = L(1, 0) = Ebar * nu;
  L(2, 2) = E;
  L(3, 3) = L(4, 4) = L(5, 5) = m;  // 12, 1n, 2n
  // The frame: n, and any t₁ ⟂ n (the law is isotropic about n).
  const Vec3 n = normal.normalized();
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (helper - helper.dot(n) * n).normalized();
  const Vec3 t2 = n.cross(t1);
  Mat3 R;  // rows: the local axes in the reference frame; ε_local = R ε Rᵀ
  R.row(0) = t1.transpose();
  R.row(1) = t2.transpose();
  R.row(2) = n.transpose();
  // T maps reference Voigt strains to local ones, column by column; C = Tᵀ L T.
  Mat6 T;
  for (int j = 0; j < 6; ++j) {
    Vec6 u = Vec6::Zero();
    u(j) = 1;
    Mat3 e;  // the tensor whose Voigt vector is u (engineering shears halved)
    e << u(0), 0.5 * u(3), 0.5 * u(4), 0.5 * u(3), u(1), 0.5 * u(5), 0.5 * u(4), 0.5 * u(5), u(2);
    T.col(j) = voigtStrain(R * e * R.transpose());
  }
  C = T.transpose() * L * T;
  return 0.5 * (C + C.transpose());
}

Mat3 Material::secondPiolaKirchhoff(const Mat3& eps) const {
  // Every component from its own ε_cd (ε may be symmetric only to rounding).
  const SvkLaw svk(*this);
  const double tr = eps.trace();
  Mat3 S;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) S(c, d) = c == d ? svk.normalStress(tr, eps(c, c)) : svk.shearStress(eps(c, d));
  return S;
}

Mat3 Material::secondPiolaKirchhoff(const Mat3& eps, const Vec3& normal) const {
  if (law == MaterialLaw::Svk) return secondPiolaKirchhoff(eps);
  return stressTensor(voigtStiffness(normal) * voigtStrain(eps));
}

}  // namespace ancf
