// Mid-surface quantities along a line through elements (the paper's Figs. 3–5 and 11–13):
// the components of r_x, r_y, r_z, their norms and dot products, and the first fundamental
// form E, F, G (Mikkola & Shabana 2000, Eq. 9–10), as plain named series.
#pragma once
#include <string>
#include <vector>

#include "Model.hpp"

namespace ancf {

/// A named series of values (one per abscissa).
struct Series {
  std::string name;
  std::vector<double> y;
};

/// In each element of the line, ξ from 0 to 1 at a fixed η (along "xi"), or η from 0 to 1 at a
/// fixed ξ (along "eta"); s runs on as reference length, shared nodes once.
struct Profile {
  std::vector<double> s;                ///< reference arc length along the line [m] (ξ a or η b per element)
  std::vector<Series> gradients;        ///< components of r_x, r_y, r_z (9 series)
  std::vector<Series> normsAndDots;     ///< |r_x|, |r_y|, |r_z|, r_x·r_y, r_y·r_z, r_x·r_z
  std::vector<Series> fundamentalForm;  ///< E, F, G
};

/// Throws std::invalid_argument for an unknown direction, no elements, or an element that does
/// not exist.
Profile profileAlong(const Model& m, const VecX& e, const std::vector<int>& elements, const std::string& along,
                     double at, int samplesPerElement);

}  // namespace ancf
