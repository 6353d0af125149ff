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
#include "Multibody.hpp"
#include "Scene.hpp"

namespace ancf {

namespace {

using T = SpecRule::Type;

/// The rule lists one after the other.
std::vector<SpecRule> concat(std::initializer_list<std::vector<SpecRule>> parts) {
  std::vector<SpecRule> out;
  for (const std::vector<SpecRule>& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

MaterialLaw materialLaw(const Json& material) {
  return material.contains("law") ? valueOf(kMaterialLaws, material["law"].get<std::string>()) : MaterialLaw::Svk;
}

// The rule tables: one row per JSON path {path, type, required, default, range, length,
// choices, when (the kinds it applies to), doc}, in the order of docs/scene-format.md.

std::vector<SpecRule> materialRules(const std::string& prefix, const std::string& objectDoc, bool required) {
  return {
      {.path = prefix, .type = T::Object, .required = required, .doc = objectDoc},
      {.path = prefix + ".E", .type = T::Number, .required = true, .min = 0, .minExclusive = true, .doc = "Young's modulus [Pa]."},
      // ν = 0.5 makes λ infinite
      {.path = prefix + ".nu",
       .type = T::Number,
       .required = true,
       .min = 0,
       .max = 0.5,
       .maxExclusive = true,
       .doc = "Poisson's ratio, 0 ≤ ν < 0.5."},
      {.path = prefix + ".rho",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .doc = "Mass density [kg/m³]."},
      {.path = prefix + ".law",
       .type = T::String,
       .defaultValue = "svk",
       .choices = namesOf(kMaterialLaws),
       .doc =
           "`svk`: the paper's 3-D St. Venant–Kirchhoff law (bending too stiff by (1 − ν)²/(1 − 2ν) from Poisson "
           "thickness locking, 1.225 at ν = 0.3); `svk-decoupled-thickness`: the remedy, plane stress for the in-plane "
           "strains, E ε_nn without Poisson coupling for the normal strain, μ for the transverse shears, in the frame "
           "of "
           "the reference mid-surface (Kirchhoff's bending stiffness; equal to `svk` at ν = 0)."},
  };
}

std::vector<SpecRule> quadratureRules(const std::string& prefix) {
  return {
      {.path = prefix,
       .type = T::Object,
       .defaultValue = Json::object(),
       .doc = "Gauss orders of the elastic terms (the mass matrix is always exact)."},
      {.path = prefix + ".in_plane",
       .type = T::Integer,
       .defaultValue = 5,
       .min = 2,
       .max = 10,
       .doc = "Points per in-plane direction, 2 to 10 (Chrono: 4)."},
      {.path = prefix + ".thickness",
       .type = T::Integer,
       .defaultValue = 3,
       .min = 2,
       .max = 5,
       .doc = "Points through the thickness, 2 to 5 (Chrono: 2)."},
  };
}

ElementFormulation elementFormulation(const Json& element) {
  return element.contains("formulation") ? valueOf(kElementFormulations, element["formulation"].get<std::string>())
                                         : ElementFormulation::Paper;
}

SpecRule formulationRule(const std::string& prefix) {
  return {.path = prefix + ".formulation",
          .type = T::String,
          .defaultValue = "paper",
          .choices = namesOf(kElementFormulations),
          .doc =
              "How the element forms its strains: `paper`, every strain from F = J J0⁻¹ (Mikkola & Shabana, as "
              "published; locks in transverse shear on thin and curved meshes); `ans`, assumed natural strains: "
              "the transverse shears tied at three points on each edge and the thickness strain at the corners, in the "
              "element's natural frame, per thickness layer (after MITC4 / Dvorkin–Bathe and the ANCF 3423 shell); "
              "`ans-eas`, ans with enhanced assumed strains condensed in the element (Simo–Rifai, Büchter–Ramm–Roehl: "
              "four cubic membrane modes and four thickness-strain modes linear through the thickness; needs "
              "quadrature.in_plane >= 4; docs/element.md#formulations)."};
}

const Json& kinematicMaterial() {
  static const Json m = {{"E", 1.0}, {"nu", 0.0}, {"rho", 1.0}};
  return m;
}

namespace {

/// The rules of a time function f(t) under `p` (constraints[].motion, loads[].scale); `what`
/// begins the object's doc.
std::vector<SpecRule> timeFunctionRules(const std::string& p, const std::string& what) {
  return {
      {.path = p, .type = T::Object, .doc = what + " A function of time f(t) with exact derivatives."},
      {.path = p + ".kind",
       .type = T::String,
       .required = true,
       .choices = namesOf(kTimeFunctionKinds),
       .doc = "`constant`: f = value; `linear`: f = value + rate t; `ramp`: rises smoothly (3s² − 2s³, s = t/duration) "
              "from 0 to `to`, then stays; `sine`: f = amplitude sin(2π frequency t + phase); `spinup`: an angle whose "
              "rate (rate/T)(t − T/(2π) sin(2π t/T)) rises smoothly from 0 to `rate` over T = duration, f = (rate/T) "
              "(t²/2 + (T/(2π))² (cos(2π t/T) − 1)) for t < T, rate (t − T/2) after (Kane, Ryan & Banerjee 1987)."},
      {.path = p + ".value",
       .type = T::Number,
       .defaultValue = 0.0,
       .when = {"constant", "linear"},
       .doc = "Value of `constant`, or of `linear` at t = 0."},
      {.path = p + ".rate",
       .type = T::Number,
       .required = true,
       .when = {"linear", "spinup"},
       .doc = "Slope of `linear`, or final rate of `spinup` [unit/s]."},
      {.path = p + ".to", .type = T::Number, .defaultValue = 1.0, .when = {"ramp"}, .doc = "Final value of `ramp`."},
      {.path = p + ".duration",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"ramp", "spinup"},
       .doc = "Rise time of `ramp` or `spinup` [s]."},
      {.path = p + ".amplitude", .type = T::Number, .required = true, .when = {"sine"}, .doc = "Amplitude of `sine`."},
      {.path = p + ".frequency",
       .type = T::Number,
       .required = true,
       .min = 0,
       .when = {"sine"},
       .doc = "Frequency of `sine` [Hz]."},
      {.path = p + ".phase", .type = T::Number, .defaultValue = 0.0, .when = {"sine"}, .doc = "Phase of `sine` [rad]."},
  };
}

/// The top-level keys and the mesh.
std::vector<SpecRule> meshRules() {
  return {
      {.path = "version", .type = T::Integer, .required = true, .min = 1, .max = 1, .doc = "Scene format version; must be 1."},
      {.path = "name",
       .type = T::String,
       .defaultValue = "",
       .doc = "Short name of the scene, for annotations and summaries."},
      {.path = "description", .type = T::String, .defaultValue = "", .doc = "What the scene models, and its source."},
      {.path = "mesh", .type = T::Object, .required = true, .doc = "The plate mesh."},
      {.path = "mesh.kind",
       .type = T::String,
       .required = true,
       .choices = {"grid", "nodes", "cylinder", "sphere", "annulus"},
       .doc = "`grid`: a flat nx × ny grid in the x–y plane (numbered as in docs/element.md#grid-meshes); `nodes`: "
              "explicit nodes and elements; `cylinder`, `sphere`, `annulus`: curved nx × ny meshes on the surface, "
              "numbered as the grid, with the surface's exact nodal gradients (docs/element.md#curved-meshes)."},
      {.path = "mesh.nx",
       .type = T::Integer,
       .required = true,
       .min = 1,
       .when = {"grid", "cylinder", "sphere", "annulus"},
       .doc = "Number of elements along x: `grid` x, `cylinder` around, `sphere` in longitude, `annulus` radially."},
      {.path = "mesh.ny",
       .type = T::Integer,
       .required = true,
       .min = 1,
       .when = {"grid", "cylinder", "sphere", "annulus"},
       .doc = "Number of elements along y: `grid` y, `cylinder` along the axis, `sphere` in latitude, `annulus` "
              "around."},
      {.path = "mesh.Lx",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"grid"},
       .doc = "Plate length along x [m]."},
      {.path = "mesh.Ly",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"grid"},
       .doc = "Plate length along y [m]."},
      {.path = "mesh.thickness",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .doc = "Plate thickness t [m]; for `nodes`, of each element that gives none."},
      {.path = "mesh.origin",
       .type = T::NumberArray,
       .defaultValue = Json::array({0.0, 0.0, 0.0}),
       .length = 3,
       .when = {"grid"},
       .doc = "Reference position of grid node 0 [m]."},
      {.path = "mesh.nodes",
       .type = T::NumberRows,
       .required = true,
       .length = 12,
       .when = {"nodes"},
       .doc = "Reference coordinates of each node, 12 numbers [r, r_x, r_y, r_z] (r in m, gradients dimensionless)."},
      {.path = "mesh.elements",
       .type = T::ObjectArray,
       .required = true,
       .when = {"nodes"},
       .doc = "Elements, each with nodes A, B, C, D counter-clockwise and its size."},
      {.path = "mesh.elements[].nodes",
       .type = T::IntArray,
       .required = true,
       .min = 0,
       .length = 4,
       .doc = "Node ids of A, B, C, D (zero-based)."},
      {.path = "mesh.elements[].a",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .doc = "Element length along x, ξ = x/a [m]."},
      {.path = "mesh.elements[].b",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .doc = "Element length along y, η = y/b [m]."},
      {.path = "mesh.elements[].thickness",
       .type = T::Number,
       .min = 0,
       .minExclusive = true,
       .doc = "Element thickness [m]; default mesh.thickness."},
  };
}

/// The curved meshes: cylinder, sphere and annulus (core/model/ParametricMesh.hpp).
std::vector<SpecRule> curvedMeshRules() {
  return {
      {.path = "mesh.radius",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"cylinder", "sphere"},
       .doc = "Radius R [m]: `cylinder` about the z axis, `sphere` centred at the origin."},
      {.path = "mesh.length",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"cylinder"},
       .doc = "Length of the `cylinder` along z, from z = 0 [m]."},
      {.path = "mesh.angle",
       .type = T::Number,
       .defaultValue = 360.0,
       .min = 0,
       .max = 360,
       .minExclusive = true,
       .when = {"cylinder", "annulus"},
       .doc = "Angle φ the mesh spans from the x axis towards y [°], in (0, 360]; a full 360 has a seam (a slit): "
              "the first and last rows of nodes are distinct at the same place."},
      {.path = "mesh.longitude",
       .type = T::NumberArray,
       .required = true,
       .min = -360,
       .max = 360,
       .length = 2,
       .when = {"sphere"},
       .doc = "Longitude range [λ0, λ1] of the `sphere` [°], λ0 < λ1, λ from the x axis towards y."},
      {.path = "mesh.latitude",
       .type = T::NumberArray,
       .required = true,
       .min = -90,
       .max = 90,
       .minExclusive = true,
       .maxExclusive = true,
       .length = 2,
       .when = {"sphere"},
       .doc = "Latitude range [β0, β1] of the `sphere` [°], β0 < β1, β from the equator (z = 0) towards +z; the "
              "poles are left out (the mesh would degenerate there): a hemisphere with a hole at its top is "
              "[0, 72]."},
      {.path = "mesh.inner_radius",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"annulus"},
       .doc = "Inner radius of the `annulus` [m], in the x–y plane about the origin."},
      {.path = "mesh.outer_radius",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"annulus"},
       .doc = "Outer radius of the `annulus` [m], greater than inner_radius."},
  };
}

