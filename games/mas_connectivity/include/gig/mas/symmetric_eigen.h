// Dense symmetric eigen-solves by LAPACK's divide and conquer (dsyevd): the
// one dense solver behind λ₂, Fiedler vectors and the exact attacker's
// spectra (blocked Householder tridiagonalisation; 3–4× faster than Eigen's
// SelfAdjointEigenSolver from n ≈ 60 on, docs/performance.md), with OpenBLAS
// held to one thread during each solve.
#pragma once

#include <Eigen/Dense>

namespace gig::mas {

// Every eigenvalue of the symmetric matrix m, ascending (only m's lower
// triangle is read; a non-finite entry there gives NaN values).
Eigen::VectorXd SymmetricEigenvalues(Eigen::MatrixXd m);

// Every eigenpair: on return `values` ascending and `m` holds the orthonormal
// eigenvectors as columns, in the same order. Only m's lower triangle is
// read, so its strict upper triangle may be left uninitialised.
void SymmetricEigenpairs(Eigen::MatrixXd& m, Eigen::VectorXd& values);

// The `count` least eigenpairs (LAPACK dsyevr, MRRR: the tridiagonalisation
// and `count` vectors, not every one): `values` ascending, `vectors` n × count,
// orthonormal. Only m's lower triangle is read; a non-finite entry there
// gives NaN values and vectors.
void SymmetricLowestEigenpairs(Eigen::MatrixXd m, int count, Eigen::VectorXd& values,
                               Eigen::MatrixXd& vectors);

// m⁻¹ over m's lower triangle (LAPACK dpotrf, dpotri; the strict upper
// triangle is left as it was): false, with m undefined, when m is not
// positive definite as its Cholesky factorisation finds it.
bool InvertPositiveDefinite(Eigen::MatrixXd& m);

}  // namespace gig::mas
