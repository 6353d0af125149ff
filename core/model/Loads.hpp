// External loads as generalized forces Q_e = ∫ Sᵀ f (Mikkola & Shabana 2000, Eq. 20):
// gravity (exact, from m_i = ∫ ρ S_i dV0), a point force at a material point of the
// mid-surface, a line load along an element edge (per unit reference length), and surface
// pressure on the mid-surface, in a fixed direction or following the deformed normal
// r_x × r_y (with its load stiffness), and a bending moment per unit reference length along an
// element edge, working on the rotation of the fibre r_z about a fixed axis
// (solve/MomentLoad.hpp; docs/verification.md).
#pragma once
#include <optional>
#include <vector>

#include "EnumNames.hpp"
#include "TimeFunction.hpp"
#include "Types.hpp"

namespace ancf {

struct Load {
  enum class Kind { Gravity, Point, Line, Pressure, Moment };
  Kind kind = Kind::Gravity;
  Vec3 vector = Vec3::Zero();  ///< g [m/s²], point force [N], line load [N/m] or moment per length [N·m/m]
  double pressure = 0;         ///< [Pa]; positive along +n (fixed n0 = r_x0 × r_y0 or follower n)
  bool follower = false;
  int element = 0;            ///< Point: element of the material point; Line, Moment: element of the edge
  double xi = 0, eta = 0;     ///< Point: location in the element
  int edge = 0;               ///< Line, Moment: 0 = AB (η=0), 1 = BC (ξ=1), 2 = CD (η=1), 3 = DA (ξ=0)
  std::vector<int> elements;  ///< Pressure: loaded elements
  /// Multiplier of the load in time (dynamics) or in pseudo-time τ ∈ [0, 1] (statics).
  /// Absent: 1 in dynamics, τ in statics.
  std::optional<TimeFunction> scale;
};

/// loads[].kind.
inline constexpr std::array<EnumName<Load::Kind>, 5> kLoadKinds{{{Load::Kind::Gravity, "gravity"},
                                                                 {Load::Kind::Point, "point"},
                                                                 {Load::Kind::Line, "line"},
                                                                 {Load::Kind::Pressure, "pressure"},
                                                                 {Load::Kind::Moment, "moment"}}};

}  // namespace ancf
