// Curved meshes from a parametric surface r(u, v): nodes on the surface with its exact nodal
// gradients (docs/element.md#curved-meshes). The element coordinates x, y are lengths
// proportional to u, v (x = s_u (u − u0), y = s_v (v − v0)), so a node shared by four elements
// has one set of gradients r_x = ∂r/∂u / s_u, r_y = ∂r/∂v / s_v, and r_z is the unit normal
// (r_x × r_y)/|r_x × r_y|: the reference J0 = [r_x r_y r_z] of Mikkola & Shabana's element,
// curved, with F = J J0⁻¹ (stress-free at the reference). Numbering as gridMesh
// (docs/element.md#grid-meshes): node id = i + (nu+1) j, element (i, j) = A, A+1, A+nu+2, A+nu+1.
#pragma once
#include <array>
#include <functional>

#include "Mesh.hpp"

namespace ancf {

/// Parameter of node i of n along [from, to]: from + ((to − from) i) / n, and exactly `to` at
/// i = n (the last node lies on the patch's edge to the bit).
double patchParameter(double from, double to, int i, int n);

/// A structured patch of nx × ny elements, all of size `size`; node(i, j) (0 ≤ i ≤ nx,
/// 0 ≤ j ≤ ny) gives the 12 reference coordinates [r, r_x, r_y, r_z] of node i + (nx+1) j
/// (a −0 among them becomes +0, as a mesh read from JSON has it: "-0" is read as the integer 0).
Mesh patchMesh(int nx, int ny, const ElementSize& size, const std::function<NodalCoordinates(int i, int j)>& node);

/// A map (u, v) → R³: the surface r [m] or one of its partial derivatives.
using SurfaceMap = std::function<Vec3(double u, double v)>;

/// The mesh of r(u, v) over [u0, u1] × [v0, v1] with nu × nv elements of thickness t [m]:
/// nodes at the patchParameter values, r_x = (∂r/∂u)/s_u, r_y = (∂r/∂v)/s_v, r_z the unit
/// normal, elements a = s_u (u1 − u0)/nu by b = s_v (v1 − v0)/nv. `scale` = (s_u, s_v) [m per
/// unit of u, v]; a zero entry takes |∂r/∂u| (|∂r/∂v|) at the centre of the parameter
/// rectangle, so that r_x, r_y have length about 1. Throws SceneError where the counts are < 1,
/// a range is empty, a scale is negative, or the surface is singular at a node (r_u × r_v = 0).
Mesh parametricMesh(const SurfaceMap& r, const SurfaceMap& dr_du, const SurfaceMap& dr_dv, std::array<double, 2> u,
                    std::array<double, 2> v, int nu, int nv, double t, std::array<double, 2> scale = {0.0, 0.0});

/// Cylinder of radius R about the z axis, r(φ, z) = (R cos φ, R sin φ, z), φ from 0 to `angle`
/// [°], z from 0 to `length` [m]: nx elements around (x = R φ, the arc), ny along the axis
/// (y = z); r_x = e_φ, r_y = e_z, r_z = e_r (outward). A full turn has a seam: nodes i = 0 and
/// i = nx are distinct at the same place.
///
/// In the three kinds below, cos and sin are exact (0, ±1) at the ends of an angular range and
/// at a half turn where these are multiples of 90°, so that the two edges of a full turn
/// coincide to the bit and nodes on the planes x = 0, y = 0 lie on them; every other node takes
/// the angle patchParameter(from π/180, to π/180, i, n) [rad].
Mesh cylinderMesh(double radius, double length, double angle, int nx, int ny, double t);

/// Sphere patch of radius R centred at the origin, r(λ, β) = R (cos β cos λ, cos β sin λ,
/// sin β): longitude λ ∈ [λ0, λ1] with nx elements (x = R λ), latitude β ∈ [β0, β1] with ny
/// (y = R β), angles in degrees, |β| < 90° (no pole); r_x = (−cos β sin λ, cos β cos λ, 0),
/// r_y = (−sin β cos λ, −sin β sin λ, cos β), r_z = r/R (outward).
Mesh sphereMesh(double radius, std::array<double, 2> longitude, std::array<double, 2> latitude, int nx, int ny, double t);

/// Annulus in the x–y plane, r(R, φ) = (R cos φ, R sin φ, 0), R from inner to outer [m] with nx
/// elements (x = R − inner), φ from 0 to `angle` [°] with ny elements (y = R0 φ at the mean
/// radius R0 = (inner + outer)/2); r_x = e_r, r_y = (R/R0) e_φ, r_z = e_z. A full turn is the
/// slit plate: nodes j = 0 and j = ny are distinct at the same place.
Mesh annulusMesh(double inner, double outer, double angle, int nx, int ny, double t);

}  // namespace ancf
