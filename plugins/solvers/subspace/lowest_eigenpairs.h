// The q lowest eigenpairs of a dense symmetric matrix, by LAPACK's dsyevr
// (range by index): the tridiagonal reduction costs about (4/3)n³, and only
// the q wanted eigenvectors are computed, so for q ≪ n it is several times
// cheaper than a full eigendecomposition.
#pragma once

#include <Eigen/Dense>

namespace gig::sdp {

struct Eigenpairs {
  Eigen::VectorXd values;   // ascending
  Eigen::MatrixXd vectors;  // n × q, orthonormal columns
};

// `matrix` is overwritten. q is clamped to [1, n]. Throws SolverError when
// LAPACK fails or the matrix has a non-finite entry.
Eigenpairs LowestEigenpairs(Eigen::MatrixXd& matrix, int q);

}  // namespace gig::sdp
