// Scalar functions of time f(t) with exact first and second derivatives, for prescribed
// coordinates (offset from the initial value) and load multipliers.
#pragma once
#include "EnumNames.hpp"
#include <string>

namespace ancf {

struct TimeFunction {
  enum class Kind { Constant, Linear, Ramp, Sine };
  Kind kind = Kind::Constant;
  double value = 0;      ///< Constant: f = value; Linear: f = value + rate t
  double rate = 0;       ///< Linear slope [unit/s]
  double to = 1;         ///< Ramp: f rises smoothly (3s² − 2s³) from 0 to `to` over `duration`
  double duration = 1;   ///< Ramp duration [s]
  double amplitude = 0;  ///< Sine: f = amplitude sin(2π frequency t + phase)
  double frequency = 0;  ///< [Hz]
  double phase = 0;      ///< [rad]

  static TimeFunction constant(double c) {
    TimeFunction f;
    f.value = c;
    return f;
  }
  double operator()(double t) const { return eval(t, 0); }
  double rateAt(double t) const { return eval(t, 1); }
  double accelerationAt(double t) const { return eval(t, 2); }
  /// The d-th time derivative (d = 0, 1, 2).
  double eval(double t, int d) const;
};

/// The kind of a time function: constraints[].motion.kind, loads[].scale.kind.
inline constexpr std::array<EnumName<TimeFunction::Kind>, 4> kTimeFunctionKinds{
    {{TimeFunction::Kind::Constant, "constant"},
     {TimeFunction::Kind::Linear, "linear"},
     {TimeFunction::Kind::Ramp, "ramp"},
     {TimeFunction::Kind::Sine, "sine"}}};

}  // namespace ancf
