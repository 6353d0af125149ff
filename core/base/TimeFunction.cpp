#include "TimeFunction.hpp"

#include <cmath>

namespace ancf {

double TimeFunction::eval(double t, int d) const {
  switch (kind) {
    case Kind::Constant: return d == 0 ? value : 0.0;
    case Kind::Linear: return d == 0 ? value + rate * t : (d == 1 ? rate : 0.0);
    case Kind::Ramp: {
      if (t <= 0) return 0.0;
      if (t >= duration) return d == 0 ? to : 0.0;
      const double s = t / duration;
      if (d == 0) return to * s * s * (3 - 2 * s);
      if (d == 1) return to * 6 * s * (1 - s) / duration;
      return to * (6 - 12 * s) / (duration * duration);
    }
    case Kind::Sine: {
      const double w = 2 * M_PI * frequency, arg = w * t + phase;
      if (d == 0) return amplitude * std::sin(arg);
      if (d == 1) return amplitude * w * std::cos(arg);
      return -amplitude * w * w * std::sin(arg);
    }
    case Kind::Spinup: {
      if (t <= 0) return 0.0;
      if (t >= duration) return d == 0 ? rate * (t - 0.5 * duration) : (d == 1 ? rate : 0.0);
      // Kane, Ryan & Banerjee (1987), Eq. 52: the rate (Ω/T)(t − T/(2π) sin(2π t/T)) rises
      // smoothly from 0 to Ω = rate, its acceleration (Ω/T)(1 − cos(2π t/T)) from 0 back to 0.
      const double w = 2 * M_PI / duration, c = rate / duration;
      if (d == 0) return c * (0.5 * t * t + (std::cos(w * t) - 1) / (w * w));
      if (d == 1) return c * (t - std::sin(w * t) / w);
      return c * (1 - std::cos(w * t));
    }
  }
  return 0.0;
}

}  // namespace ancf
