// Basic types of the Mikkola–Shabana plate element (Mikkola & Shabana 2000, Eq. 2–3); the index
// layout of its nodal coordinates is in NodalCoordinates.hpp.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <cstddef>

#include "NodalCoordinates.hpp"

namespace ancf {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec48 = Eigen::Matrix<double, 48, 1>;
using Mat48 = Eigen::Matrix<double, 48, 48>;
using Mat16 = Eigen::Matrix<double, 16, 16>;
using Vec16 = Eigen::Matrix<double, 16, 1>;
/// Nodal vectors of one element as columns: column nodalColumn(j, q) = 4 j + q is vector q of node j.
using Mat3x16 = Eigen::Matrix<double, 3, 16>;
/// Shape-function gradients: row i is ∇S_{i+1} with respect to (x, y, z) or X.
using Mat16x3 = Eigen::Matrix<double, 16, 3>;
using VecX = Eigen::VectorXd;

/// Reshape the 48-vector e into the 3×16 matrix of nodal vectors (column 4 j + q).
inline Mat3x16 asNodalMatrix(const Vec48& e) { return Eigen::Map<const Mat3x16>(e.data()); }
inline Vec48 asVector(const Mat3x16& E) {
  Vec48 v;
  Eigen::Map<Mat3x16>(v.data()) = E;
  return v;
}

/// Element dimensions [m]: a along x, b along y, t the thickness along z.
struct ElementSize {
  double a = 1.0;
  double b = 1.0;
  double t = 0.01;
};

}  // namespace ancf