/// The initial state and the constraints.
std::vector<SpecRule> constraintRules() {
  return concat(
      {{
           {.path = "initial",
            .type = T::Object,
            .defaultValue = Json::object(),
            .doc = "Initial state where it differs from the reference at rest."},
           {.path = "initial.nodes",
            .type = T::ObjectArray,
            .defaultValue = Json::array(),
            .doc = "Per-node initial coordinates and velocities."},
           {.path = "initial.nodes[].node", .type = T::Integer, .required = true, .min = 0, .doc = "Node id."},
           {.path = "initial.nodes[].e",
            .type = T::NumberArray,
            .length = 12,
            .doc = "12 initial coordinates of the node (replace its reference values at t = 0)."},
           {.path = "initial.nodes[].v", .type = T::NumberArray, .length = 12, .doc = "12 initial velocities of the node."},
           {.path = "initial.velocity",
            .type = T::NumberArray,
            .length = 3,
            .doc = "Uniform initial translational velocity of every node [m/s]."},
           {.path = "constraints",
            .type = T::ObjectArray,
            .defaultValue = Json::array(),
            .doc = "Fixed or prescribed coordinates, eliminated exactly (no penalty)."},
           {.path = "constraints[].nodes",
            .type = T::IntArray,
            .min = 0,
            .doc = "Node ids the constraint applies to (or use `where`)."},
           {.path = "constraints[].where",
            .type = T::Object,
            .doc = "Select every node whose reference r matches all the given components."},
           {.path = "constraints[].where.x",
            .type = T::Number,
            .doc = "Reference x of the selected nodes [m] (tolerance 1e-9 of the mesh size)."},
           {.path = "constraints[].where.y", .type = T::Number, .doc = "Reference y of the selected nodes [m]."},
           {.path = "constraints[].where.z", .type = T::Number, .doc = "Reference z of the selected nodes [m]."},
           {.path = "constraints[].type",
            .type = T::String,
            .choices = {"spherical", "clamp", "clamp_normal"},
            .doc = "Shorthand for `fix`: `spherical` fixes r (a spherical joint); `clamp` fixes r, r_x, r_y; "
                   "`clamp_normal` fixes all 12."},
           {.path = "constraints[].fix",
            .type = T::StringArray,
            .choices = coordinateFieldNames(),
            .doc = "Coordinates to fix: whole vectors `r`, `r_x`, `r_y`, `r_z`, or components such as `r.z`, `r_x.y`."},
       },
       timeFunctionRules("constraints[].motion",
                         "Prescribed offset from the initial value, the same for every fixed coordinate.")});
}

