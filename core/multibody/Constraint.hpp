// Holonomic constraints of the multibody layer as sums of scalar products of linear vector
// expressions, Φ(x, t) = Σ_k c_k(t) u_k(x) · w_k(x) − g(t), where each u, w is a constant plus
// a linear combination of 3-vectors of the system coordinates x (plate nodal vectors and the
// natural coordinates r, a1, a2, a3 of the rigid bodies, docs/multibody.md#method). Every joint,
// attachment and rigidity condition of the layer is of this form (García de Jalón & Bayo 1994,
// natural coordinates): so Φ is at most quadratic, and its Jacobian Φ_x, its second derivatives
// Φ_xx (constant blocks times c_k(t), multiples of I₃) and its time derivatives are exact.
#pragma once
#include <functional>
#include <utility>
#include <vector>

#include "TimeFunction.hpp"
#include "Types.hpp"

namespace ancf {

/// Where the 3-vectors of the system coordinates are: slot s is the x component of one of them
/// (the plate's global coordinate index for plate vectors, dofCount + body coordinate index
/// for bodies); get(s) returns the vector, from positions or velocities alike.
using SlotReader = std::function<Vec3(int slot)>;

/// u(x) = constant + Σ c_i x[slot_i].
struct LinearVector {
  std::vector<std::pair<int, double>> terms;  ///< (slot, coefficient)
  Vec3 constant = Vec3::Zero();
  Vec3 at(const SlotReader& x) const;
  /// The same combination without the constant (its rate: u̇ from the velocities).
  Vec3 linearPart(const SlotReader& x) const;
};

/// c(t) = scale (no driver), scale cos θ(t) or scale sin θ(t), with θ = f(t) − f(0) of a driver.
struct Coefficient {
  double scale = 1;
  int driver = -1;  ///< index into the drivers; −1: constant
  bool sine = false;
  /// The d-th time derivative (d = 0, 1, 2).
  double eval(double t, int d, const std::vector<TimeFunction>& drivers) const;
};

struct DotTerm {
  Coefficient coef;
  LinearVector u, w;
};

/// One scalar equation Φ = Σ c_k(t) u_k · w_k − rhs − g(t) = 0, g(t) = offsetScale (f(t) − f(0)).
struct ScalarConstraint {
  std::vector<DotTerm> terms;
  double rhs = 0;
  int driver = -1;  ///< g's driver; −1: g ≡ 0
  double offsetScale = 0;

  double value(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers) const;
  /// ∂Φ/∂x_slot for every slot the equation reads (slots may repeat: add them up).
  void gradient(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers,
                const std::function<void(int slot, const Vec3& g)>& add) const;
  /// ∂²Φ/∂x_r ∂x_s = coefficient · I₃ for every pair (r, s), both orders given (they may repeat).
  void hessian(double t, const std::vector<TimeFunction>& drivers,
               const std::function<void(int r, int s, double coefficient)>& add) const;
  /// ∂Φ/∂t at fixed x.
  double timeRate(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers) const;
  /// The acceleration-level term ẋᵀ Φ_xx ẋ + 2 Φ_xt ẋ + Φ_tt, so that Φ̈ = Φ_x ẍ + this.
  double accelerationBias(const SlotReader& x, const SlotReader& v, double t,
                          const std::vector<TimeFunction>& drivers) const;
};

}  // namespace ancf
