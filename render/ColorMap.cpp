// Color maps and scalar-bar labels (see ColorMap.hpp).
#include "ColorMap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ancf::render {

namespace {

struct Knot {
  int index;  ///< of the 256-entry table: s = index / 255
  std::array<double, 3> rgb;
};

/// Viridis: every 8th entry (and the last) of matplotlib's 256-entry table (CC0, BIDS/colormap);
/// linear interpolation between them is within 0.007 of the full table.
const Knot kViridis[] = {
    {0, {0.267004, 0.004874, 0.329415}},   {8, {0.277018, 0.050344, 0.375715}},   {16, {0.282327, 0.094955, 0.417331}},
    {24, {0.282884, 0.135920, 0.453427}},  {32, {0.278826, 0.175490, 0.483397}},  {40, {0.270595, 0.214069, 0.507052}},
    {48, {0.258965, 0.251537, 0.524736}},  {56, {0.244972, 0.287675, 0.537260}},  {64, {0.229739, 0.322361, 0.545706}},
    {72, {0.214298, 0.355619, 0.551184}},  {80, {0.199430, 0.387607, 0.554642}},  {88, {0.185556, 0.418570, 0.556753}},
    {96, {0.172719, 0.448791, 0.557885}},  {104, {0.160665, 0.478540, 0.558115}}, {112, {0.149039, 0.508051, 0.557250}},
    {120, {0.137770, 0.537492, 0.554906}}, {128, {0.127568, 0.566949, 0.550556}}, {136, {0.120565, 0.596422, 0.543611}},
    {144, {0.120638, 0.625828, 0.533488}}, {152, {0.132268, 0.655014, 0.519661}}, {160, {0.157851, 0.683765, 0.501686}},
    {168, {0.196571, 0.711827, 0.479221}}, {176, {0.246070, 0.738910, 0.452024}}, {184, {0.304148, 0.764704, 0.419943}},
    {192, {0.369214, 0.788888, 0.382914}}, {200, {0.440137, 0.811138, 0.340967}}, {208, {0.515992, 0.831158, 0.294279}},
    {216, {0.595839, 0.848717, 0.243329}}, {224, {0.678489, 0.863742, 0.189503}}, {232, {0.762373, 0.876424, 0.137064}},
    {240, {0.845561, 0.887322, 0.099702}}, {248, {0.926106, 0.897330, 0.104071}}, {255, {0.993248, 0.906157, 0.143936}},
};

/// Moreland's cool-to-warm map, interpolated in his Msh color space (Moreland 2009, Sec. 4)
/// between the end points below; the middle is a neutral grey (0.865 in each channel).
std::array<double, 3> coolWarm(double s);

double clamp01(double s) { return std::isfinite(s) ? std::clamp(s, 0.0, 1.0) : 0.0; }

}  // namespace

const std::vector<std::string>& colorMapNames() {
  static const std::vector<std::string> names = {"viridis", "cool-warm", "rainbow", "gray"};
  return names;
}

void checkColorMap(const std::string& name) {
  const auto& n = colorMapNames();
  if (name == "auto" || std::find(n.begin(), n.end(), name) != n.end()) return;
  std::string list = "auto";
  for (const auto& m : n) list += ", " + m;
  throw std::invalid_argument("unknown color map \"" + name + "\"; the color maps are " + list);
}

bool isSignedField(const std::string& f) {
  return f == "F" || f == "rx_dot_ry" || f == "ry_dot_rz" || f == "rx_dot_rz" || f.rfind("strain_", 0) == 0;
}

std::string resolveColorMap(const std::string& name, const std::string& field) {
  checkColorMap(name);
  if (name != "auto") return name;
  return isSignedField(field) ? "cool-warm" : "viridis";
}

bool isDiverging(const std::string& map) { return map == "cool-warm"; }

std::array<double, 3> colorMapColor(const std::string& map, double s) {
  s = clamp01(s);
  if (map == "viridis") {
    const double x = 255.0 * s;
    constexpr int n = sizeof(kViridis) / sizeof(kViridis[0]);
    int k = 0;
    while (k < n - 2 && x > kViridis[k + 1].index) ++k;
    const double f = (x - kViridis[k].index) / (kViridis[k + 1].index - kViridis[k].index);
    std::array<double, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = kViridis[k].rgb[i] + f * (kViridis[k + 1].rgb[i] - kViridis[k].rgb[i]);
    return c;
  }
  if (map == "cool-warm") return coolWarm(s);
  if (map == "rainbow") {              // hue 240° (blue) → 0° (red) at full saturation and value
    const double h = 4.0 * (1.0 - s);  // in sixths of the circle: 4 = blue, 0 = red
    const int i = std::min(3, static_cast<int>(h));
    const double f = h - i;
    switch (i) {
      case 0: return {1, f, 0};       // red → yellow
      case 1: return {1 - f, 1, 0};   // yellow → green
      case 2: return {0, 1, f};       // green → cyan
      default: return {0, 1 - f, 1};  // cyan → blue
    }
  }
  if (map == "gray") return {0.1 + 0.85 * s, 0.1 + 0.85 * s, 0.1 + 0.85 * s};
  checkColorMap(map);
  throw std::invalid_argument("\"auto\" is not a color map by itself: resolve it for a field first");
}

std::array<double, 2> colorRangeFor(const std::string& map, const std::string& field, double lo, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi))) return {0, 1};
  if (isDiverging(map) && isSignedField(field)) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    if (m > 0) return {-m, m};
    return {-1e-6, 1e-6};
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    lo -= 0.5 * std::max(1e-6, std::abs(lo) * 1e-3);
    hi += 0.5 * std::max(1e-6, std::abs(hi) * 1e-3);
  }
  return {lo, hi};
}