/// The rigid bodies (core/multibody/, docs/multibody.md).
std::vector<SpecRule> bodyRules() {
  return {
      {.path = "bodies",
       .type = T::ObjectArray,
       .defaultValue = Json::array(),
       .doc = "Rigid bodies (docs/multibody.md); gravity loads act on them too."},
      {.path = "bodies[].name",
       .type = T::String,
       .required = true,
       .doc = "Unique name (not `ground`): joints and attachments refer to it; bodies.csv columns NAME_x, …"},
      {.path = "bodies[].mass", .type = T::Number, .required = true, .min = 0, .minExclusive = true, .doc = "Mass [kg]."},
      {.path = "bodies[].inertia",
       .type = T::Matrix3,
       .required = true,
       .doc = "Inertia tensor about the centre of mass in body axes [kg m²]: 3 × 3 (symmetric), or its diagonal "
              "as 3 numbers; the principal moments must obey the triangle inequality strictly."},
      {.path = "bodies[].position",
       .type = T::NumberArray,
       .defaultValue = Json::array({0.0, 0.0, 0.0}),
       .length = 3,
       .doc = "Centre of mass at t = 0, world [m]."},
      {.path = "bodies[].orientation",
       .type = T::NumberArray,
       .defaultValue = Json::array({1.0, 0.0, 0.0, 0.0}),
       .length = 4,
       .doc = "Quaternion [w, x, y, z], body axes to world, at t = 0; normalized where its length is not 1."},
      {.path = "bodies[].velocity",
       .type = T::NumberArray,
       .defaultValue = Json::array({0.0, 0.0, 0.0}),
       .length = 3,
       .doc = "Velocity of the centre of mass at t = 0 [m/s]."},
      {.path = "bodies[].angular_velocity",
       .type = T::NumberArray,
       .defaultValue = Json::array({0.0, 0.0, 0.0}),
       .length = 3,
       .doc = "Angular velocity at t = 0, world frame [rad/s]."},
      {.path = "bodies[].shape", .type = T::Object, .doc = "For drawing only (body axes, centred on the centre of mass)."},
      {.path = "bodies[].shape.kind",
       .type = T::String,
       .required = true,
       .choices = {"box", "cylinder", "sphere"},
       .doc = "`box` (size), `cylinder` along the body z axis (radius, length), `sphere` (radius)."},
      {.path = "bodies[].shape.size",
       .type = T::NumberArray,
       .required = true,
       .min = 0,
       .length = 3,
       .when = {"box"},
       .doc = "Edge lengths along the body axes [m]."},
      {.path = "bodies[].shape.radius",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"cylinder", "sphere"},
       .doc = "Radius [m]."},
      {.path = "bodies[].shape.length",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"cylinder"},
       .doc = "Length along the body z axis [m]."},
  };
}

