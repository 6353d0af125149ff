// Free vibration of a scene (solve/Modes.hpp: K φ = ω² M φ on the free coordinates) about its
// reference, or about the equilibrium that its static analysis reaches under its loads (run here
// first, as a Simulation). One home for `ancf modes` and the Python module's `ancf.modes`.
#pragma once
#include <array>
#include <stdexcept>

#include "EnumNames.hpp"
#include "Modes.hpp"
#include "Scene.hpp"

namespace ancf {

/// The state the modes are about.
enum class ModesAbout { Reference, Static };

/// The names of ModesAbout (`ancf modes --about`, `ancf.modes(about=…)`, the answer's "about").
inline constexpr std::array<EnumName<ModesAbout>, 2> kModesAbout{
    {{ModesAbout::Reference, "reference"}, {ModesAbout::Static, "static"}}};

/// The static analysis that should give the state of the modes did not reach its load.
class StaticStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The modes and the coordinates they are about.
struct SceneModes {
  VibrationModes modes;
  VecX about;  ///< the reference e0, or the static equilibrium [m and dimensionless gradients]
};

/// The `count` lowest modes of the scene about `about`. Throws SceneError where `about` is Static
/// and the scene's analysis is not static, StaticStateError where its static analysis fails,
/// and whatever vibrationModes throws.
SceneModes sceneModes(const Scene& scene, int count, ModesAbout about);

}  // namespace ancf
