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

extern "C" void dsyevr_(const char* jobz, const char* range, const char* uplo, const int* n,
                        double* a, const int* lda, const double* vl, const double* vu,
                        const int* il, const int* iu, const double* abstol, int* m, double* w,
                        double* z, const int* ldz, int* isuppz, double* work, const int* lwork,
                        int* iwork, const int* liwork, int* info);
extern "C" void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
extern "C" void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info);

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

void SymmetricLowestEigenpairs(Eigen::MatrixXd m, int count, Eigen::VectorXd& values,
                               Eigen::MatrixXd& vectors) {
  const int n = static_cast<int>(m.rows());
  count = std::clamp(count, 0, n);
  values.resize(count);
  vectors.resize(n, count);
  if (!LowerTriangleFinite(m)) {
    values.setConstant(std::numeric_limits<double>::quiet_NaN());
    vectors.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (count == 0) return;
  const NativeNumericsLock lock;
  const SingleThreadedBlas one_thread(lock);
  const char jobz = 'V', range = 'I', uplo = 'L';
  const int lda = std::max(1, n), il = 1, iu = count;
  const double vl = 0.0, vu = 0.0, abstol = 0.0;  // abstol 0: LAPACK's default accuracy
  int found = 0, info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  std::vector<int> support(2 * static_cast<size_t>(count));
  std::vector<double> w(n);  // dsyevr may use all n entries of W, not only the count asked for
  dsyevr_(&jobz, &range, &uplo, &n, m.data(), &lda, &vl, &vu, &il, &iu, &abstol, &found,
          w.data(), vectors.data(), &lda, support.data(), &work_query, &lwork, &iwork_query,
          &liwork, &info);
  if (info != 0) throw Error("dsyevr workspace query failed, info " + std::to_string(info));
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  std::vector<double> work(std::max(1, lwork));
  std::vector<int> iwork(std::max(1, liwork));
  dsyevr_(&jobz, &range, &uplo, &n, m.data(), &lda, &vl, &vu, &il, &iu, &abstol, &found,
          w.data(), vectors.data(), &lda, support.data(), work.data(), &lwork, iwork.data(),
          &liwork, &info);
  for (int i = 0; i < count; ++i) values(i) = w[static_cast<size_t>(i)];
  if (info != 0 || found != count)
    throw Error("dsyevr (the " + std::to_string(count) + " least eigenpairs of a symmetric matrix of size " +
                std::to_string(n) + ") failed, info " + std::to_string(info));
}

bool InvertPositiveDefinite(Eigen::MatrixXd& m) {
  const int n = static_cast<int>(m.rows());
  if (n == 0) return true;
  const NativeNumericsLock lock;
  const SingleThreadedBlas one_thread(lock);
  const char uplo = 'L';
  int info = 0;
  dpotrf_(&uplo, &n, m.data(), &n, &info);
  if (info != 0) return false;
  dpotri_(&uplo, &n, m.data(), &n, &info);
  return info == 0;
}

}  // namespace gig::mas