/// The joints and the attachments of plate nodes (core/multibody/, docs/multibody.md).
std::vector<SpecRule> jointRules() {
  std::vector<SpecRule> motion =
      timeFunctionRules("joints[].motion",
                        "Driver: the relative angle [rad] (`revolute`, right-handed about `axis`) or slide [m] "
                        "(`prismatic`, along `axis`) of body2 against body1, as f(t) − f(0).");
  motion.front().when = {"revolute", "prismatic"};
  return concat(
      {{
           {.path = "joints",
            .type = T::ObjectArray,
            .defaultValue = Json::array(),
            .doc = "Joints between two bodies or a body and the ground (Lagrange multipliers)."},
           {.path = "joints[].kind",
            .type = T::String,
            .required = true,
            .choices = namesOf(kJointKinds),
            .doc = "`spherical` (the point `at` shared), `revolute` (and the axis), `prismatic` (sliding along the "
                   "axis, no relative rotation), `fixed` (no relative motion)."},
           {.path = "joints[].name", .type = T::String, .defaultValue = "", .doc = "Name in joints.csv; default jN."},
           {.path = "joints[].body1", .type = T::String, .required = true, .doc = "A body's name, or `ground`."},
           {.path = "joints[].body2", .type = T::String, .required = true, .doc = "A body's name, or `ground`."},
           {.path = "joints[].at",
            .type = T::NumberArray,
            .required = true,
            .length = 3,
            .doc = "The joint's point at t = 0, world [m]."},
           {.path = "joints[].axis",
            .type = T::NumberArray,
            .required = true,
            .length = 3,
            .when = {"revolute", "prismatic"},
            .doc = "The joint's axis at t = 0, world (any nonzero length)."},
       },
       motion,
       {
           {.path = "attachments",
            .type = T::ObjectArray,
            .defaultValue = Json::array(),
            .doc = "Plate nodes tied to a body or the ground as they are at t = 0 (Lagrange multipliers)."},
           {.path = "attachments[].nodes", .type = T::IntArray, .min = 0, .doc = "Node ids (or use `where`)."},
           {.path = "attachments[].where",
            .type = T::Object,
            .doc = "Select every node whose reference r matches all the given components."},
           {.path = "attachments[].where.x", .type = T::Number, .doc = "Reference x of the selected nodes [m]."},
           {.path = "attachments[].where.y", .type = T::Number, .doc = "Reference y of the selected nodes [m]."},
           {.path = "attachments[].where.z", .type = T::Number, .doc = "Reference z of the selected nodes [m]."},
           {.path = "attachments[].body", .type = T::String, .required = true, .doc = "A body's name, or `ground`."},
           {.path = "attachments[].type",
            .type = T::String,
            .required = true,
            .choices = namesOf(kAttachmentKinds),
            .doc = "`spherical`: r follows the body point; `clamp`: r, r_x, r_y follow the body frame; "
                   "`clamp_normal`: all 12 coordinates."},
       }});
}

