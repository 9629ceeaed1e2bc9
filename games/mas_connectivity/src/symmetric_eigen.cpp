#include "gig/mas/symmetric_eigen.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/native_lock.h"
#include "gig/single_threaded_blas.h"

extern "C" void dsyevd_(const char* jobz, const char* uplo, const int* n, double* a,
                        const int* lda, double* w, double* work, const int* lwork, int* iwork,
                        const int* liwork, int* info);

namespace gig::mas {

namespace {

// dsyevd on the n × n column-major matrix a: eigenvalues into w, and with
// vectors the eigenvectors over a.
void Dsyevd(bool vectors, int n, double* a, double* w) {
  // OpenBLAS's threads make these small solves several times slower in wall
  // time on a busy machine (docs/performance.md). Its thread count is process
  // wide, so it is changed only under the native numerics lock.
  const NativeNumericsLock lock;
  const SingleThreadedBlas one_thread(lock);
  const char jobz = vectors ? 'V' : 'N', uplo = 'L';
  const int lda = std::max(1, n);
  int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  dsyevd_(&jobz, &uplo, &n, a, &lda, w, &work_query, &lwork, &iwork_query, &liwork, &info);
  if (info != 0) throw Error("dsyevd workspace query failed, info " + std::to_string(info));
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  std::vector<double> work(std::max(1, lwork));
  std::vector<int> iwork(std::max(1, liwork));
  dsyevd_(&jobz, &uplo, &n, a, &lda, w, work.data(), &lwork, iwork.data(), &liwork, &info);
  if (info != 0)
    throw Error("dsyevd (symmetric eigen-solve of size " + std::to_string(n) +
                ") failed, info " + std::to_string(info));
}

// Whether the lower triangle, the only part dsyevd reads, is finite. The
// strict upper triangle may be uninitialised (callers fill only what is read).
bool LowerTriangleFinite(const Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i)
      if (!std::isfinite(m(i, j))) return false;
  return true;
}

}  // namespace

// A matrix with a NaN or infinite entry in its lower triangle has NaN
// eigenvalues (and vectors), as with Eigen's solver, rather than whatever
// LAPACK makes of it.
Eigen::VectorXd SymmetricEigenvalues(Eigen::MatrixXd m) {
  Eigen::VectorXd values(m.rows());
  if (!LowerTriangleFinite(m)) {
    values.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else if (m.rows() > 0) Dsyevd(false, static_cast<int>(m.rows()), m.data(), values.data());
  return values;
}

void SymmetricEigenpairs(Eigen::MatrixXd& m, Eigen::VectorXd& values) {
  values.resize(m.rows());
  if (!LowerTriangleFinite(m)) {
    values.setConstant(std::numeric_limits<double>::quiet_NaN());
    m.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else if (m.rows() > 0) Dsyevd(true, static_cast<int>(m.rows()), m.data(), values.data());
}

}  // namespace gig::mas
