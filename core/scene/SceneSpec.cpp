// Scene format version 1: the rules, the validator, the defaults and the generated reference.
#include "SceneSpec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "Errors.hpp"
#include "Format.hpp"

namespace ancf {

namespace {

using T = SpecRule::Type;

struct RuleBuilder {
  std::vector<SpecRule> rules;
  SpecRule& add(std::string path, T type, std::string doc) {
    if (rules.size() == rules.capacity()) throw std::logic_error("RuleBuilder: reserve more rules");
    SpecRule r;
    r.path = std::move(path);
    r.type = type;
    r.doc = std::move(doc);
    rules.push_back(std::move(r));
    return rules.back();
  }
  SpecRule& positive(std::string path, std::string doc) {
    SpecRule& r = add(std::move(path), T::Number, std::move(doc));
    r.min = 0;
    r.minExclusive = true;
    return r;
  }
  void append(const std::vector<SpecRule>& more) {
    for (const SpecRule& r : more) add(r.path, r.type, r.doc) = r;
  }
  void timeFunction(const std::string& p, const std::string& what) {
    add(p, T::Object, what + " A function of time f(t) with exact derivatives.");
    auto& k = add(p + ".kind", T::String,
                  "`constant`: f = value; `linear`: f = value + rate t; `ramp`: rises smoothly "
                  "(3s² − 2s³, s = t/duration) from 0 to `to`, then stays; `sine`: f = amplitude "
                  "sin(2π frequency t + phase).");
    k.required = true;
    k.choices = {"constant", "linear", "ramp", "sine"};
    auto& v = add(p + ".value", T::Number, "Value of `constant`, or of `linear` at t = 0.");
    v.defaultValue = 0.0;
    v.when = {"constant", "linear"};
    auto& r = add(p + ".rate", T::Number, "Slope of `linear` [unit/s].");
    r.required = true;
    r.when = {"linear"};
    auto& to = add(p + ".to", T::Number, "Final value of `ramp`.");
    to.defaultValue = 1.0;
    to.when = {"ramp"};
    auto& d = positive(p + ".duration", "Rise time of `ramp` [s].");
    d.required = true;
    d.when = {"ramp"};
    auto& am = add(p + ".amplitude", T::Number, "Amplitude of `sine`.");
    am.required = true;
    am.when = {"sine"};
    auto& f = add(p + ".frequency", T::Number, "Frequency of `sine` [Hz].");
    f.required = true;
    f.min = 0;
    f.when = {"sine"};
    auto& ph = add(p + ".phase", T::Number, "Phase of `sine` [rad].");
    ph.defaultValue = 0.0;
    ph.when = {"sine"};
  }
};

}  // namespace

MaterialLaw materialLaw(const Json& material) {
  return material.contains("law") && material["law"] == "svk-decoupled-thickness" ? MaterialLaw::SvkDecoupledThickness
                                                                                   : MaterialLaw::Svk;
}

std::vector<SpecRule> materialRules(const std::string& prefix, const std::string& objectDoc, bool required) {
  RuleBuilder b;
  b.rules.reserve(5);
  auto& obj = b.add(prefix, T::Object, objectDoc);
  obj.required = required;
  b.positive(prefix + ".E", "Young's modulus [Pa].").required = true;
  auto& nu = b.add(prefix + ".nu", T::Number, "Poisson's ratio, 0 ≤ ν < 0.5.");
  nu.required = true;
  nu.min = 0;
  nu.max = 0.5;
  nu.maxExclusive = true;  // ν = 0.5 makes λ infinite
  b.positive(prefix + ".rho", "Mass density [kg/m³].").required = true;
  auto& law = b.add(prefix + ".law", T::String,
                    "`svk`: the paper's 3-D St. Venant–Kirchhoff law (bending too stiff by (1 − ν)²/(1 − 2ν) from Poisson "
                    "thickness locking, 1.225 at ν = 0.3); `svk-decoupled-thickness`: the remedy, plane stress for the in-plane "
                    "strains, E ε_nn without Poisson coupling for the normal strain, μ for the transverse shears, in the frame of "
                    "the reference mid-surface (Kirchhoff's bending stiffness; equal to `svk` at ν = 0).");
  law.defaultValue = "svk";
  law.choices = {"svk", "svk-decoupled-thickness"};
  return b.rules;
}

std::vector<SpecRule> quadratureRules(const std::string& prefix) {
  RuleBuilder b;
  b.rules.reserve(3);
  b.add(prefix, T::Object, "Gauss orders of the elastic terms (the mass matrix is always exact).").defaultValue = Json::object();
  auto& qi = b.add(prefix + ".in_plane", T::Integer, "Points per in-plane direction, 2 to 10 (Chrono: 4).");
  qi.defaultValue = 5;
  qi.min = 2;
  qi.max = 10;
  auto& qt = b.add(prefix + ".thickness", T::Integer, "Points through the thickness, 2 to 5 (Chrono: 2).");
  qt.defaultValue = 3;
  qt.min = 2;
  qt.max = 5;
  return b.rules;
}

const Json& kinematicMaterial() {
  static const Json m = {{"E", 1.0}, {"nu", 0.0}, {"rho", 1.0}};
  return m;
}

namespace {

std::vector<SpecRule> makeRules() {
  RuleBuilder b;
  b.rules.reserve(512);  // references returned by add() stay valid
  auto& ver = b.add("version", T::Integer, "Scene format version; must be 1.");
  ver.required = true;
  ver.min = 1;
  ver.max = 1;
  b.add("name", T::String, "Short name of the scene, for annotations and summaries.").defaultValue = "";
  b.add("description", T::String, "What the scene models, and its source.").defaultValue = "";

  b.add("mesh", T::Object, "The plate mesh.").required = true;
  auto& mk = b.add("mesh.kind", T::String,
                   "`grid`: a flat nx × ny grid in the x–y plane (numbered as in docs/element.md#grid-meshes); `nodes`: explicit nodes and elements.");
  mk.required = true;
  mk.choices = {"grid", "nodes"};
  auto& nx = b.add("mesh.nx", T::Integer, "Number of elements along x.");
  auto& ny = b.add("mesh.ny", T::Integer, "Number of elements along y.");
  for (SpecRule* r : {&nx, &ny}) { r->required = true; r->min = 1; r->when = {"grid"}; }
  auto& lx = b.positive("mesh.Lx", "Plate length along x [m].");
  auto& ly = b.positive("mesh.Ly", "Plate length along y [m].");
  for (SpecRule* r : {&lx, &ly}) { r->required = true; r->when = {"grid"}; }
  b.positive("mesh.thickness", "Plate thickness t [m]; for `nodes`, of each element that gives none.").required = true;
  auto& og = b.add("mesh.origin", T::NumberArray, "Reference position of grid node 0 [m].");
  og.length = 3;
  og.defaultValue = Json::array({0.0, 0.0, 0.0});
  og.when = {"grid"};
  auto& nd = b.add("mesh.nodes", T::NumberRows,
                   "Reference coordinates of each node, 12 numbers [r, r_x, r_y, r_z] (r in m, gradients dimensionless).");
  nd.required = true;
  nd.length = 12;
  nd.when = {"nodes"};
  auto& el = b.add("mesh.elements", T::ObjectArray, "Elements, each with nodes A, B, C, D counter-clockwise and its size.");
  el.required = true;
  el.when = {"nodes"};
  auto& en = b.add("mesh.elements[].nodes", T::IntArray, "Node ids of A, B, C, D (zero-based).");
  en.required = true;
  en.length = 4;
  en.min = 0;
  b.positive("mesh.elements[].a", "Element length along x, ξ = x/a [m].").required = true;
  b.positive("mesh.elements[].b", "Element length along y, η = y/b [m].").required = true;
  b.positive("mesh.elements[].thickness", "Element thickness [m]; default mesh.thickness.");

  const Json& km = kinematicMaterial();
  b.append(materialRules("material", "Isotropic St. Venant–Kirchhoff material; required unless analysis.kind is `kinematic` "
                                     "(where strain and stress fields then use E = " + formatNumber(km["E"].get<double>()) + " Pa, ν = " +
                                     formatNumber(km["nu"].get<double>()) + ", ρ = " + formatNumber(km["rho"].get<double>()) + ").",
                         false));
  b.append(quadratureRules("quadrature"));

  b.add("initial", T::Object, "Initial state where it differs from the reference at rest.").defaultValue = Json::object();
  b.add("initial.nodes", T::ObjectArray, "Per-node initial coordinates and velocities.").defaultValue = Json::array();
  auto& inn = b.add("initial.nodes[].node", T::Integer, "Node id.");
  inn.required = true;
  inn.min = 0;
  b.add("initial.nodes[].e", T::NumberArray, "12 initial coordinates of the node (replace its reference values at t = 0).").length = 12;
  b.add("initial.nodes[].v", T::NumberArray, "12 initial velocities of the node.").length = 12;
  b.add("initial.velocity", T::NumberArray, "Uniform initial translational velocity of every node [m/s].").length = 3;

  b.add("constraints", T::ObjectArray, "Fixed or prescribed coordinates, eliminated exactly (no penalty).").defaultValue = Json::array();
  b.add("constraints[].nodes", T::IntArray, "Node ids the constraint applies to (or use `where`).").min = 0;
  b.add("constraints[].where", T::Object, "Select every node whose reference r matches all the given components.");
  b.add("constraints[].where.x", T::Number, "Reference x of the selected nodes [m] (tolerance 1e-9 of the mesh size).");
  b.add("constraints[].where.y", T::Number, "Reference y of the selected nodes [m].");
  b.add("constraints[].where.z", T::Number, "Reference z of the selected nodes [m].");
  auto& ct = b.add("constraints[].type", T::String,
                   "Shorthand for `fix`: `spherical` fixes r (a spherical joint); `clamp` fixes r, r_x, r_y; `clamp_normal` fixes all 12.");
  ct.choices = {"spherical", "clamp", "clamp_normal"};
  auto& cf = b.add("constraints[].fix", T::StringArray,
                   "Coordinates to fix: whole vectors `r`, `r_x`, `r_y`, `r_z`, or components such as `r.z`, `r_x.y`.");
  cf.choices = {"r", "r_x", "r_y", "r_z", "r.x", "r.y", "r.z", "r_x.x", "r_x.y", "r_x.z",
                "r_y.x", "r_y.y", "r_y.z", "r_z.x", "r_z.y", "r_z.z"};
  b.timeFunction("constraints[].motion", "Prescribed offset from the initial value, the same for every fixed coordinate.");

  b.add("loads", T::ObjectArray, "External loads.").defaultValue = Json::array();
  auto& lk = b.add("loads[].kind", T::String,
                   "`gravity`: body force ρ g (exact); `point`: force at a material point; `line`: force per reference length along an element edge; `pressure`: on the mid-surface; "
                   "`moment`: bending moment per reference length along an element edge, about a fixed axis, working on the rotation of the fibre r_z (docs/verification.md).");
  lk.required = true;
  lk.choices = {"gravity", "point", "line", "pressure", "moment"};
  auto& lg = b.add("loads[].g", T::NumberArray, "Gravitational acceleration [m/s²].");
  lg.length = 3;
  lg.required = true;
  lg.when = {"gravity"};
  auto& lf = b.add("loads[].force", T::NumberArray, "Force [N] (`point`) or force per unit reference length [N/m] (`line`).");
  lf.length = 3;
  lf.required = true;
  lf.when = {"point", "line"};
  auto& lm = b.add("loads[].moment", T::NumberArray,
                   "Moment vector per unit reference length of the edge [N·m/m] (`moment`): its direction is the fixed axis, "
                   "right-handed (a moment along −y bends +x towards +z).");
  lm.length = 3;
  lm.required = true;
  lm.when = {"moment"};
  auto& le = b.add("loads[].element", T::Integer, "Element of the edge (`line`, `moment`, with edge; or give where), or of the material point (`point`, with xi and eta).");
  le.min = 0;
  le.when = {"point", "line", "moment"};
  auto& lxi = b.add("loads[].xi", T::Number, "Material point of `point`: ξ ∈ [0, 1] in `element`.");
  auto& leta = b.add("loads[].eta", T::Number, "Material point of `point`: η ∈ [0, 1] in `element`.");
  for (SpecRule* r : {&lxi, &leta}) {
    r->min = 0;
    r->max = 1;
    r->when = {"point"};
  }
  auto& lnode = b.add("loads[].node", T::Integer, "Node that `point` acts on, instead of element, xi, eta.");
  lnode.min = 0;
  lnode.when = {"point"};
  auto& ed = b.add("loads[].edge", T::String, "Edge: `AB` (η = 0), `BC` (ξ = 1), `CD` (η = 1), `DA` (ξ = 0).");
  ed.choices = {"AB", "BC", "CD", "DA"};
  ed.when = {"line", "moment"};
  auto& lw = b.add("loads[].where", T::Object, "`line`, `moment` instead of element and edge: every element edge whose two end nodes have these reference coordinates (each edge once), so that the load stays on its line when the mesh changes.");
  lw.when = {"line", "moment"};
  b.add("loads[].where.x", T::Number, "Reference x of the loaded edges' nodes [m] (tolerance 1e-9 of the mesh size).");
  b.add("loads[].where.y", T::Number, "Reference y of the loaded edges' nodes [m].");
  b.add("loads[].where.z", T::Number, "Reference z of the loaded edges' nodes [m].");
  auto& lp = b.add("loads[].pressure", T::Number, "Pressure [Pa], positive along the normal r_x × r_y.");
  lp.required = true;
  lp.when = {"pressure"};
  auto& lfo = b.add("loads[].follower", T::Bool, "The pressure follows the deformed normal (with its load stiffness) instead of the reference one.");
  lfo.defaultValue = false;
  lfo.when = {"pressure"};
  auto& lel = b.add("loads[].elements", T::IntArray, "Loaded elements; default all.");
  lel.min = 0;
  lel.when = {"pressure"};
  b.timeFunction("loads[].scale", "Load multiplier in time (dynamics) or in pseudo-time τ ∈ [0, 1] (statics); absent: 1 in dynamics, τ in statics.");

  b.add("damping", T::Object, "Rayleigh damping Q_d = α M ė + β K(e) ė.").defaultValue = Json::object();
  auto& dm = b.add("damping.mass", T::Number, "α [1/s].");
  dm.defaultValue = 0.0;
  dm.min = 0;
  auto& ds = b.add("damping.stiffness", T::Number, "β [s].");
  ds.defaultValue = 0.0;
  ds.min = 0;

  b.add("analysis", T::Object, "What to compute.").required = true;
  auto& ak = b.add("analysis.kind", T::String,
                   "`kinematic`: evaluate the given shape only (no material, no solve); `static`: Newton–Raphson with load stepping; "
                   "`explicit`: central differences with the mass matrix factorized once; `implicit`: generalized-α or HHT with Newton.");
  ak.required = true;
  ak.choices = {"kinematic", "static", "explicit", "implicit"};
  auto& te = b.positive("analysis.t_end", "End time [s].");
  te.required = true;
  te.when = {"explicit", "implicit"};
  auto& dt = b.positive("analysis.dt", "Time step [s] (the initial step when `adaptive`).");
  dt.required = true;
  dt.when = {"explicit", "implicit"};
  auto& st = b.add("analysis.steps", T::Integer, "Load steps from τ = 0 to 1.");
  st.defaultValue = 10;
  st.min = 1;
  st.when = {"static"};
  auto& mc = b.add("analysis.max_cutbacks", T::Integer, "Halvings of a load step that does not converge, before giving up.");
  mc.defaultValue = 8;
  mc.min = 0;
  mc.when = {"static"};
  auto& ls = b.add("analysis.line_search", T::Bool, "Line search on the energy slope Δ·R(e + αΔ) (Illinois secant, at most 6 trials).");
  ls.defaultValue = true;
  ls.when = {"static"};
  auto& sc = b.add("analysis.scheme", T::String, "`generalized_alpha` (Chung–Hulbert, set by rho_inf) or `hht` (set by alpha).");
  sc.defaultValue = "generalized_alpha";
  sc.choices = {"generalized_alpha", "hht"};
  sc.when = {"implicit"};
  auto& ri = b.add("analysis.rho_inf", T::Number, "Spectral radius at infinite frequency, 0 to 1 (1: no numerical damping).");
  ri.defaultValue = 0.8;
  ri.min = 0;
  ri.max = 1;
  ri.when = {"implicit"};
  auto& al = b.add("analysis.alpha", T::Number, "HHT α, −1/3 to 0 (0: trapezoidal rule, no numerical damping).");
  al.defaultValue = -0.1;
  al.min = -1.0 / 3.0;
  al.max = 0;
  al.when = {"implicit"};
  auto& nt = b.positive("analysis.newton_tol", "Relative residual at which Newton stops.");
  nt.defaultValue = 1e-8;
  nt.when = {"static", "implicit"};
  auto& ni = b.add("analysis.newton_max_iter", T::Integer, "Newton iterations per step before the step fails.");
  ni.defaultValue = 20;
  ni.min = 1;
  ni.when = {"static", "implicit"};
  auto& jac = b.add("analysis.jacobian", T::String,
                    "`fresh`: full Newton, the tangent assembled and factorized every iteration; `reuse`: modified Newton, the factorized "
                    "matrix kept across iterations and steps while it divides the residual by 10 each iteration (refreshed where it does "
                    "not, or the step length changes): far fewer tangents, the same converged solution.");
  jac.defaultValue = "fresh";
  jac.choices = {"fresh", "reuse"};
  jac.when = {"implicit"};
  auto& ad = b.add("analysis.adaptive", T::Bool, "Variable step with local error control (implicit only).");
  ad.defaultValue = false;
  ad.when = {"implicit"};
  auto& et = b.positive("analysis.error_tol", "Local error tolerance of the adaptive step: positions relative to the mesh size, gradients absolute.");
  et.defaultValue = 1e-5;
  et.when = {"implicit"};
  auto& dmn = b.positive("analysis.dt_min", "Smallest step of the adaptive scheme [s]; default dt/1e4.");
  dmn.when = {"implicit"};
  auto& dmx = b.positive("analysis.dt_max", "Largest step of the adaptive scheme [s]; default the output interval.");
  dmx.when = {"implicit"};
  auto& sb = b.add("analysis.stability", T::String,
                   "What to do when dt exceeds the estimated stable step 2/ω_max: `refuse`, `warn`, or `off` (no estimate).");
  sb.defaultValue = "refuse";
  sb.choices = {"refuse", "warn", "off"};
  sb.when = {"explicit"};
  auto& lsv = b.add("analysis.linear_solver", T::String,
                   "Factorization of the symmetric Newton matrix: `cholmod` (SuiteSparse's supernodal Cholesky) or `eigen` (Eigen's simplicial LDLᵀ); either falls back to LDLᵀ, then LU, where the matrix is not positive definite.");
  lsv.defaultValue = "cholmod";
  lsv.choices = {"cholmod", "eigen"};
  lsv.when = {"static", "implicit"};
  auto& ss = b.add("analysis.stable_step", T::String,
                   "How the stable step is estimated: `bound` (the largest element eigenvalue, a safe bound; the power iteration only where dt exceeds 80% of it) or `power` (always the global power iteration, sharper and slower).");
  ss.defaultValue = "bound";
  ss.choices = {"bound", "power"};
  ss.when = {"explicit"};
  auto& eb = b.add("analysis.energy_bound", T::Number,
                   "Stop when the total energy (kinetic + strain + gravity − work in + dissipated) grows past its start by this fraction of the energy scale; 0: no check.");
  eb.defaultValue = 0.05;
  eb.min = 0;
  eb.when = {"explicit", "implicit"};
  auto& inv = b.add("analysis.inversion", T::String,
                    "What to do where det F ≤ 0 at a quadrature point (the element turned inside out there): `stop` the run, "
                    "or `warn` and go on (St. Venant–Kirchhoff stays defined under strong compression, its known weakness), "
                    "reporting the first inversion in summary.json and the inverted points of each output row in energy.csv.");
  inv.defaultValue = "stop";
  inv.choices = {"stop", "warn"};
  inv.when = {"static", "explicit", "implicit"};

  b.add("output", T::Object, "What to write.").defaultValue = Json::object();
  auto& oi = b.positive("output.interval", "Time between output rows [s]; default t_end/200 (dynamics).");
  (void)oi;
  b.add("output.points", T::ObjectArray, "Material points to track in points.csv.").defaultValue = Json::array();
  b.add("output.points[].name", T::String, "Column prefix: NAME_x, NAME_y, NAME_z.").required = true;
  auto& pe = b.add("output.points[].element", T::Integer, "Element of the point (with xi and eta; or give at).");
  pe.min = 0;
  for (const char* k : {"output.points[].xi", "output.points[].eta"}) {
    auto& r = b.add(k, T::Number, "Element coordinate in [0, 1].");
    r.min = 0;
    r.max = 1;
  }
  auto& pat = b.add("output.points[].at", T::NumberArray, "Reference position [x, y, z] of the point on the mid-surface [m], instead of element, xi and eta: the point stays where it is when the mesh changes (found within 1e-6 of the element size).");
  pat.length = 3;
  auto& pz = b.add("output.points[].zeta", T::Number, "Thickness coordinate in [−½, ½] (0: mid-surface).");
  pz.defaultValue = 0.0;
  pz.min = -0.5;
  pz.max = 0.5;
  b.add("output.profile", T::Object, "A line of the mid-surface along which `ancf run --plots` draws the gradients, their norms and dot products, and E, F, G (the paper's Figs. 3–5, 11–13).");
  b.add("output.profile.element", T::Integer, "Element of the line (or give `elements`).").min = 0;
  b.add("output.profile.elements", T::IntArray, "Elements the line runs through, in order, each from ξ (or η) = 0 to 1: a line across the plate, like line I of the paper's Fig. 6.").min = 0;
  auto& pfa = b.add("output.profile.along", T::String, "`xi`: ξ from 0 to 1 at η = `at`; `eta`: η from 0 to 1 at ξ = `at`.");
  pfa.defaultValue = "xi";
  pfa.choices = {"xi", "eta"};
  auto& pfat = b.add("output.profile.at", T::Number, "The fixed coordinate of the line.");
  pfat.defaultValue = 0.5;
  pfat.min = 0;
  pfat.max = 1;
  auto& pft = b.add("output.profile.time", T::Number, "Time of the profile [s]: the output step nearest to it; default the last.");
  pft.min = 0;
  auto& oz = b.add("output.zeta", T::Number, "Thickness coordinate ζ at which the strain and von Mises fields of the sampled surface are evaluated (−½ bottom, 0 mid-surface, ½ top).");
  oz.defaultValue = 0.0;
  oz.min = -0.5;
  oz.max = 0.5;
  auto& os = b.add("output.sampling", T::Integer, "Samples per element edge of the mid-surface fields (render and VTK export).");
  os.defaultValue = 9;
  os.min = 2;
  os.max = 64;
  return b.rules;
}

// ---- paths -------------------------------------------------------------------------------

/// "loads[2].force" → rule path "loads[].force".
std::string rulePathOf(const std::string& concrete) {
  std::string out;
  for (size_t i = 0; i < concrete.size(); ++i) {
    if (concrete[i] == '[') {
      out += "[]";
      while (i < concrete.size() && concrete[i] != ']') ++i;
    } else {
      out += concrete[i];
    }
  }
  return out;
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* typeName(T t) {
  switch (t) {
    case T::Object: return "an object";
    case T::ObjectArray: return "an array of objects";
    case T::Number: return "a number";
    case T::Integer: return "an integer";
    case T::String: return "a string";
    case T::Bool: return "true or false";
    case T::NumberArray: return "an array of numbers";
    case T::IntArray: return "an array of integers";
    case T::StringArray: return "an array of strings";
    case T::NumberRows: return "an array of arrays of numbers";
  }
  return "?";
}

std::string show(const Json& j) {
  std::string s = j.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string rangeText(const SpecRule& r) {
  const bool hasMin = r.min > -1e299, hasMax = r.max < 1e299;
  if (hasMin && hasMax)
    return std::string("in ") + (r.minExclusive ? "(" : "[") + formatNumber(r.min) + ", " + formatNumber(r.max) +
           (r.maxExclusive ? ")" : "]");
  if (hasMin) return (r.minExclusive ? "> " : "≥ ") + formatNumber(r.min);
  if (hasMax) return (r.maxExclusive ? "< " : "≤ ") + formatNumber(r.max);
  return "";
}

bool inRange(const SpecRule& r, double v) {
  if (r.minExclusive ? !(v > r.min) : !(v >= r.min)) return false;
  return r.maxExclusive ? v < r.max : v <= r.max;
}

bool isInteger(const Json& j) {
  if (j.is_number_integer()) return true;
  if (j.is_number_float()) {
    const double d = j.get<double>();
    return std::isfinite(d) && std::floor(d) == d;
  }
  return false;
}

std::string quoted(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + ("\"" + v[i] + "\"");
  return s;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& options) {
  std::string best;
  int bestD = 1 << 30;
  for (const std::string& o : options) {
    const int d = editDistance(word, o);
    if (d < bestD) {
      bestD = d;
      best = o;
    }
  }
  if (!best.empty() && bestD <= std::max<int>(2, static_cast<int>(word.size()) / 3))
    return "; did you mean \"" + best + "\"?";
  return "";
}

class Validator {
 public:
  explicit Validator(const std::vector<SpecRule>& rules) : rules_(rules) {}
  std::vector<SceneIssue> issues;

  void checkObject(const Json& obj, const std::string& path) {
    const std::string rp = rulePathOf(path);
    std::string kind;
    if (obj.contains("kind") && obj["kind"].is_string()) kind = obj["kind"].get<std::string>();
    std::vector<const SpecRule*> children;
    for (const SpecRule& r : rules_)
      if (parentOf(r.path) == rp) children.push_back(&r);
    // An invalid kind is reported once; the keys that depend on it are not judged then.
    bool kindKnown = true;
    for (const SpecRule* r : children)
      if (leafOf(r->path) == "kind" && !r->choices.empty() &&
          std::find(r->choices.begin(), r->choices.end(), kind) == r->choices.end())
        kindKnown = false;
    auto applies = [&](const SpecRule& r) { return !kindKnown ? true : Validator::applies(r, kind); };
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string key = it.key();
      const SpecRule* rule = nullptr;
      for (const SpecRule* r : children)
        if (leafOf(r->path) == key) rule = r;
      const std::string cp = join(path, key);
      if (!rule) {
        std::vector<std::string> names;
        for (const SpecRule* r : children)
          if (applies(*r)) names.push_back(leafOf(r->path));
        issues.push_back({cp, "unknown key" + suggestion(key, names)});
        continue;
      }
      if (!applies(*rule)) {
        issues.push_back({cp, "applies only when " + join(path, "kind") + " is " + quoted(rule->when) +
                                  ", not \"" + kind + "\""});
        continue;
      }
      checkValue(*rule, it.value(), cp);
    }
    for (const SpecRule* r : children)
      if (r->required && (r->when.empty() || kindKnown) && applies(*r) && !obj.contains(leafOf(r->path)))
        issues.push_back({join(path, leafOf(r->path)), "required key is missing (" + r->doc + ")"});
  }

  static std::string parentOf(const std::string& p) {
    const size_t dot = p.rfind('.');
    return dot == std::string::npos ? "" : p.substr(0, dot);
  }
  static std::string leafOf(const std::string& p) {
    const size_t dot = p.rfind('.');
    return dot == std::string::npos ? p : p.substr(dot + 1);
  }
  static bool applies(const SpecRule& r, const std::string& kind) {
    return r.when.empty() || std::find(r.when.begin(), r.when.end(), kind) != r.when.end();
  }

 private:
  const std::vector<SpecRule>& rules_;
  void bad(const std::string& path, const SpecRule& r, const Json& v, const std::string& extra = "") {
    std::string expected = typeName(r.type);
    const std::string rng = rangeText(r);
    if (!rng.empty() && (r.type == T::Number || r.type == T::Integer)) expected += " " + rng;
    if (!extra.empty()) expected = extra;
    issues.push_back({path, "expected " + expected + ", got " + show(v)});
  }

  void checkNumber(const SpecRule& r, const Json& v, const std::string& path, bool integer) {
    // Ids and counts are read as int: anything outside that range would wrap (2^32 + 3 read as 3).
    if (integer && isInteger(v) &&
        !(v.get<double>() >= std::numeric_limits<int>::min() && v.get<double>() <= std::numeric_limits<int>::max()))
      return (void)issues.push_back({path, "expected an integer from " + std::to_string(std::numeric_limits<int>::min()) +
                                               " to " + std::to_string(std::numeric_limits<int>::max()) + ", got " + show(v)});
    if (!v.is_number() || (integer && !isInteger(v)) || !std::isfinite(v.get<double>()) ||
        !inRange(r, v.get<double>()))
      bad(path, r, v, std::string(integer ? "an integer" : "a number") +
                          (rangeText(r).empty() ? "" : " " + rangeText(r)));
  }

  void checkValue(const SpecRule& r, const Json& v, const std::string& path) {
    switch (r.type) {
      case T::Object:
        if (!v.is_object()) return bad(path, r, v);
        return checkObject(v, path);
      case T::ObjectArray:
        if (!v.is_array()) return bad(path, r, v);
        for (size_t i = 0; i < v.size(); ++i) {
          const std::string ip = path + "[" + std::to_string(i) + "]";
          if (!v[i].is_object()) issues.push_back({ip, "expected an object, got " + show(v[i])});
          else checkObject(v[i], ip);
        }
        return;
      case T::Number: return checkNumber(r, v, path, false);
      case T::Integer: return checkNumber(r, v, path, true);
      case T::Bool:
        if (!v.is_boolean()) bad(path, r, v);
        return;
      case T::String:
        if (!v.is_string()) return bad(path, r, v);
        if (!r.choices.empty() &&
            std::find(r.choices.begin(), r.choices.end(), v.get<std::string>()) == r.choices.end())
          issues.push_back({path, "expected one of " + quoted(r.choices) + ", got " + show(v) +
                                      suggestion(v.get<std::string>(), r.choices)});
        return;
      case T::StringArray:
        if (!v.is_array()) return bad(path, r, v);
        for (size_t i = 0; i < v.size(); ++i) {
          const std::string ip = path + "[" + std::to_string(i) + "]";
          if (!v[i].is_string()) {
            issues.push_back({ip, "expected a string, got " + show(v[i])});
          } else if (!r.choices.empty() && std::find(r.choices.begin(), r.choices.end(),
                                                     v[i].get<std::string>()) == r.choices.end()) {
            issues.push_back({ip, "expected one of " + quoted(r.choices) + ", got " + show(v[i]) +
                                      suggestion(v[i].get<std::string>(), r.choices)});
          }
        }
        return;
      case T::NumberArray:
      case T::IntArray: {
        const bool integer = r.type == T::IntArray;
        if (!v.is_array()) return bad(path, r, v);
        if (r.length && static_cast<int>(v.size()) != r.length)
          return bad(path, r, v, std::to_string(r.length) + (integer ? " integers" : " numbers"));
        for (size_t i = 0; i < v.size(); ++i) {
          SpecRule item = r;
          checkNumber(item, v[i], path + "[" + std::to_string(i) + "]", integer);
        }
        return;
      }
      case T::NumberRows:
        if (!v.is_array()) return bad(path, r, v);
        for (size_t i = 0; i < v.size(); ++i) {
          const std::string ip = path + "[" + std::to_string(i) + "]";
          if (!v[i].is_array() || (r.length && static_cast<int>(v[i].size()) != r.length)) {
            issues.push_back({ip, "expected " + std::to_string(r.length) + " numbers, got " + show(v[i])});
            continue;
          }
          for (size_t k = 0; k < v[i].size(); ++k)
            if (!v[i][k].is_number() || !std::isfinite(v[i][k].get<double>()))
              issues.push_back({ip + "[" + std::to_string(k) + "]", "expected a number, got " + show(v[i][k])});
        }
        return;
    }
  }
};

void fillDefaults(const std::vector<SpecRule>& rules, Json& obj, const std::string& path) {
  const std::string rp = rulePathOf(path);
  std::string kind;
  if (obj.contains("kind") && obj["kind"].is_string()) kind = obj["kind"].get<std::string>();
  for (const SpecRule& r : rules) {
    if (Validator::parentOf(r.path) != rp || !Validator::applies(r, kind)) continue;
    const std::string key = Validator::leafOf(r.path);
    if (!obj.contains(key) && !r.defaultValue.is_null()) obj[key] = r.defaultValue;
    if (!obj.contains(key)) continue;
    if (r.type == T::Object && obj[key].is_object()) fillDefaults(rules, obj[key], join(path, key));
    if (r.type == T::ObjectArray && obj[key].is_array())
      for (size_t i = 0; i < obj[key].size(); ++i)
        fillDefaults(rules, obj[key][i], join(path, key) + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

const std::vector<SpecRule>& sceneRules() {
  static const std::vector<SpecRule> rules = makeRules();
  return rules;
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1,
                         prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<SceneIssue> validateAgainst(const std::vector<SpecRule>& rules, const Json& doc) {
  Validator v(rules);
  if (!doc.is_object()) return {{"", "expected a JSON object at the top level"}};
  v.checkObject(doc, "");
  return v.issues;
}

Json withDefaultsAgainst(const std::vector<SpecRule>& rules, const Json& doc) {
  Json out = doc;
  fillDefaults(rules, out, "");
  return out;
}

std::vector<SceneIssue> validateScene(const Json& scene) { return validateAgainst(sceneRules(), scene); }

Json withDefaults(const Json& scene) { return withDefaultsAgainst(sceneRules(), scene); }

std::string sceneFormatMarkdown() {
  std::ostringstream os;
  os << "# Scene format, version 1\n\n"
        "Generated from `core/scene/SceneSpec.cpp` by `ancf schema`; a test keeps this page identical to the rules.\n"
        "SI units throughout. Paths use `.` between keys and `[]` for the items of an array; `--set` takes\n"
        "the same paths with an index, e.g. `--set analysis.dt=5e-4` or `--set loads[0].g=[0,0,-1.62]`.\n"
        "A key marked *when kind = …* is allowed only where the `kind` beside it has one of those values.\n\n"
        "| path | type | required | default | range / values | meaning |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  for (const SpecRule& r : sceneRules()) {
    std::string type = typeName(r.type);
    if (r.length) type += " (" + std::to_string(r.length) + ")";
    std::string range = r.choices.empty() ? rangeText(r) : quoted(r.choices);
    std::string doc = r.doc;
    if (!r.when.empty()) doc += " *when kind = " + quoted(r.when) + "*";
    os << "| `" << r.path << "` | " << type << " | " << (r.required ? "yes" : "") << " | "
       << (r.defaultValue.is_null() ? "" : "`" + r.defaultValue.dump() + "`") << " | " << range
       << " | " << doc << " |\n";
  }
  return os.str();
}

void applyOverride(Json& scene, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set expects path=value, got \"" + assignment + "\"");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::out_of_range&) {
    throw SceneError("--set " + path + ": the number " + text + " is too large for a double");
  } catch (const Json::parse_error&) {
    value = text;
  }
  // The path is key(.key | .index | [index])*, keys of letters, digits and _.
  {
    auto keyChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    size_t i = 0;
    bool ok = !path.empty() && keyChar(path[0]);
    while (ok && i < path.size()) {
      if (keyChar(path[i])) {
        while (i < path.size() && keyChar(path[i])) ++i;
      } else if (path[i] == '.') {
        ok = i + 1 < path.size() && keyChar(path[i + 1]);
        ++i;
      } else if (path[i] == '[') {
        const size_t close = path.find(']', i);
        ok = close != std::string::npos && close > i + 1 &&
             path.find_first_not_of("0123456789", i + 1) == close &&
             (close + 1 == path.size() || path[close + 1] == '.' || path[close + 1] == '[');
        i = close + 1;
      } else {
        ok = false;
      }
    }
    if (!ok)
      throw SceneError("--set " + path + ": not a path; write keys with dots and indices in brackets, e.g. loads[0].g");
  }
  // Split "a.b[2].c" or "a.b.2.c" into tokens.
  std::vector<std::string> tokens;
  std::string cur;
  for (char c : path) {
    if (c == '.' || c == '[' || c == ']') {
      if (!cur.empty()) tokens.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) tokens.push_back(cur);
  Json* node = &scene;
  std::string walked;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    const bool last = i + 1 == tokens.size();
    if (node->is_array()) {
      if (t.find_first_not_of("0123456789") != std::string::npos)
        throw SceneError("--set " + path + ": " + walked + " is an array; expected an index, got \"" + t + "\"");
      const size_t idx = t.size() > 9 ? node->size() : std::stoul(t);  // 10+ digits: no such item
      if (idx >= node->size())
        throw SceneError("--set " + path + ": " + walked + " has " + std::to_string(node->size()) +
                         " items, so index " + t + " does not exist");
      node = &(*node)[idx];
      walked += "[" + t + "]";
    } else {
      if (!node->is_object())
        throw SceneError("--set " + path + ": " + walked + " is not an object");
      if (!last && !node->contains(t)) (*node)[t] = Json::object();
      node = &(*node)[t];
      walked = walked.empty() ? t : walked + "." + t;
    }
  }
  if (value.is_null()) {
    // "--set path=null" removes the key (e.g. a setting of another analysis kind).
    Json* parent = &scene;
    for (size_t i = 0; i + 1 < tokens.size(); ++i)
      parent = parent->is_array() ? &(*parent)[std::stoul(tokens[i])] : &(*parent)[tokens[i]];
    if (parent->is_object()) {
      parent->erase(tokens.back());
      return;
    }
  }
  *node = value;
}

SceneLoadError::SceneLoadError(const std::string& source, std::vector<SceneIssue> list)
    : SceneError([&] {
        std::string s = source + ": " + std::to_string(list.size()) +
                        (list.size() == 1 ? " problem" : " problems");
        for (const SceneIssue& i : list) s += "\n  " + i.str();
        return s;
      }()),
      issues(std::move(list)) {}

}  // namespace ancf