/// The loads.
std::vector<SpecRule> loadRules() {
  return concat(
      {{
           {.path = "loads", .type = T::ObjectArray, .defaultValue = Json::array(), .doc = "External loads."},
           {.path = "loads[].kind",
            .type = T::String,
            .required = true,
            .choices = namesOf(kLoadKinds),
            .doc = "`gravity`: body force ρ g (exact); `point`: force at a material point; `line`: force per reference "
                   "length along an element edge; `pressure`: on the mid-surface; `moment`: bending moment per "
                   "reference length along an element edge, about a fixed axis, working on the rotation of the fibre "
                   "r_z (docs/verification.md)."},
           {.path = "loads[].g",
            .type = T::NumberArray,
            .required = true,
            .length = 3,
            .when = {"gravity"},
            .doc = "Gravitational acceleration [m/s²]."},
           {.path = "loads[].force",
            .type = T::NumberArray,
            .required = true,
            .length = 3,
            .when = {"point", "line"},
            .doc = "Force [N] (`point`) or force per unit reference length [N/m] (`line`)."},
           {.path = "loads[].moment",
            .type = T::NumberArray,
            .required = true,
            .length = 3,
            .when = {"moment"},
            .doc = "Moment vector per unit reference length of the edge [N·m/m] (`moment`): its direction is the fixed "
                   "axis, right-handed (a moment along −y bends +x towards +z)."},
           {.path = "loads[].element",
            .type = T::Integer,
            .min = 0,
            .when = {"point", "line", "moment"},
            .doc = "Element of the edge (`line`, `moment`, with edge; or give where), or of the material point "
                   "(`point`, with xi and eta)."},
           {.path = "loads[].xi",
            .type = T::Number,
            .min = 0,
            .max = 1,
            .when = {"point"},
            .doc = "Material point of `point`: ξ ∈ [0, 1] in `element`."},
           {.path = "loads[].eta",
            .type = T::Number,
            .min = 0,
            .max = 1,
            .when = {"point"},
            .doc = "Material point of `point`: η ∈ [0, 1] in `element`."},
           {.path = "loads[].node",
            .type = T::Integer,
            .min = 0,
            .when = {"point"},
            .doc = "Node that `point` acts on, instead of element, xi, eta."},
           {.path = "loads[].at",
            .type = T::NumberArray,
            .length = 3,
            .when = {"point"},
            .doc = "Reference position [x, y, z] on the mid-surface [m] that `point` acts at, instead of node or "
                   "element, xi, eta: the load stays where it is when the mesh changes (found as output.points[].at "
                   "is, within 1e-6 of the element size)."},
           {.path = "loads[].edge",
            .type = T::String,
            .choices = namesOf(kEdgeNames),
            .when = {"line", "moment"},
            .doc = "Edge: `AB` (η = 0), `BC` (ξ = 1), `CD` (η = 1), `DA` (ξ = 0)."},
           {.path = "loads[].where",
            .type = T::Object,
            .when = {"line", "moment"},
            .doc = "`line`, `moment` instead of element and edge: every element edge whose two end nodes have these "
                   "reference coordinates (each edge once), so that the load stays on its line when the mesh changes."},
           {.path = "loads[].where.x",
            .type = T::Number,
            .doc = "Reference x of the loaded edges' nodes [m] (tolerance 1e-9 of the mesh size)."},
           {.path = "loads[].where.y", .type = T::Number, .doc = "Reference y of the loaded edges' nodes [m]."},
           {.path = "loads[].where.z", .type = T::Number, .doc = "Reference z of the loaded edges' nodes [m]."},
           {.path = "loads[].pressure",
            .type = T::Number,
            .required = true,
            .when = {"pressure"},
            .doc = "Pressure [Pa], positive along the normal r_x × r_y."},
           {.path = "loads[].follower",
            .type = T::Bool,
            .defaultValue = false,
            .when = {"pressure"},
            .doc = "The pressure follows the deformed normal (with its load stiffness) instead of the reference one."},
           {.path = "loads[].elements", .type = T::IntArray, .min = 0, .when = {"pressure"}, .doc = "Loaded elements; default all."},
       },
       timeFunctionRules("loads[].scale",
                         "Load multiplier in time (dynamics) or in pseudo-time τ ∈ [0, 1] (statics); absent: 1 in "
                         "dynamics, τ in statics.")});
}

