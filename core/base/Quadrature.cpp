// Gauss–Legendre nodes by Newton iteration on P_n (Golub–Welsch would do too); mapped to [0, 1].
#include "Quadrature.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace ancf {
namespace {

GaussRule makeRule(int n) {
  GaussRule r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) {
        p1 = x;
        p0 = 1.0;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n * (x * p1 - p0) / (x * x - 1.0);
    double w = 2.0 / ((1.0 - x * x) * dp * dp);
    r.x[n - 1 - i] = 0.5 * (x + 1.0);
    r.w[n - 1 - i] = 0.5 * w;
  }
  return r;
}

}  // namespace

const GaussRule& gaussRule01(int n) {
  if (n < 1 || n > 10)
    throw std::invalid_argument("Gauss rule with " + std::to_string(n) + " points requested; 1 to 10 are available");
  static GaussRule rules[11];
  static std::once_flag flags[11];
  std::call_once(flags[n], [n] { rules[n] = makeRule(n); });
  return rules[n];
}

}  // namespace ancf
