// Typed errors with a clear sentence. Numerical trouble carries where and when it happened.
// Numbers in messages: formatNumber (significant digits), never std::to_string for a double.
#pragma once
#include <stdexcept>
#include <string>

#include "EnumNames.hpp"
#include "Format.hpp"

namespace ancf {

/// A scene or request that cannot be used as given (bad key, wrong type, out of range).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A reference mesh that cannot be computed with in double precision (nodes so far from the
/// origin that their spacing is lost to rounding). Reported under the scene path "mesh".
class ReferenceMeshError : public SceneError {
 public:
  using SceneError::SceneError;
};

/// Numerical trouble in an analysis: NaN/Inf, a diverging Newton iteration, an inverted
/// element, energy growing past its bound. The message is a full sentence.
class NumericalError : public std::runtime_error {
 public:
  enum class Kind { NotFinite, InvertedElement, NewtonDiverged, EnergyGrowth, Unstable };
  NumericalError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }
  static const char* kindName(Kind k);

 private:
  Kind kind_;
};

/// The names of NumericalError::Kind in summary.json and messages.
inline constexpr std::array<EnumName<NumericalError::Kind>, 5> kNumericalErrorKinds{{
    {NumericalError::Kind::NotFinite, "not_finite"},
    {NumericalError::Kind::InvertedElement, "inverted_element"},
    {NumericalError::Kind::NewtonDiverged, "newton_diverged"},
    {NumericalError::Kind::EnergyGrowth, "energy_growth"},
    {NumericalError::Kind::Unstable, "unstable_step"},
}};

inline const char* NumericalError::kindName(Kind k) { return nameOf(kNumericalErrorKinds, k); }

/// det F ≤ 0 at a quadrature point of an element.
class InvertedElementError : public NumericalError {
 public:
  InvertedElementError(int el, double x, double y, double z, double det)
      : NumericalError(Kind::InvertedElement, message(el, x, y, z, det)), element(el), xi(x), eta(y), zeta(z), detF(det) {}
  int element;
  double xi, eta, zeta, detF;

 private:
  static std::string message(int el, double xi, double eta, double zeta, double detF) {
    return "element " + std::to_string(el) + " is inverted: det F = " + formatNumber(detF) + " at (xi, eta, zeta) = (" +
           formatNumber(xi) + ", " + formatNumber(eta) + ", " + formatNumber(zeta) + ")";
  }
};

}  // namespace ancf
