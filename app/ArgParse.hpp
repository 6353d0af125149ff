// Strict parsing of command-line values: the whole text must be the number (no "abc" read as 0,
// no "64x64junk" read as 64x64), finite, and of the expected count.
#pragma once
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace ancf::cli {

/// A finite double that is the whole of s. A subnormal number (4.9e-324) is a number: strtod's
/// ERANGE counts only where the value overflows, not where it underflows (issue 23, item 17).
inline bool parseNumber(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0' && !(errno == ERANGE && std::abs(v) > 1) && std::isfinite(v);
}

/// An int in [lo, hi] that is the whole of s.
inline bool parseInt(const std::string& s, long lo, long hi, int& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(s.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || x < lo || x > hi) return false;
  v = static_cast<int>(x);
  return true;
}

/// Exactly n finite numbers separated by sep ("0.1,2" with sep ',').
inline bool parseNumbers(const std::string& s, char sep, size_t n, std::vector<double>& out) {
  out.clear();
  size_t start = 0;
  for (;;) {
    const size_t p = s.find(sep, start);
    double v;
    if (!parseNumber(s.substr(start, p == std::string::npos ? std::string::npos : p - start), v)) return false;
    out.push_back(v);
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out.size() == n;
}

}  // namespace ancf::cli
