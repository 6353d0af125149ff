// Element evaluation on request (Mikkola & Shabana 2000, Eq. 10, 13, 17; tangent of Q_k).
#include "Eval.hpp"

#include <cmath>

#include "Element.hpp"
#include "Errors.hpp"
#include "Format.hpp"
#include "MidSurface.hpp"
#include "Scene.hpp"

namespace ancf {

const std::vector<SpecRule>& evalRules() {
  using T = SpecRule::Type;
  // One row per JSON path of the request (as the scene's rules, SceneSpec.cpp); the material
  // and quadrature keys are the scene's (same ranges, defaults and docs).
  static const std::vector<SpecRule> rules = [] {
    std::vector<SpecRule> r = {
        {.path = "element", .type = T::Object, .required = true, .doc = "element size"},
        {.path = "element.a", .type = T::Number, .required = true, .min = 0, .minExclusive = true, .doc = "element size [m]"},
        {.path = "element.b", .type = T::Number, .required = true, .min = 0, .minExclusive = true, .doc = "element size [m]"},
        {.path = "element.t", .type = T::Number, .required = true, .min = 0, .minExclusive = true, .doc = "element size [m]"},
        formulationRule("element"),
    };
    for (const SpecRule& rule : materialRules("material", "Isotropic St. Venant–Kirchhoff material.", true))
      r.push_back(rule);
    for (const SpecRule& rule : quadratureRules("quadrature")) r.push_back(rule);
    const std::vector<SpecRule> more = {
        {.path = "e", .type = T::NumberArray, .required = true, .length = kCoordinatesPerElement, .doc = "48 nodal coordinates"},
        {.path = "e0", .type = T::NumberArray, .length = kCoordinatesPerElement, .doc = "48 reference nodal coordinates"},
        {.path = "compute",
         .type = T::StringArray,
         .required = true,
         .choices = {"mass", "force", "energy", "stiffness", "fundamental_form", "stress"},
         .doc = "what to compute"},
        {.path = "points", .type = T::NumberRows, .length = 2, .doc = "[xi, eta] pairs for fundamental_form and stress"},
        {.path = "zeta",
         .type = T::Number,
         .defaultValue = 0.0,
         .min = -0.5,
         .max = 0.5,
         .doc = "thickness coordinate of the stress points (-0.5..0.5)"},
    };
    r.insert(r.end(), more.begin(), more.end());
    return r;
  }();
  return rules;
}

namespace {

Json matrixRows(const Mat48& M) {
  Json rows = Json::array();
  for (int i = 0; i < kCoordinatesPerElement; ++i) {
    Json row = Json::array();
    for (int j = 0; j < kCoordinatesPerElement; ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

/// The symmetric tensor t as [xx, yy, zz, xy, yz, xz] (the sampled fields' order).
Json tensorComponents(const Mat3& t) { return {t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2)}; }

/// "stress": stressAt at each [xi, eta] of points on the layer zeta (the formulation's strain).
Json stressList(const ElementReference& ref, const Material& mat, const Mat3x16& E, const Json& points, double zeta) {
  Json list = Json::array();
  for (const Json& p : points) {
    const MaterialPointStress s = stressAt(ref, mat, E, p[0], p[1], zeta);
    list.push_back({{"xi", p[0]},
                    {"eta", p[1]},
                    {"zeta", zeta},
                    {"green_strain", tensorComponents(s.greenStrain)},
                    {"pk2", tensorComponents(s.pk2)},
                    {"von_mises", s.vonMises}});
  }
  return list;
}

}  // namespace

Json evaluateElementRequest(const Json& request) {
  std::vector<SceneIssue> issues = validateAgainst(evalRules(), request);
  if (issues.empty()) {
    bool wantsFF = false;
    for (const Json& c : request["compute"]) wantsFF = wantsFF || c == "fundamental_form" || c == "stress";
    if (wantsFF && !request.contains("points"))
      issues.push_back({"points", "required when compute has \"fundamental_form\" or \"stress\""});
    if (request.contains("points"))
      for (size_t i = 0; i < request["points"].size(); ++i)
        for (int k = 0; k < 2; ++k) {
          const double v = request["points"][i][k];
          if (v < 0 || v > 1)
            issues.push_back({"points[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                              "expected a number in [0, 1], got " + Json(v).dump()});
        }
  }
  if (!issues.empty()) throw SceneLoadError("eval request", issues, "(request)");
  const Json req = withDefaultsAgainst(evalRules(), request);
  const ElementSize size{req["element"]["a"], req["element"]["b"], req["element"]["t"]};
  const Material mat{req["material"]["E"], req["material"]["nu"], req["material"]["rho"], materialLaw(req["material"])};
  const QuadratureOrder q{req["quadrature"]["in_plane"], req["quadrature"]["thickness"]};
  Vec48 e, e0;
  for (int i = 0; i < kCoordinatesPerElement; ++i) e(i) = req["e"][i];
  if (req.contains("e0")) {
    for (int i = 0; i < kCoordinatesPerElement; ++i) e0(i) = req["e0"][i];
  } else {
    e0 = asVector(gridMesh(1, 1, size.a, size.b, size.t).referenceOf(0));
  }
  const ElementReference ref =
      makeElementReference(size, asNodalMatrix(e0), mat, q, nullptr, elementFormulation(req["element"]));
  bool wantU = false, wantQ = false, wantK = false;
  Json out = Json::object();
  for (const Json& c : req["compute"]) {
    if (c == "energy") wantU = true;
    if (c == "force") wantQ = true;
    if (c == "stiffness") wantK = true;
    if (c == "mass") { out["mass"] = matrixRows(expandMass(*ref.scalarMass)); }
    if (c == "fundamental_form") {
      Json list = Json::array();
      for (const Json& p : req["points"]) {
        const FundamentalForm f = fundamentalForm(size, asNodalMatrix(e), p[0], p[1]);
        list.push_back({{"xi", p[0]}, {"eta", p[1]}, {"E", f.E}, {"F", f.F}, {"G", f.G}});
      }
      out["fundamental_form"] = list;
    }
    if (c == "stress") out["stress"] = stressList(ref, mat, asNodalMatrix(e), req["points"], req["zeta"]);
  }
  if (wantU || wantQ || wantK) {
    double U = 0;
    Vec48 Q;
    Mat48 K;
    elasticTerms(ref, mat, asNodalMatrix(e), wantU ? &U : nullptr, wantQ ? &Q : nullptr, wantK ? &K : nullptr, 0);
    if (wantU) out["energy"] = U;
    if (wantQ) out["force"] = std::vector<double>(Q.data(), Q.data() + 48);
    if (wantK) out["stiffness"] = matrixRows(K);
  }
  // Nothing non-finite leaves as a number: JSON would print it as null, and exit 0 would lie.
  std::vector<std::string> bad;
  for (const auto& [key, value] : out.items()) {
    std::vector<const Json*> stack{&value};
    bool finite = true;
    while (!stack.empty() && finite) {
      const Json* v = stack.back();
      stack.pop_back();
      if (v->is_number_float()) finite = std::isfinite(v->get<double>());
      else if (v->is_structured())
        for (const Json& c : *v) stack.push_back(&c);
    }
    if (!finite) bad.push_back(key);
  }
  if (!bad.empty()) {
    std::string keys;
    for (const std::string& k : bad) keys += (keys.empty() ? "" : ", ") + k;
    throw NumericalError(
        NumericalError::Kind::NotFinite,
        "the element's " + keys + " overflowed to Inf or NaN for these sizes and coordinates (a, b, t = " +
            formatNumber(size.a) + ", " + formatNumber(size.b) + ", " + formatNumber(size.t) + "): rescale the units");
  }
  return out;
}

}  // namespace ancf
