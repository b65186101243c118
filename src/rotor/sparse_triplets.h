// Triplet lists of sparse matrices, for assembling a matrix from shifted blocks.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

namespace whirl {

using Triplets = std::vector<Eigen::Triplet<double>>;

// m's entries appended to t, shifted by (row0, col0); explicit zeros keep their place in
// the pattern.
void append_triplets(Triplets& t, const Eigen::SparseMatrix<double>& m, int row0 = 0, int col0 = 0);

}  // namespace whirl