namespace {

// ---- Moreland's Msh interpolation ----------------------------------------------------------

using V3 = std::array<double, 3>;

double linearize(double c) { return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }
double delinearize(double c) { return c > 0.0031308 ? 1.055 * std::pow(c, 1 / 2.4) - 0.055 : 12.92 * c; }

const V3 kWhite = {0.95047, 1.0, 1.08883};  // D65
double labF(double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; }
double labFInv(double t) { return t > 0.206893 ? t * t * t : (t - 16.0 / 116) / 7.787; }

V3 rgbToLab(const V3& rgb) {
  const double r = linearize(rgb[0]), g = linearize(rgb[1]), b = linearize(rgb[2]);
  const double X = 0.4124 * r + 0.3576 * g + 0.1805 * b, Y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
               Z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  const double fx = labF(X / kWhite[0]), fy = labF(Y / kWhite[1]), fz = labF(Z / kWhite[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

V3 labToRgb(const V3& lab) {
  const double fy = (lab[0] + 16) / 116, fx = fy + lab[1] / 500, fz = fy - lab[2] / 200;
  const double X = kWhite[0] * labFInv(fx), Y = kWhite[1] * labFInv(fy), Z = kWhite[2] * labFInv(fz);
  const double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z, g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
               b = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
  return {std::clamp(delinearize(r), 0.0, 1.0), std::clamp(delinearize(g), 0.0, 1.0),
          std::clamp(delinearize(b), 0.0, 1.0)};
}

V3 labToMsh(const V3& lab) {
  const double M = std::sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
  return {M, M > 0 ? std::acos(lab[0] / M) : 0, std::atan2(lab[2], lab[1])};
}

V3 mshToLab(const V3& msh) {
  return {msh[0] * std::cos(msh[1]), msh[0] * std::sin(msh[1]) * std::cos(msh[2]),
          msh[0] * std::sin(msh[1]) * std::sin(msh[2])};
}

/// The hue of the unsaturated end when interpolating to white (Moreland 2009, Eq. in Sec. 4.3).
double adjustHue(const V3& msh, double mUnsat) {
  if (msh[0] >= mUnsat - 0.1) return msh[2];
  const double spin = msh[1] * std::sqrt(mUnsat * mUnsat - msh[0] * msh[0]) / (msh[0] * std::sin(msh[1]));
  return msh[2] > -0.3 * M_PI ? msh[2] + spin : msh[2] - spin;
}

V3 divergingInterpolate(const V3& rgb1, const V3& rgb2, double s) {
  V3 m1 = labToMsh(rgbToLab(rgb1)), m2 = labToMsh(rgbToLab(rgb2));
  if (m1[1] > 0.05 && m2[1] > 0.05 && std::abs(m1[2] - m2[2]) > M_PI / 3) {  // distinct hues: through white
    const double mMid = std::max({m1[0], m2[0], 88.0});
    if (s < 0.5) {
      m2 = {mMid, 0, 0};
      s *= 2;
    } else {
      m1 = {mMid, 0, 0};
      s = 2 * s - 1;
    }
  }
  if (m1[1] < 0.05 && m2[1] > 0.05) m1[2] = adjustHue(m2, m1[0]);
  else if (m2[1] < 0.05 && m1[1] > 0.05) m2[2] = adjustHue(m1, m2[0]);
  V3 m;
  for (int i = 0; i < 3; ++i) m[i] = (1 - s) * m1[i] + s * m2[i];
  return labToRgb(mshToLab(m));
}

std::array<double, 3> coolWarm(double s) {
  return divergingInterpolate({0.230, 0.299, 0.754}, {0.706, 0.016, 0.150}, s);
}

int significantDigitsFor(double magnitude, double step) {
  if (!(step > 0) || !(magnitude > 0)) return 3;
  return static_cast<int>(std::ceil(std::log10(magnitude / step))) + 1;
}

std::string printed(int digits, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%#.*g", digits, v);
  std::string s = buf;
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

ScalarBarLabels scalarBarLabels(const std::string& field, double lo, double hi, int n) {
  ScalarBarLabels out;
  out.title = field;
  n = std::max(2, n);
  const double step = (hi - lo) / (n - 1), magnitude = std::max(std::abs(lo), std::abs(hi));
  const int digits = significantDigitsFor(magnitude, step);
  if (!(step > 0) || digits <= 6) {
    out.digits = std::clamp(digits, 3, 6);
    out.format = "%-#." + std::to_string(out.digits) + "g";
    return out;
  }
  // Nearly constant: the mid value, rounded to a round number near the spread, as an offset.
  const double quantum = std::pow(10.0, std::floor(std::log10(hi - lo)) + 1);
  out.offset = std::round(0.5 * (lo + hi) / quantum) * quantum;
  const int offsetDigits = std::clamp(significantDigitsFor(std::abs(out.offset), quantum), 1, 15);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", offsetDigits, out.offset);
  out.title = field + (out.offset < 0 ? " + " : " − ") + std::string(buf[0] == '-' ? buf + 1 : buf);
  const double m = std::max(std::abs(lo - out.offset), std::abs(hi - out.offset));
  out.digits = std::clamp(significantDigitsFor(m, step), 3, 6);
  out.format = "%-#." + std::to_string(out.digits) + "g";
  return out;
}

std::vector<std::string> scalarBarLabelTexts(const ScalarBarLabels& l, double lo, double hi, int n) {
  std::vector<std::string> out;
  n = std::max(2, n);
  for (int i = 0; i < n; ++i) out.push_back(printed(l.digits, lo + (hi - lo) * i / (n - 1) - l.offset));
  return out;
}

}  // namespace ancf::render
