// Color maps of the plate fields, one choice for the GUI and `ancf render`: viridis (perceptually
// uniform, sequential; van der Walt & Smith, matplotlib 2.0) for fields with no natural zero, and
// Moreland's cool-to-warm diverging map (Moreland 2009, "Diverging Color Maps for Scientific
// Visualization"), symmetric about 0, for signed fields (F, the gradient dot products, the
// strains). Readable scalar-bar labels: as many significant digits as the range needs, and an
// offset in the title where a nearly constant field would otherwise read "1.00" five times.
// Plain C++ (no VTK in the header).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace ancf::render {

/// "viridis", "cool-warm", "rainbow" (the blue → red hue ramp of earlier pictures), "gray".
const std::vector<std::string>& colorMapNames();
/// "auto" or one of colorMapNames(); throws std::invalid_argument (listing the names) otherwise.
void checkColorMap(const std::string& name);
/// Fields whose sign means something (F, rx_dot_ry, ry_dot_rz, rx_dot_rz, strain_*).
bool isSignedField(const std::string& field);
/// The map a field gets for "auto": cool-warm for a signed field, else viridis; another name
/// is returned as it is.
std::string resolveColorMap(const std::string& name, const std::string& field);
/// Whether the map is diverging (its middle is the field's 0).
bool isDiverging(const std::string& map);
/// Color (r, g, b in [0, 1]) of the map at s ∈ [0, 1] (clamped).
std::array<double, 3> colorMapColor(const std::string& map, double s);
/// The automatic color range of a field's values in [lo, hi]: for a signed field on a diverging
/// map symmetric about 0 ([−m, m], m = max |value|), else [lo, hi]; a degenerate range is
/// widened a little.
std::array<double, 2> colorRangeFor(const std::string& map, const std::string& field, double lo, double hi);

/// How the scalar bar labels a range: values shown are value − offset, printed with `format`
/// (printf style), under `title`.
struct ScalarBarLabels {
  double offset = 0;
  int digits = 3;      ///< significant digits
  std::string format;  ///< printf style, "%-#.<digits>g" (the scalar bar's label format)
  std::string title;   ///< the field, or "field − offset"
};
/// Labels for n evenly spaced values from lo to hi: enough significant digits that neighbours
/// differ (3 at least, 6 at most); past 6, the mid value as an offset in the title and the
/// deviations from it as labels.
ScalarBarLabels scalarBarLabels(const std::string& field, double lo, double hi, int n = 5);
/// The n label strings scalarBarLabels gives (what the bar shows).
std::vector<std::string> scalarBarLabelTexts(const ScalarBarLabels& l, double lo, double hi, int n = 5);

}  // namespace ancf::render
