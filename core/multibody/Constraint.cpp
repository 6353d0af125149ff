// The algebra of the constraints of Constraint.hpp: value, Jacobian, second derivatives and time
// derivatives of Φ = Σ c_k(t) u_k · w_k − g(t), all exact.
#include "Constraint.hpp"

#include <cmath>

namespace ancf {

Vec3 LinearVector::linearPart(const SlotReader& x) const {
  Vec3 s = Vec3::Zero();
  for (const auto& [slot, c] : terms) s += c * x(slot);
  return s;
}

Vec3 LinearVector::at(const SlotReader& x) const { return constant + linearPart(x); }

double Coefficient::eval(double t, int d, const std::vector<TimeFunction>& drivers) const {
  if (driver < 0) return d == 0 ? scale : 0.0;
  const TimeFunction& f = drivers[static_cast<size_t>(driver)];
  const double th = f(t) - f(0), th1 = f.rateAt(t), th2 = f.accelerationAt(t);
  const double s = std::sin(th), c = std::cos(th);
  // d/dt sin θ = cos θ θ̇, d²/dt² sin θ = −sin θ θ̇² + cos θ θ̈ (and likewise for cos θ).
  if (sine) return scale * (d == 0 ? s : d == 1 ? c * th1 : -s * th1 * th1 + c * th2);
  return scale * (d == 0 ? c : d == 1 ? -s * th1 : -c * th1 * th1 - s * th2);
}

namespace {

double offset(const ScalarConstraint& k, double t, int d, const std::vector<TimeFunction>& drivers) {
  if (k.driver < 0) return 0.0;
  const TimeFunction& f = drivers[static_cast<size_t>(k.driver)];
  return k.offsetScale * (d == 0 ? f(t) - f(0) : f.eval(t, d));
}

}  // namespace

double ScalarConstraint::value(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers) const {
  double phi = -rhs - offset(*this, t, 0, drivers);
  for (const DotTerm& k : terms) phi += k.coef.eval(t, 0, drivers) * k.u.at(x).dot(k.w.at(x));
  return phi;
}

void ScalarConstraint::gradient(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers,
                                const std::function<void(int, const Vec3&)>& add) const {
  for (const DotTerm& k : terms) {
    const double c = k.coef.eval(t, 0, drivers);
    const Vec3 u = k.u.at(x), w = k.w.at(x);
    for (const auto& [slot, a] : k.u.terms) add(slot, c * a * w);
    for (const auto& [slot, a] : k.w.terms) add(slot, c * a * u);
  }
}

void ScalarConstraint::hessian(double t, const std::vector<TimeFunction>& drivers,
                               const std::function<void(int, int, double)>& add) const {
  for (const DotTerm& k : terms) {
    const double c = k.coef.eval(t, 0, drivers);
    for (const auto& [r, a] : k.u.terms)
      for (const auto& [s, b] : k.w.terms) {
        add(r, s, c * a * b);
        add(s, r, c * a * b);
      }
  }
}

double ScalarConstraint::timeRate(const SlotReader& x, double t, const std::vector<TimeFunction>& drivers) const {
  double r = -offset(*this, t, 1, drivers);
  for (const DotTerm& k : terms) r += k.coef.eval(t, 1, drivers) * k.u.at(x).dot(k.w.at(x));
  return r;
}

double ScalarConstraint::accelerationBias(const SlotReader& x, const SlotReader& v, double t,
                                          const std::vector<TimeFunction>& drivers) const {
  double b = -offset(*this, t, 2, drivers);
  for (const DotTerm& k : terms) {
    const Vec3 u = k.u.at(x), w = k.w.at(x), ud = k.u.linearPart(v), wd = k.w.linearPart(v);
    b += k.coef.eval(t, 0, drivers) * 2 * ud.dot(wd) + 2 * k.coef.eval(t, 1, drivers) * (ud.dot(w) + u.dot(wd)) +
         k.coef.eval(t, 2, drivers) * u.dot(w);
  }
  return b;
}

}  // namespace ancf
