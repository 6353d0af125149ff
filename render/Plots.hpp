// PNG line plots drawn with VTK's charts, off-screen (OSMesa), with the same data as CSV
// beside them: tracked points against time (the paper's Figs. 8 and 10), energies against time,
// and profiles along a line of the mid-surface (Figs. 3–5, 11–13).
#pragma once
#include <string>
#include <vector>

#include "MidSurface.hpp"

namespace ancf::render {

struct Series {
  std::string name;
  std::vector<double> y;
};

/// A line chart of the series against x, written as PNG (atomically) and as CSV (x, series…).
void linePlot(const std::string& pngPath, const std::string& csvPath, const std::string& title,
              const std::string& xLabel, const std::string& yLabel, const std::string& xName,
              const std::vector<double>& x, const std::vector<Series>& series, int width = 900,
              int height = 560);

/// Mid-surface quantities along a line through elements: in each, ξ from 0 to 1 at a fixed η
/// (along "xi"), or η from 0 to 1 at a fixed ξ (along "eta"); s runs on as reference length.
struct Profile {
  std::vector<double> s;  ///< reference arc length along the line [m] (ξ a or η b per element)
  std::vector<Series> gradients;  ///< components of r_x, r_y, r_z (9 series)
  std::vector<Series> normsAndDots;  ///< |r_x|, |r_y|, |r_z|, r_x·r_y, r_y·r_z, r_x·r_z
  std::vector<Series> fundamentalForm;  ///< E, F, G
};
Profile profileAlong(const Model& m, const VecX& e, const std::vector<int>& elements, const std::string& along,
                     double at, int samplesPerElement);

}  // namespace ancf::render
