// What a rendered view of a plate shows: size, field, its color map and range, camera preset,
// sampling, edges, gradient arrows, thickness faces, deformation scale, node labels, constraint
// and load symbols, annotation. Plain C++ (no VTK), shared by the
// headless renderer and the GUI.
#pragma once
#include <array>
#include <string>

namespace ancf::render {

/// How the surface's shape is drawn (the fields are always those of the true state): passed to
/// each frame, so that the GUI can change it while a worker samples.
struct FrameGeometry {
  double thickness = 0;         ///< > 0: top/bottom faces and side walls, thickness × this factor
  double deformationScale = 1;  ///< drawn shape e0 + s (e − e0): small deflections made visible
};

struct RenderOptions {
  int width = 1280, height = 720;
  std::string field = "E";  ///< one of surfaceFieldNames()
  bool autoRange = true;    ///< false: use range
  std::array<double, 2> range{0, 1};
  std::string colorMap = "auto";  ///< auto (viridis, or cool-warm for a signed field) or a
                                  ///< name of colorMapNames() (ColorMap.hpp)
  std::string camera = "iso";     ///< a name of kCameraPresets (CameraPresets.hpp)
  int sampling = 9;               ///< samples per element edge
  double zeta = 0;                ///< ζ of the strain and von Mises fields
  bool edges = true;              ///< element boundaries
  bool gradients = false;         ///< r_x, r_y, r_z arrows at the nodes
  double thickness = 0;           ///< > 0: draw the top and bottom faces (ζ = ±½) and the side
                                  ///< walls instead of the mid-surface, thickness × this factor
  double deformationScale = 1;    ///< drawn shape e0 + s (e − e0), fields of e
  bool nodeLabels = false;        ///< A–D for one element, node ids otherwise
  bool constraints = false;       ///< a symbol at every constrained node
  bool loads = false;             ///< point and line loads as arrows, pressure as arrows on the
                                  ///< normal of each loaded element
  FrameGeometry geometry() const { return {thickness, deformationScale}; }
  std::string title;  ///< first annotation line (scene name)
  /// A surface with a NaN or Inf (coordinates beyond double's range) throws NumericalError
  /// instead of drawing a blank picture: on for files (the headless renderer), off in the GUI,
  /// which shows what it can while the user edits.
  bool requireFinite = false;
};

}  // namespace ancf::render
