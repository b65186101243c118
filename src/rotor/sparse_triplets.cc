#include "rotor/sparse_triplets.h"

namespace whirl {

void append_triplets(Triplets& t, const Eigen::SparseMatrix<double>& m, int row0, int col0) {
  for (int c = 0; c < m.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m, c); it; ++it)
      t.emplace_back(row0 + it.row(), col0 + it.col(), it.value());
}

}  // namespace whirl
