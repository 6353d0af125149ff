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
  }
  return 0.0;
}

}  // namespace ancf
