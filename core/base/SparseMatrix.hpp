// The sparse matrix type of the assembled systems (free × free, column-major, int indices).
#pragma once
#include <Eigen/Sparse>

namespace ancf {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

}  // namespace ancf
