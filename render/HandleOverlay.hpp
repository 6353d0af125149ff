// Pickable handles of the GUI drawn over the plate: a point at every node and at the tip of
// every nodal gradient arrow (r_x red, r_y green, r_z blue, as SurfacePipeline's arrows), a
// grey square where a constraint fixes the coordinates, a highlighted handle (hover) and a
// selected node (the legend of the colors is the GUI's, beside the view: ui/PlateView). Drawn in a layer above the plate's
// renderer with the same camera, so that a handle behind the sheet can still be seen and grabbed. VTK stays private.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "Types.hpp"

class vtkRenderer;

namespace ancf::render {

struct HandleMark {
  Vec3 position = Vec3::Zero();  ///< [m]
  int vector = 0;                ///< 0: the node (r), 1, 2, 3: the tip of r_x, r_y, r_z
  bool fixed = false;            ///< a constraint fixes every coordinate it would move
};

/// The color of the handles of vector 0 (the node r), 1, 2, 3 (the tips of r_x, r_y, r_z), the
/// arrows' colors; −1: a handle fixed by a constraint (grey). RGB, 0–255.
std::array<unsigned char, 3> handleColor(int vector);

class HandleOverlay {
 public:
  /// Adds nothing to `scene`: put renderer() into the same window (it shares scene's camera).
  explicit HandleOverlay(vtkRenderer* scene);
  ~HandleOverlay();
  HandleOverlay(const HandleOverlay&) = delete;
  HandleOverlay& operator=(const HandleOverlay&) = delete;

  /// The overlay layer (layer 1, no background) for the window.
  vtkRenderer* renderer();
  /// Replace every handle.
  void set(const std::vector<HandleMark>& marks);
  /// Move handle i (cheap; no rebuild).
  void move(int i, const Vec3& position);
  /// Highlight handle i (−1: none) and mark a selected one (−1: none).
  void setHighlight(int i);
  void setSelected(int i);
  void setVisible(bool visible);
  /// A readout drawn in the view beside the mouse (a drag's value), at pixel (x, y) from the
  /// window's lower left corner; empty text: hidden. Drawn with the frame, unlike a tooltip
  /// window, which would cover the view and expose it again at every move.
  /// alignRight: (x, y) is the label's lower right corner instead (a label left of the mouse).
  void setLabel(const std::string& text, double x, double y, bool alignRight = false);
  /// A warning marker (a large red square) at a point, e.g. an inverted element; none: hidden.
  void setMarker(const Vec3* position);
  int count() const;
  /// Some handle is fixed by a constraint (a grey square).
  bool anyFixed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ancf::render
