// PNG line plots drawn with VTK's charts, off-screen (OSMesa), with the same data as CSV
// beside them: tracked points against time (the paper's Figs. 8 and 10), energies against time,
// and profiles along a line of the mid-surface (Figs. 3–5, 11–13).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "Profile.hpp"

namespace ancf::render {

using ancf::Series;

/// Data that a chart cannot show: a value or a span of values past what the chart's axes hold
/// (±1e308, whose span overflows a double). Thrown with a sentence before anything is drawn,
/// instead of an empty chart and VTK's log lines.
class UnplottableData : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A line chart of the series against x, written as PNG (atomically) and as CSV (x, series…;
/// none where csvPath is empty). One point is drawn as a point. Throws UnplottableData where a
/// value is not finite or the values span more than 1e300 (the CSV is written first).
void linePlot(const std::string& pngPath, const std::string& csvPath, const std::string& title,
              const std::string& xLabel, const std::string& yLabel, const std::string& xName,
              const std::vector<double>& x, const std::vector<Series>& series, int width = 900, int height = 560);

/// A scatter of points (x, y) on log–log axes with a line through the front (given in order),
/// labelled by labels[i] beside point i (labels may be empty: no labels; an empty label: none
/// for that point), written as PNG: error against wall time in `ancf study`. The x axis is
/// ticked by logAxisTicks over the points' range. Points with x or y ≤ 0 or not finite are left
/// out.
void scatterPlotLogLog(const std::string& pngPath, const std::string& title, const std::string& xLabel,
                       const std::string& yLabel, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& frontX, const std::vector<double>& frontY,
                       const std::vector<std::string>& labels = {}, int width = 900, int height = 600);

/// Ticks for a log axis over [lo, hi] (0 < lo ≤ hi), enough to read it: the powers of ten, or
/// 1, 2, 5 × 10^k, or every digit × 10^k, the first of these that puts at least 4 ticks in the
/// range; where even every digit gives fewer (a range narrower than about a factor of 2), evenly
/// spaced round values (1, 2 or 5 × 10^k apart). Ascending; empty where lo or hi is not positive.
std::vector<double> logAxisTicks(double lo, double hi);

}  // namespace ancf::render