/// Damping and the analysis.
std::vector<SpecRule> analysisRules() {
  return {
      {.path = "damping",
       .type = T::Object,
       .defaultValue = Json::object(),
       .doc = "Rayleigh damping Q_d = α M ė + β K(e) ė."},
      {.path = "damping.mass", .type = T::Number, .defaultValue = 0.0, .min = 0, .doc = "α [1/s]."},
      {.path = "damping.stiffness", .type = T::Number, .defaultValue = 0.0, .min = 0, .doc = "β [s]."},
      {.path = "analysis", .type = T::Object, .required = true, .doc = "What to compute."},
      {.path = "analysis.kind",
       .type = T::String,
       .required = true,
       .choices = namesOf(kAnalysisKinds),
       .doc = "`kinematic`: evaluate the given shape only (no material, no solve); `static`: Newton–Raphson with load "
              "stepping; `explicit`: central differences with the mass matrix factorized once; `implicit`: "
              "generalized-α or HHT with Newton."},
      {.path = "analysis.t_end",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"explicit", "implicit"},
       .doc = "End time [s]."},
      {.path = "analysis.dt",
       .type = T::Number,
       .required = true,
       .min = 0,
       .minExclusive = true,
       .when = {"explicit", "implicit"},
       .doc = "Time step [s] (the initial step when `adaptive`)."},
      {.path = "analysis.steps",
       .type = T::Integer,
       .defaultValue = 10,
       .min = 1,
       .when = {"static"},
       .doc = "Load steps from τ = 0 to 1."},
      {.path = "analysis.max_cutbacks",
       .type = T::Integer,
       .defaultValue = 8,
       .min = 0,
       .when = {"static"},
       .doc = "Halvings of a load step that does not converge, before giving up."},
      {.path = "analysis.line_search",
       .type = T::Bool,
       .defaultValue = true,
       .when = {"static"},
       .doc = "Line search on the energy slope Δ·R(e + αΔ) (Illinois secant, at most 6 trials; load control)."},
      {.path = "analysis.continuation",
       .type = T::String,
       .defaultValue = "load",
       .choices = namesOf(kContinuations),
       .when = {"static"},
       .doc = "How the path is followed: `load` (load control: τ = k/steps, halved where a level fails; it jumps "
              "across a limit point) or `arc-length` (Crisfield's cylindrical arc length, 1981: τ an unknown, each "
              "step a fixed length Δs of the free coordinates' increment, so the path is traced through limit points "
              "where τ falls; Δs starts at the first load step's linear increment, 1/steps of the load, is adapted "
              "to `arc_length_iterations`, kept to load increments of about 1/steps, and halved where a step fails; "
              "the run stops at the path's first crossing "
              "of τ = 1, landed on exactly; proportional, follower and time-function loads and prescribed motions; "
              "not with rigid bodies or joints, nor with `pcg`). The outputs' t is τ either way."},
      {.path = "analysis.max_steps",
       .type = T::Integer,
       .defaultValue = 500,
       .min = 1,
       .when = {"static"},
       .doc = "Arc length: steps before the run stops short of τ = 1 (a path that turns back, say)."},
      {.path = "analysis.arc_length_iterations",
       .type = T::Integer,
       .defaultValue = 5,
       .min = 1,
       .when = {"static"},
       .doc = "Arc length: the Newton iterations per step that Δs is adapted to (Δs × √(this / iterations), "
              "within ½ and 2 per step)."},
      {.path = "analysis.arc_length_growth",
       .type = T::Number,
       .defaultValue = 4.0,
       .min = 1,
       .when = {"static"},
       .doc = "Arc length: the largest Δs, a multiple of the initial one."}};
}

/// The implicit integrator and its Newton iteration: scheme, ρ∞/α, tolerances, the Jacobian, adaptivity.
std::vector<SpecRule> integratorRules() {
  return {
      {.path = "analysis.scheme",
       .type = T::String,
       .defaultValue = "generalized_alpha",
       .choices = namesOf(kSchemes),
       .when = {"implicit"},
       .doc = "`generalized_alpha` (Chung–Hulbert, set by rho_inf) or `hht` (set by alpha)."},
      {.path = "analysis.rho_inf",
       .type = T::Number,
       .defaultValue = 0.8,
       .min = 0,
       .max = 1,
       .when = {"implicit"},
       .doc = "Spectral radius at infinite frequency, 0 to 1 (1: no numerical damping)."},
      {.path = "analysis.alpha",
       .type = T::Number,
       .defaultValue = -0.1,
       .min = -1.0 / 3.0,
       .max = 0,
       .when = {"implicit"},
       .doc = "HHT α, −1/3 to 0 (0: trapezoidal rule, no numerical damping)."},
      {.path = "analysis.newton_tol",
       .type = T::Number,
       .defaultValue = 1e-08,
       .min = 0,
       .minExclusive = true,
       .when = {"static", "implicit"},
       .doc = "Relative residual at which Newton stops."},
      {.path = "analysis.newton_max_iter",
       .type = T::Integer,
       .defaultValue = 20,
       .min = 1,
       .when = {"static", "implicit"},
       .doc = "Newton iterations per step before the step fails."},
      {.path = "analysis.jacobian",
       .type = T::String,
       .defaultValue = "reuse",
       .choices = namesOf(kJacobians),
       .when = {"implicit"},
       .doc = "`reuse` (the default): modified Newton, the factorized matrix kept across iterations and steps while "
              "it divides the residual by 10 each iteration (refreshed where it does not, or the step length "
              "changes): far fewer tangents, the same converged solution, 1.6-2.7 times faster on the shipped "
              "implicit scenes (docs/performance.md); `fresh`: full Newton, the tangent assembled and factorized "
              "every iteration. Scenes with rigid bodies or joints always take full Newton."},
      {.path = "analysis.adaptive",
       .type = T::Bool,
       .defaultValue = false,
       .when = {"implicit"},
       .doc = "Variable step with local error control (implicit only)."},
      {.path = "analysis.error_tol",
       .type = T::Number,
       .defaultValue = 1e-05,
       .min = 0,
       .minExclusive = true,
       .when = {"implicit"},
       .doc = "Local error tolerance of the adaptive step: positions relative to the mesh size, gradients absolute."},
      {.path = "analysis.dt_min",
       .type = T::Number,
       .min = 0,
       .minExclusive = true,
       .when = {"implicit"},
       .doc = "Smallest step of the adaptive scheme [s]; default dt/1e4."},
      {.path = "analysis.dt_max",
       .type = T::Number,
       .min = 0,
       .minExclusive = true,
       .when = {"implicit"},
       .doc = "Largest step of the adaptive scheme [s]; default the output interval."}};
}

