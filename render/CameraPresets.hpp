// The camera presets of a rendered view (`ancf render --camera`, ancf.render_png's camera, the
// GUI's View menu): one table of names, view directions and up vectors, so that every front end
// offers the same names and says the same list when a name is wrong. Plain C++ (no VTK).
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ancf::render {

/// A preset: the camera looks at the centre of the fitted box from `direction` (from the centre
/// towards the camera, world frame), with `up` as the screen's up.
struct CameraPreset {
  std::string_view name;
  std::array<double, 3> direction;
  std::array<double, 3> up;
};

/// The presets, the default first.
inline constexpr std::array<CameraPreset, 5> kCameraPresets{{
    {"iso", {1.0, -1.3, 0.9}, {0, 0, 1}},
    {"top", {0, 0, 1}, {0, 1, 0}},
    {"bottom", {0, 0, -1}, {0, 1, 0}},
    {"front", {0, -1, 0}, {0, 0, 1}},
    {"side", {1, 0, 0}, {0, 0, 1}},
}};

/// "iso, top, bottom, front, side" (with `last` before the last name: "…, front or side").
inline std::string cameraPresetList(std::string_view last = ", ") {
  std::string s;
  for (size_t i = 0; i < kCameraPresets.size(); ++i)
    s += std::string(i == 0 ? "" : (i + 1 == kCameraPresets.size() ? last : ", ")) + std::string(kCameraPresets[i].name);
  return s;
}

/// The preset of that name, or nullptr.
inline const CameraPreset* findCameraPreset(std::string_view name) {
  for (const auto& p : kCameraPresets)
    if (p.name == name) return &p;
  return nullptr;
}

/// The preset of that name; throws std::invalid_argument listing the names otherwise.
inline const CameraPreset& cameraPreset(std::string_view name) {
  if (const CameraPreset* p = findCameraPreset(name)) return *p;
  throw std::invalid_argument("unknown camera \"" + std::string(name) + "\"; the cameras are " + cameraPresetList());
}

}  // namespace ancf::render
