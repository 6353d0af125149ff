// Numbers in messages: significant digits, not fixed decimals (std::to_string prints
// −1e-8 as "-0.000000").
#pragma once
#include <sstream>
#include <string>

namespace ancf {

/// v with at most `digits` significant digits, in the shorter of fixed and scientific form
/// (−1e-8 → "-1e-08", 0.000123 → "0.000123", 1.5 → "1.5").
inline std::string formatNumber(double v, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace ancf