/// The analysis' safeguards and solvers: stability, linear solver, stable step, energy bound, inversion.
std::vector<SpecRule> safeguardRules() {
  return {
      {.path = "analysis.stability",
       .type = T::String,
       .defaultValue = "refuse",
       .choices = namesOf(kStabilities),
       .when = {"explicit"},
       .doc =
           "What to do when dt exceeds the estimated stable step 2/ω_max: `refuse`, `warn`, or `off` (no estimate)."},
      {.path = "analysis.linear_solver",
       .type = T::String,
       .defaultValue = "cholmod",
       .choices = namesOf(kLinearSolvers),
       .when = {"static", "implicit"},
       .doc =
           "Solution of the symmetric Newton matrix: `cholmod` (SuiteSparse's supernodal Cholesky) or `eigen` "
           "(Eigen's simplicial LDLᵀ), either falling back to LDLᵀ, then LU, where the matrix is not positive "
           "definite; or `pcg` (conjugate gradients with a block-Jacobi preconditioner of nodal blocks, to the Newton "
           "tolerance, at most 5000 iterations: for a positive definite matrix only, refused with follower loads; "
           "see docs/performance.md for where it pays)."},
      {.path = "analysis.ordering",
       .type = T::String,
       .defaultValue = "cholmod",
       .choices = namesOf(kSparseOrderings),
       .when = {"static", "implicit"},
       .doc = "CHOLMOD's fill-reducing ordering: `cholmod` (its own choice: AMD, and METIS too where AMD fills much), "
              "`amd`, `metis` (nested dissection) or `nesdis` (CHOLMOD's nested dissection)."},
      {.path = "analysis.stable_step",
       .type = T::String,
       .defaultValue = "bound",
       .choices = namesOf(kStableSteps),
       .when = {"explicit"},
       .doc = "How the stable step is estimated: `bound` (the largest element eigenvalue, a safe bound; the power "
              "iteration only where dt exceeds 80% of it) or `power` (always the global power iteration, sharper and "
              "slower)."},
      {.path = "analysis.energy_bound",
       .type = T::Number,
       .defaultValue = 0.05,
       .min = 0,
       .when = {"explicit", "implicit"},
       .doc = "Stop when the total energy (kinetic + strain + gravity − work in + dissipated) grows past its start by "
              "this fraction of the energy scale; 0: no check."},
      {.path = "analysis.inversion",
       .type = T::String,
       .defaultValue = "stop",
       .choices = namesOf(kInversions),
       .when = {"static", "explicit", "implicit"},
       .doc =
           "What to do where det F ≤ 0 at a quadrature point (the element turned inside out there): `stop` the run, or "
           "`warn` and go on (St. Venant–Kirchhoff stays defined under strong compression, its known weakness), "
           "reporting the first inversion in summary.json and the inverted points of each output row in energy.csv."},
  };
}

/// What to write.
std::vector<SpecRule> outputRules() {
  return {
      {.path = "output", .type = T::Object, .defaultValue = Json::object(), .doc = "What to write."},
      {.path = "output.interval",
       .type = T::Number,
       .min = 0,
       .minExclusive = true,
       .doc = "Time between output rows [s]; default t_end/200 (dynamics)."},
      {.path = "output.points",
       .type = T::ObjectArray,
       .defaultValue = Json::array(),
       .doc = "Material points to track in points.csv."},
      {.path = "output.points[].name", .type = T::String, .required = true, .doc = "Column prefix: NAME_x, NAME_y, NAME_z."},
      {.path = "output.points[].element",
       .type = T::Integer,
       .min = 0,
       .doc = "Element of the point (with xi and eta; or give at)."},
      {.path = "output.points[].xi", .type = T::Number, .min = 0, .max = 1, .doc = "Element coordinate in [0, 1]."},
      {.path = "output.points[].eta", .type = T::Number, .min = 0, .max = 1, .doc = "Element coordinate in [0, 1]."},
      {.path = "output.points[].at",
       .type = T::NumberArray,
       .length = 3,
       .doc = "Reference position [x, y, z] of the point on the mid-surface [m], instead of element, xi and eta: the "
              "point stays where it is when the mesh changes (found within 1e-6 of the element size)."},
      {.path = "output.points[].zeta",
       .type = T::Number,
       .defaultValue = 0.0,
       .min = -0.5,
       .max = 0.5,
       .doc = "Thickness coordinate in [−½, ½] (0: mid-surface)."},
      {.path = "output.profile",
       .type = T::Object,
       .doc = "A line of the mid-surface along which `ancf run --plots` draws the gradients, their norms and dot "
              "products, and E, F, G (the paper's Figs. 3–5, 11–13)."},
      {.path = "output.profile.element", .type = T::Integer, .min = 0, .doc = "Element of the line (or give `elements`)."},
      {.path = "output.profile.elements",
       .type = T::IntArray,
       .min = 0,
       .doc = "Elements the line runs through, in order, each from ξ (or η) = 0 to 1: a line across the plate, like "
              "line I of the paper's Fig. 6."},
      {.path = "output.profile.along",
       .type = T::String,
       .defaultValue = "xi",
       .choices = {"xi", "eta"},
       .doc = "`xi`: ξ from 0 to 1 at η = `at`; `eta`: η from 0 to 1 at ξ = `at`."},
      {.path = "output.profile.at",
       .type = T::Number,
       .defaultValue = 0.5,
       .min = 0,
       .max = 1,
       .doc = "The fixed coordinate of the line."},
      {.path = "output.profile.time",
       .type = T::Number,
       .min = 0,
       .doc = "Time of the profile [s]: the output step nearest to it; default the last."},
      {.path = "output.zeta",
       .type = T::Number,
       .defaultValue = 0.0,
       .min = -0.5,
       .max = 0.5,
       .doc = "Thickness coordinate ζ at which the strain and von Mises fields of the sampled surface are evaluated "
              "(−½ bottom, 0 mid-surface, ½ top)."},
      {.path = "output.sampling",
       .type = T::Integer,
       .defaultValue = 9,
       .min = 2,
       .max = 64,
       .doc = "Samples per element edge of the mid-surface fields (render and VTK export)."},
  };
}

