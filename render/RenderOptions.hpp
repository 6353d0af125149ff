// What a rendered view of a plate shows: size, field and its range, camera preset, sampling,
// edges, gradient arrows, thickness faces, annotation. Plain C++ (no VTK), shared by the
// headless renderer and the GUI.
#pragma once
#include <array>
#include <string>

namespace ancf::render {

struct RenderOptions {
  int width = 1280, height = 720;
  std::string field = "E";         ///< one of surfaceFieldNames()
  bool autoRange = true;           ///< false: use range
  std::array<double, 2> range{0, 1};
  std::string camera = "iso";      ///< iso, top, front, side
  int sampling = 9;                ///< samples per element edge
  double zeta = 0;                 ///< ζ of the strain and von Mises fields
  bool edges = true;               ///< element boundaries
  bool gradients = false;          ///< r_x, r_y, r_z arrows at the nodes
  double thickness = 0;            ///< > 0: draw the top and bottom faces (ζ = ±½) and the side
                                   ///< walls instead of the mid-surface, thickness × this factor
  std::string title;               ///< first annotation line (scene name)
  /// A surface with a NaN or Inf (coordinates beyond double's range) throws NumericalError
  /// instead of drawing a blank picture: on for files (the headless renderer), off in the GUI,
  /// which shows what it can while the user edits.
  bool requireFinite = false;
};

}  // namespace ancf::render
