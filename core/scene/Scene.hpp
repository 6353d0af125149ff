// A scene (scene format version 1, see SceneSpec.hpp and docs/scene-format.md) turned into
// the constant Model plus the analysis and output settings.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "Errors.hpp"
#include "LinearSolver.hpp"
#include "Model.hpp"
#include "Multibody.hpp"
#include "Names.hpp"
#include "SceneSpec.hpp"
#include "Statics.hpp"

namespace ancf {

/// The analysis block, parsed once into values and enums (defaults: docs/scene-format.md,
/// filled by the rule table before this is read).
struct AnalysisSettings {
  enum class Kind { Kinematic, Static, Explicit, Implicit };
  /// Implicit scheme: Chung–Hulbert generalized-α (set by rhoInf) or HHT-α (set by alpha).
  enum class Scheme { GeneralizedAlpha, HHT };
  /// Newton matrix: assembled every iteration (full Newton) or kept while it contracts.
  enum class Jacobian { Fresh, Reuse };
  /// Explicit runs whose dt exceeds the stable-step estimate: refuse, warn, or no estimate.
  enum class Stability { Refuse, Warn, Off };
  /// The stable step: the element bound (the power iteration only where dt exceeds 80 % of
  /// it), or always the global power iteration (StableStep.hpp).
  enum class StableStep { Bound, Power };
  /// det F ≤ 0 at a quadrature point: stop the run, or count it and go on.
  enum class Inversion { Stop, Warn };
  Kind kind = Kind::Kinematic;
  double tEnd = 0, dt = 0;
  int steps = 0, maxCutbacks = 0;
  bool lineSearch = false;
  Scheme scheme = Scheme::GeneralizedAlpha;
  double rhoInf = 0, alpha = 0;
  double newtonTol = 0;
  int newtonMaxIter = 0;
  Jacobian jacobian = Jacobian::Fresh;
  bool adaptive = false;
  double errorTol = 0, dtMin = 0, dtMax = 0;
  Stability stability = Stability::Refuse;
  StableStep stableStep = StableStep::Bound;
  LinearSolverKind linearSolver = LinearSolverKind::Cholmod;
  SparseOrdering ordering = SparseOrdering::Cholmod;
  double energyBound = 0;
  Inversion inversion = Inversion::Stop;
  /// Statics: load control or arc length (ArcLength.hpp), with the arc length's step limit,
  /// target Newton iterations per step and largest growth of Δs.
  StaticSettings::Continuation continuation = StaticSettings::Continuation::Load;
  int maxSteps = 0, arcLengthIterations = 0;
  double arcLengthGrowth = 0;
  bool dynamic() const { return kind == Kind::Explicit || kind == Kind::Implicit; }
  static const char* kindName(Kind k);
};

// The names of the analysis settings in scenes (rules' choices, the reader, kindName).
inline constexpr std::array<EnumName<AnalysisSettings::Kind>, 4> kAnalysisKinds{
    {{AnalysisSettings::Kind::Kinematic, "kinematic"},
     {AnalysisSettings::Kind::Static, "static"},
     {AnalysisSettings::Kind::Explicit, "explicit"},
     {AnalysisSettings::Kind::Implicit, "implicit"}}};
inline constexpr std::array<EnumName<AnalysisSettings::Scheme>, 2> kSchemes{
    {{AnalysisSettings::Scheme::GeneralizedAlpha, "generalized_alpha"}, {AnalysisSettings::Scheme::HHT, "hht"}}};
inline constexpr std::array<EnumName<AnalysisSettings::Jacobian>, 2> kJacobians{
    {{AnalysisSettings::Jacobian::Fresh, "fresh"}, {AnalysisSettings::Jacobian::Reuse, "reuse"}}};
inline constexpr std::array<EnumName<AnalysisSettings::Stability>, 3> kStabilities{
    {{AnalysisSettings::Stability::Refuse, "refuse"},
     {AnalysisSettings::Stability::Warn, "warn"},
     {AnalysisSettings::Stability::Off, "off"}}};
inline constexpr std::array<EnumName<AnalysisSettings::StableStep>, 2> kStableSteps{
    {{AnalysisSettings::StableStep::Bound, "bound"}, {AnalysisSettings::StableStep::Power, "power"}}};
inline constexpr std::array<EnumName<StaticSettings::Continuation>, 2> kContinuations{
    {{StaticSettings::Continuation::Load, "load"}, {StaticSettings::Continuation::ArcLength, "arc-length"}}};
inline constexpr std::array<EnumName<AnalysisSettings::Inversion>, 2> kInversions{
    {{AnalysisSettings::Inversion::Stop, "stop"}, {AnalysisSettings::Inversion::Warn, "warn"}}};

/// A line of the mid-surface for profile plots (Figs. 3–5, 11–13). Defaults: the rule table
/// (output.profile.*), filled before this is read; the fields here are only zero-initialized.
struct ProfileSettings {
  bool enabled = false;       ///< output.profile given
  std::vector<int> elements;  ///< in order along the line
  std::string along;          ///< "xi" or "eta"
  double at = 0;
  double time = -1;  ///< [s]; < 0: output.profile.time absent, the last output
};

/// The output block (defaults: the rule table, or derived in Scene.cpp: interval).
struct OutputSettings {
  double interval = 0;  ///< [s] (dynamics)
  ProfileSettings profile;
  std::vector<TrackedPoint> points;
  int sampling = 0;  ///< samples per element edge
  double zeta = 0;   ///< ζ of the strain and stress fields of sampled surfaces
};

struct Scene {
  std::string source;  ///< file name or "<json>"
  std::string name, description;
  Json json;    ///< as loaded, overrides applied, defaults filled
  Model model;  ///< compiled once; all its fields are const
  AnalysisSettings analysis;
  OutputSettings output;
  Multibody multibody;  ///< bodies, joints, attachments (inactive where the scene has none)
};

/// The same scene with its model compiled anew from an edited spec (the GUI's edits of the
/// initial shape, say). Throws SceneLoadError where the spec does not compile.
Scene withModel(const Scene& scene, ModelSpec spec);

/// A valid scene too big for this machine's memory (the figures in the sentence): refused when
/// it is loaded to be run, like a scene that cannot be used (exit 2), but not a problem of the
/// scene: validateScene does not depend on the host.
class HostMemoryError : public SceneError {
 public:
  using SceneError::SceneError;
};

/// Validate, fill defaults, build. Throws SceneLoadError listing every problem, and
/// HostMemoryError for a grid this machine cannot hold.
Scene sceneFromJson(Json j, const std::string& source = "<json>", const std::vector<std::string>& overrides = {});
/// The nodes (ascending) whose reference r matches every coordinate given in `where`
/// ({"x": …, "y": …, "z": …}) within 1e-9 of the mesh size: how constraints[].where selects.
std::vector<int> nodesWhere(const Json& where, const Mesh& mesh);

/// The element edges (element, edge 0–3 = AB, BC, CD, DA) whose two end nodes are nodesWhere
/// `where`, each edge once (its first element): how loads[].where is placed.
std::vector<std::pair<int, int>> edgesWhere(const Json& where, const Mesh& mesh);

/// The nodes an item with `nodes` and/or `where` selects (constraints[i], attachments[i] at
/// `path`), with its problems (ids out of range, no selection).
std::vector<int> constrainedNodes(const Json& c, const std::string& path, const Mesh& mesh,
                                  std::vector<SceneIssue>& issues);

/// A time function object of a filled scene (constraints[].motion, loads[].scale, joints[].motion).
TimeFunction timeFunctionOf(const Json& j);

/// bodies, joints, attachments (MultibodyScene.cpp): the spec, with every problem of the graph
/// (names, ids, axes, over-constrained coordinates, an explicit analysis) added to issues.
MultibodySpec readMultibody(const Json& j, const Mesh& mesh, const std::vector<PrescribedCoordinate>& prescribed,
                            std::vector<SceneIssue>& issues);

/// Read a scene file (JSON parse errors give line and column), then as sceneFromJson.
Scene loadSceneFile(const std::string& path, const std::vector<std::string>& overrides = {});
/// Parse JSON text, turning a parse error into SceneLoadError with line and column.
Json parseJsonText(const std::string& text, const std::string& source);

}  // namespace ancf