std::vector<SpecRule> makeRules() {
  const Json& km = kinematicMaterial();
  return concat(
      {meshRules(),
       curvedMeshRules(),
       materialRules("material",
                     "Isotropic St. Venant–Kirchhoff material; required unless analysis.kind is `kinematic` "
                     "(where strain and stress fields then use E = " +
                         formatNumber(km["E"].get<double>()) + " Pa, ν = " + formatNumber(km["nu"].get<double>()) +
                         ", ρ = " + formatNumber(km["rho"].get<double>()) + ").",
                     false),
       quadratureRules("quadrature"),
       {{.path = "element", .type = T::Object, .doc = "The element's formulation (absent: `paper`)."},
        formulationRule("element")},
       constraintRules(),
       bodyRules(),
       jointRules(),
       loadRules(),
       analysisRules(),
       integratorRules(),
       safeguardRules(),
       outputRules()});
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
    case T::Matrix3: return "3 numbers or 3 rows of 3 numbers";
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
        issues.push_back(
            {cp, "applies only when " + join(path, "kind") + " is " + quoted(rule->when) + ", not \"" + kind + "\""});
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
      return (void)issues.push_back({path, "expected an integer from " +
                                               std::to_string(std::numeric_limits<int>::min()) + " to " +
                                               std::to_string(std::numeric_limits<int>::max()) + ", got " + show(v)});
    if (!v.is_number() || (integer && !isInteger(v)) || !std::isfinite(v.get<double>()) || !inRange(r, v.get<double>()))
      bad(path, r, v,
          std::string(integer ? "an integer" : "a number") + (rangeText(r).empty() ? "" : " " + rangeText(r)));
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
        if (!r.choices.empty() && std::find(r.choices.begin(), r.choices.end(), v.get<std::string>()) == r.choices.end())
          issues.push_back({path, "expected one of " + quoted(r.choices) + ", got " + show(v) +
                                      suggestion(v.get<std::string>(), r.choices)});
        return;
      case T::StringArray:
        if (!v.is_array()) return bad(path, r, v);
        for (size_t i = 0; i < v.size(); ++i) {
          const std::string ip = path + "[" + std::to_string(i) + "]";
          if (!v[i].is_string()) {
            issues.push_back({ip, "expected a string, got " + show(v[i])});
          } else if (!r.choices.empty() &&
                     std::find(r.choices.begin(), r.choices.end(), v[i].get<std::string>()) == r.choices.end()) {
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
      case T::Matrix3: {
        auto numbers = [](const Json& row) {
          return row.is_array() && row.size() == 3 && std::all_of(row.begin(), row.end(), [](const Json& x) {
                   return x.is_number() && std::isfinite(x.get<double>());
                 });
        };
        if (!numbers(v) && !(v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), numbers)))
          bad(path, r, v);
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
      cur[j] = std::min(
          {prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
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
       << (r.defaultValue.is_null() ? "" : "`" + r.defaultValue.dump() + "`") << " | " << range << " | " << doc
       << " |\n";
  }
  return os.str();
}

void applyOverride(Json& scene, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError("--set expects path=value, got \"" + assignment + "\"");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::out_of_range&) {
    throw SceneError("--set " + path + ": the number " + text + " is too large for a double");
  } catch (const Json::parse_error&) { value = text; }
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
        ok = close != std::string::npos && close > i + 1 && path.find_first_not_of("0123456789", i + 1) == close &&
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
      if (!node->is_object()) throw SceneError("--set " + path + ": " + walked + " is not an object");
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

SceneLoadError::SceneLoadError(const std::string& source, std::vector<SceneIssue> list, const std::string& whole)
    : SceneError([&] {
        std::string s = source + ": " + std::to_string(list.size()) + (list.size() == 1 ? " problem" : " problems");
        for (const SceneIssue& i : list) s += "\n  " + i.str(whole);
        return s;
      }()),
      issues(std::move(list)) {}

}  // namespace ancf
