// A scene (scene format version 1, see SceneSpec.hpp and docs/scene-format.md) turned into
// the constant Model plus the analysis and output settings.
#pragma once
#include <string>
#include <vector>

#include "Errors.hpp"
#include "Model.hpp"
#include "SceneSpec.hpp"

namespace ancf {

struct AnalysisSettings {
  enum class Kind { Kinematic, Static, Explicit, Implicit };
  Kind kind = Kind::Kinematic;
  double tEnd = 0, dt = 0;
  int steps = 10, maxCutbacks = 8;
  bool lineSearch = true;
  std::string scheme = "generalized_alpha";
  double rhoInf = 0.8, alpha = -0.1;
  double newtonTol = 1e-8;
  int newtonMaxIter = 20;
  bool adaptive = false;
  double errorTol = 1e-5, dtMin = 0, dtMax = 0;
  std::string stability = "refuse";
  std::string jacobian = "fresh";
  double energyBound = 0.05;
  static const char* kindName(Kind k);
};

/// A line of the mid-surface for profile plots (Figs. 3–5, 11–13).
struct ProfileSettings {
  bool enabled = false;
  std::vector<int> elements;  ///< in order along the line
  std::string along = "xi";
  double at = 0.5;
  double time = -1;  ///< < 0: the last output
};

struct OutputSettings {
  double interval = 0;
  ProfileSettings profile;
  std::vector<TrackedPoint> points;
  int sampling = 9;
  double zeta = 0;  ///< ζ of the strain and stress fields of sampled surfaces
};

struct Scene {
  std::string source;  ///< file name or "<json>"
  std::string name, description;
  Json json;           ///< as loaded, overrides applied, defaults filled
  Model model;
  AnalysisSettings analysis;
  OutputSettings output;
};

/// Validate, fill defaults, build. Throws SceneLoadError listing every problem.
Scene sceneFromJson(Json j, const std::string& source = "<json>",
                    const std::vector<std::string>& overrides = {});
/// Read a scene file (JSON parse errors give line and column), then as sceneFromJson.
Scene loadSceneFile(const std::string& path, const std::vector<std::string>& overrides = {});
/// Parse JSON text, turning a parse error into SceneLoadError with line and column.
Json parseJsonText(const std::string& text, const std::string& source);

}  // namespace ancf
