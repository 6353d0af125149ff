// The scene format, version 1: one rule per JSON path (the PolyFEM way). A scene is validated
// against all rules, every error is reported (JSON path, what was expected, "did you mean"
// for unknown keys), and only then are defaults filled in. docs/scene-format.md is generated
// from these rules (`ancf schema`) and a test keeps the two identical.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Errors.hpp"
#include "Formulation.hpp"
#include "Material.hpp"

namespace ancf {

using Json = nlohmann::json;

/// One rule of a rule table: written as a row with designated initializers,
/// {.path = "analysis.dt", .type = Type::Number, .required = true, …, .doc = "…"}.
struct SpecRule {
  enum class Type {
    Object,
    ObjectArray,
    Number,
    Integer,
    String,
    Bool,
    NumberArray,
    IntArray,
    StringArray,
    NumberRows,
    Matrix3  ///< 3 numbers (a diagonal) or 3 rows of 3 numbers
  };
  std::string path{};  ///< dotted, with [] for array items: "loads[].kind"
  Type type = Type::Object;
  bool required = false;
  Json defaultValue{};  ///< null: no default
  double min = -1e300, max = 1e300;
  bool minExclusive = false;
  bool maxExclusive = false;
  int length = 0;                      ///< fixed length of NumberArray / IntArray / NumberRows rows (0: any)
  std::vector<std::string> choices{};  ///< allowed strings (String); empty: any
  std::vector<std::string> when{};     ///< applies only when the sibling "kind" is one of these
  std::string doc{};
};

/// All rules of scene format version 1.
const std::vector<SpecRule>& sceneRules();

/// material.law read from a validated material object ("svk" where absent).
MaterialLaw materialLaw(const Json& material);

/// element.formulation read from a validated element object ("paper" where absent).
ElementFormulation elementFormulation(const Json& element);
/// The rule of `prefix`.formulation: the scene's `element.formulation` and the eval request's.
SpecRule formulationRule(const std::string& prefix);

/// The rules of a material object under `prefix` (the object, with objectDoc and required as
/// given, and its keys E, nu, rho, law): the scene's `material` and the eval request's
/// `material` share the keys' ranges and docs.
std::vector<SpecRule> materialRules(const std::string& prefix, const std::string& objectDoc, bool required);
/// The rules of a quadrature object under `prefix` (in_plane, thickness, with their defaults):
/// the scene's `quadrature` and the eval request's.
std::vector<SpecRule> quadratureRules(const std::string& prefix);
/// The material of a `kinematic` scene that gives none (E, nu, rho as in `material.*`): strain
/// and stress fields are then in units of E. Stated here once, for the loader and the docs.
const Json& kinematicMaterial();

/// One problem found in a scene: its JSON path (e.g. "loads[1].force") and the sentence.
struct SceneIssue {
  std::string path;
  std::string message;
  /// "path: message"; a problem of the whole document is called `whole` ("(scene)", "(request)").
  std::string str(const std::string& whole = "(scene)") const { return (path.empty() ? whole : path) + ": " + message; }
};

/// A scene that cannot be used: every problem, each with its JSON path.
class SceneLoadError : public SceneError {
 public:
  /// whole: what a problem without a path is called in the message ("(request)" for ancf eval).
  SceneLoadError(const std::string& source, std::vector<SceneIssue> issues, const std::string& whole = "(scene)");
  std::vector<SceneIssue> issues;
};

/// Every problem of a JSON document against a rule set (empty when valid), and its defaults.
std::vector<SceneIssue> validateAgainst(const std::vector<SpecRule>& rules, const Json& doc);
Json withDefaultsAgainst(const std::vector<SpecRule>& rules, const Json& doc);

/// Every problem of the scene against the rules (empty when valid).
std::vector<SceneIssue> validateScene(const Json& scene);

/// A copy of a valid scene with every applicable default filled in.
Json withDefaults(const Json& scene);

/// The markdown reference of the format (docs/scene-format.md).
std::string sceneFormatMarkdown();

/// Levenshtein distance, for "did you mean".
int editDistance(const std::string& a, const std::string& b);

/// Apply `--set path=value` (dotted path with [i] or .i for array items; value parsed as
/// JSON, or taken as a string where it is not JSON). Throws SceneError for a bad path.
void applyOverride(Json& scene, const std::string& assignment);

}  // namespace ancf
