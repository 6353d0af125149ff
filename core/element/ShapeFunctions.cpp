// Mikkola & Shabana 2000, Eq. 5, differentiated by hand (checked against finite differences and
// the Kronecker property in tests/test_shape_functions.cpp).
#include "ShapeFunctions.hpp"

namespace ancf {

ShapeValues shapeFunctions(const ElementSize& s, double u, double v, double zeta) {
  const double a = s.a, b = s.b, t = s.t;
  const double z = t * zeta;
  ShapeValues out;
  Vec16& S = out.S;
  Eigen::Matrix<double, 16, 1> du, dv;  // derivatives with respect to ξ and η
  Vec16 dz = Vec16::Zero();

  const double um = u - 1.0, vm = v - 1.0;
  // Node A
  {
    const double p = 2 * v * v - v + 2 * u * u - u - 1;
    S(0) = -um * vm * p;
    du(0) = -vm * (p + um * (4 * u - 1));
    dv(0) = -um * (p + vm * (4 * v - 1));
    S(1) = -a * u * um * um * vm;
    du(1) = -a * vm * um * (3 * u - 1);
    dv(1) = -a * u * um * um;
    S(2) = -b * v * vm * vm * um;
    du(2) = -b * v * vm * vm;
    dv(2) = -b * um * vm * (3 * v - 1);
    S(3) = z * um * vm;
    du(3) = z * vm;
    dv(3) = z * um;
    dz(3) = um * vm;
  }
  // Node B
  {
    const double p = 2 * v * v - v - 3 * u + 2 * u * u;
    S(4) = vm * u * p;
    du(4) = vm * (p + u * (4 * u - 3));
    dv(4) = u * (p + vm * (4 * v - 1));
    S(5) = -a * u * u * um * vm;
    du(5) = -a * vm * (3 * u * u - 2 * u);
    dv(5) = -a * u * u * um;
    S(6) = b * u * v * vm * vm;
    du(6) = b * v * vm * vm;
    dv(6) = b * u * vm * (3 * v - 1);
    S(7) = -z * u * vm;
    du(7) = -z * vm;
    dv(7) = -z * u;
    dz(7) = -u * vm;
  }
  // Node C
  {
    const double p = 1 - 3 * u - 3 * v + 2 * v * v + 2 * u * u;
    S(8) = -u * v * p;
    du(8) = -v * (p + u * (4 * u - 3));
    dv(8) = -u * (p + v * (4 * v - 3));
    S(9) = a * u * u * v * um;
    du(9) = a * v * (3 * u * u - 2 * u);
    dv(9) = a * u * u * um;
    S(10) = b * v * v * u * vm;
    du(10) = b * v * v * vm;
    dv(10) = b * u * (3 * v * v - 2 * v);
    S(11) = z * u * v;
    du(11) = z * v;
    dv(11) = z * u;
    dz(11) = u * v;
  }
  // Node D
  {
    const double p = 2 * u * u - u - 3 * v + 2 * v * v;
    S(12) = v * um * p;
    du(12) = v * (p + um * (4 * u - 1));
    dv(12) = um * (p + v * (4 * v - 3));
    S(13) = a * u * v * um * um;
    du(13) = a * v * um * (3 * u - 1);
    dv(13) = a * u * um * um;
    S(14) = -b * v * v * um * vm;
    du(14) = -b * v * v * vm;
    dv(14) = -b * um * (3 * v * v - 2 * v);
    S(15) = -z * v * um;
    du(15) = -z * v;
    dv(15) = -z * um;
    dz(15) = -v * um;
  }
  out.dS.col(0) = du / a;
  out.dS.col(1) = dv / b;
  out.dS.col(2) = dz;
  return out;
}

Vec3 position(const ShapeValues& sv, const Mat3x16& E) { return E * sv.S; }

Mat3 gradient(const ShapeValues& sv, const Mat3x16& E) { return E * sv.dS; }

}  // namespace ancf
