// Frames as plain RGB arrays and PNG files, shared by the headless renderer (OffscreenRenderer,
// `ancf render`) and the GUI's export (frames grabbed from its window): no window, no OSMesa.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ancf::render {

/// One RGB frame, rows from the top, 3 bytes per pixel.
struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

/// A frame encoded as PNG (RGB, 8 bits per channel), the bytes of the file writePng writes.
std::string encodePng(const Frame& f);

/// Write a frame as PNG (atomically: temp file, then rename).
void writePng(const Frame& f, const std::string& path);

/// Mean absolute difference per channel in [0, 255] between two PNG files, and the fraction of
/// pixels that differ by more than 16 in any channel. Throws where sizes differ or a file is
/// missing.
struct ImageDifference {
  double meanAbs = 0;
  double fractionChanged = 0;
};
ImageDifference comparePng(const std::string& a, const std::string& b);

}  // namespace ancf::render
