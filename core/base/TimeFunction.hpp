// Scalar functions of time f(t) with exact first and second derivatives, for prescribed
// coordinates (offset from the initial value), load multipliers and joint drivers; `spinup` is
// the spin-up manoeuvre of Kane, Ryan & Banerjee (1987): the angle whose rate rises smoothly
// from 0 to `rate` over `duration`.
#pragma once
#include "EnumNames.hpp"
#include <string>

namespace ancf {

struct TimeFunction {
  enum class Kind { Constant, Linear, Ramp, Sine, Spinup };
  Kind kind = Kind::Constant;
  double value = 0;  ///< Constant: f = value; Linear: f = value + rate t
  double rate = 0;   ///< Linear slope [unit/s]; Spinup: the final rate
  double to = 1;     ///< Ramp: f rises smoothly (3s² − 2s³) from 0 to `to` over `duration`
  /// Ramp, Spinup duration T [s]; Spinup: f = (rate/T) (t²/2 + (T/(2π))² (cos(2π t/T) − 1))
  /// for t < T, rate (t − T/2) after: ḟ = (rate/T)(t − T/(2π) sin(2π t/T)), then rate
  double duration = 1;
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
inline constexpr std::array<EnumName<TimeFunction::Kind>, 5> kTimeFunctionKinds{
    {{TimeFunction::Kind::Constant, "constant"},
     {TimeFunction::Kind::Linear, "linear"},
     {TimeFunction::Kind::Ramp, "ramp"},
     {TimeFunction::Kind::Sine, "sine"},
     {TimeFunction::Kind::Spinup, "spinup"}}};

}  // namespace ancf
