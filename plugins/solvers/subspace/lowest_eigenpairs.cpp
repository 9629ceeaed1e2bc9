#include "lowest_eigenpairs.h"

#include <algorithm>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/native_lock.h"
#include "gig/single_threaded_blas.h"

extern "C" void dsyevr_(const char* jobz, const char* range, const char* uplo, const int* n,
                        double* a, const int* lda, const double* vl, const double* vu,
                        const int* il, const int* iu, const double* abstol, int* m, double* w,
                        double* z, const int* ldz, int* isuppz, double* work, const int* lwork,
                        int* iwork, const int* liwork, int* info);

namespace gig::sdp {

Eigenpairs LowestEigenpairs(Eigen::MatrixXd& matrix, int q) {
  const int n = static_cast<int>(matrix.rows());
  Eigenpairs out;
  if (n == 0) return out;
  if (!matrix.allFinite())
    throw SolverError("an LMI block of side " + std::to_string(n) + " has a non-finite entry");
  q = std::clamp(q, 1, n);
  out.values.resize(n);
  out.vectors.resize(n, q);
  const char jobz = 'V', range = 'I', uplo = 'L';
  const int lda = n, il = 1, iu = q, ldz = n;
  const double vl = 0.0, vu = 0.0, abstol = 0.0;  // 0: LAPACK's default accuracy
  int found = 0, info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  std::vector<int> isuppz(2 * static_cast<size_t>(q));
  // As for the other dense solves: one BLAS thread, under the native lock
  // (gig/single_threaded_blas.h).
  const NativeNumericsLock lock;
  const SingleThreadedBlas one_thread(lock);
  dsyevr_(&jobz, &range, &uplo, &n, matrix.data(), &lda, &vl, &vu, &il, &iu, &abstol, &found,
          out.values.data(), out.vectors.data(), &ldz, isuppz.data(), &work_query, &lwork,
          &iwork_query, &liwork, &info);
  if (info != 0) throw SolverError("dsyevr workspace query failed, info " + std::to_string(info));
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  std::vector<double> work(std::max(1, lwork));
  std::vector<int> iwork(std::max(1, liwork));
  dsyevr_(&jobz, &range, &uplo, &n, matrix.data(), &lda, &vl, &vu, &il, &iu, &abstol, &found,
          out.values.data(), out.vectors.data(), &ldz, isuppz.data(), work.data(), &lwork,
          iwork.data(), &liwork, &info);
  if (info != 0 || found != q)
    throw SolverError("dsyevr (lowest " + std::to_string(q) + " eigenpairs of a block of side " +
                      std::to_string(n) + ") failed, info " + std::to_string(info));
  out.values.conservativeResize(q);
  return out;
}

}  // namespace gig::sdp
