// The pull's spring by the model (PullSpring.hpp): k = s f² ω_max² m_grab, c = 2 ζ sqrt(k m_grab).
#include "PullSpring.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ShapeFunctions.hpp"
#include "StableStep.hpp"

namespace ancf {

PullSpringRule::PullSpringRule(const Model& m, double omegaMax)
    : m_(m), omegaMax_(omegaMax), mass_(m.freeCount() > 0 ? std::make_shared<MassSolver>(m) : nullptr) {
  if (!(omegaMax > 0) || !std::isfinite(omegaMax))
    throw std::invalid_argument("PullSpringRule: the frequency bound must be finite and > 0");
}

PullSpringRule::PullSpringRule(const Model& m, const VecX& e)
    : PullSpringRule(m, std::sqrt(std::max(elementFrequencyBound(m, e), 1e-300))) {}

double PullSpringRule::grabbedMass(int element, double xi, double eta) const {
  checkPull(m_, {element, xi, eta, Vec3::Zero(), 0, 0});
  const Vec16 S = shapeFunctions(m_.mesh.elements[element].size, xi, eta, 0.0).S;
  double mobility = 0;  // Σ_c (S M⁻¹ Sᵀ)_cc [1/kg]
  if (mass_)
    for (int c = 0; c < 3; ++c) {
      VecX Q = VecX::Zero(m_.dofCount());
      for (int i = 0; i < 16; ++i) Q[m_.mesh.globalDof(element, columnCoordinate(i, c))] += S[i];
      VecX a = VecX::Zero(m_.dofCount());
      m_.setFree(a, mass_->solve(m_.freePart(Q)));
      mobility += Q.dot(a);  // Sᵀ picks the point's acceleration: (S a)_c = Qᵀ a
    }
  const Vec16& mi = m_.elements[element].massMoments;
  const double elementMass = mi[0] + mi[4] + mi[8] + mi[12];  // the position columns' S_i sum to 1
  return mobility > 1e-12 * 3 / elementMass ? 3 / mobility : elementMass;
}

PullSpring PullSpringRule::spring(int element, double xi, double eta, double strength, double dampingRatio) const {
  const double s = std::clamp(std::isfinite(strength) ? strength : 1.0, kMinStrength, kMaxStrength);
  PullSpring p;
  p.grabbedMass = grabbedMass(element, xi, eta);
  p.frequency = kFrequencyFraction * std::sqrt(s) * omegaMax_;
  p.stiffness = p.frequency * p.frequency * p.grabbedMass;
  p.damping = 2 * std::max(0.0, dampingRatio) * std::sqrt(p.stiffness * p.grabbedMass);
  return p;
}

}  // namespace ancf
