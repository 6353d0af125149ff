// Small helpers shared by the tests: rotations, rigid placements, random perturbations.
#pragma once
#include <Eigen/Geometry>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "Mesh.hpp"
#include "Types.hpp"

namespace ancf::test {

/// Flat reference element with node A at the origin and identity gradients.
inline Mat3x16 flatElement(const ElementSize& s) {
  Mesh m = gridMesh(1, 1, s.a, s.b, s.t);
  return m.referenceOf(0);
}

/// Rigid motion x ↦ R x + c applied to nodal vectors (positions rotate and shift, gradients rotate).
inline Mat3x16 rigidlyMoved(const Mat3x16& E0, const Mat3& R, const Vec3& c) {
  Mat3x16 E = R * E0;
  for (int j = 0; j < 4; ++j) E.col(nodalColumn(j, 0)) += c;
  return E;
}

inline Mat3 rotation(double angle, Vec3 axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

inline std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline Mat3x16 perturbed(const Mat3x16& E, double amp, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  Mat3x16 P = E;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 16; ++j) P(i, j) += u(gen);
  return P;
}

}  // namespace ancf::test
