// gig::CsdpSolver: translation of a gig::ConvexProgram into CSDP's block
// format, our own driver around CSDP's sdp() (in place of easy_sdp, which reads
// param.csdp from the working directory and prints), and the mapping of CSDP's
// answer back. See csdp_solver.h for the formulation.
#include "csdp_solver.h"

#include <dlfcn.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "gig/error.h"

extern "C" {
#include <csdp/declarations.h>
}

// ---------------------------------------------------------------------------
// Iteration count. sdp() keeps its iteration counter in a local variable and
// only prints it (printlevel ≥ 1). It does, however, call the documented hook
// user_exit() at the top of every interior-point iteration, with the live
// iterate (X, y, Z), and once more inside an iteration to test an affine step
// (with temporaries). libsdp.so calls user_exit through its PLT, so this
// definition interposes on the library's default one (which only returns 0 —
// Debian builds it without USESIGTERM, and so do we: returning 0 means
// "continue"). We count the calls whose y is the iterate we passed in: that is
// the number of iterations begun. See IterationsFromHook() for the mapping
// onto CSDP's own "Total Iterations". If the hook is never reached (a libsdp
// linked with -Bsymbolic, say), iterations are reported as -1.
namespace {
std::atomic<const double*> g_tracked_y{nullptr};
std::atomic<int> g_iteration_calls{0};
}  // namespace

extern "C" __attribute__((visibility("default"))) int user_exit(
    int /*n*/, int /*k*/, struct blockmatrix /*C*/, double* /*a*/, double /*dobj*/,
    double /*pobj*/, double /*constant_offset*/,
    struct constraintmatrix* /*constraints*/, struct blockmatrix /*X*/, double* y,
    struct blockmatrix /*Z*/, struct paramstruc /*params*/) {
  const double* tracked = g_tracked_y.load(std::memory_order_relaxed);
  if (tracked != nullptr && y == tracked)
    g_iteration_calls.fetch_add(1, std::memory_order_relaxed);
  return 0;
}

namespace gig {
namespace {

// Rank decisions on the (row-normalised) equality matrix: singular values
// below this fraction of the largest count as zero.
constexpr double kRankTolerance = 1e-10;
// E y0 = f is accepted when every (normalised) row residual is below this
// times (1 + |fᵢ| + ‖y0‖).
constexpr double kConsistencyTolerance = 1e-9;
// After the change of variables y = y0 + N z, coefficients below this fraction
// of the block's largest coefficient are round-off and set to exactly zero.
constexpr double kRoundoffTolerance = 1e-13;
// A block that no variable enters must satisfy λ_min(F0) ≥ −tol · (1 + max|F0|).
constexpr double kConstantTolerance = 1e-9;

// The solves of all CsdpSolver objects in the process share CSDP's static
// state, so they share one lock. (One copy of this library per process is
// assumed: a binary that links gig_csdp_impl and also loads the plugin has two.)
std::mutex& CsdpMutex() {
  static std::mutex mutex;
  return mutex;
}

// ----- OpenBLAS threads ----------------------------------------------------

struct OpenBlasControl {
  void (*set_num_threads)(int) = nullptr;
  int (*get_num_threads)() = nullptr;
};

// Looked up once. RTLD_DEFAULT sees the global scope only; when this code is in
// a plugin opened with RTLD_LOCAL, OpenBLAS is in the plugin's own dependency
// tree, so also ask through a handle on the object that contains this code.
const OpenBlasControl& FindOpenBlas() {
  static const OpenBlasControl control = [] {
    OpenBlasControl c;
    auto lookup = [&c](void* handle) {
      c.set_num_threads =
          reinterpret_cast<void (*)(int)>(dlsym(handle, "openblas_set_num_threads"));
      c.get_num_threads =
          reinterpret_cast<int (*)()>(dlsym(handle, "openblas_get_num_threads"));
      if (c.set_num_threads == nullptr || c.get_num_threads == nullptr) c = {};
    };
    lookup(RTLD_DEFAULT);
    if (c.set_num_threads == nullptr) {
      Dl_info info;
      if (dladdr(reinterpret_cast<void*>(&FindOpenBlas), &info) != 0 &&
          info.dli_fname != nullptr) {
        void* self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
        if (self != nullptr) {
          lookup(self);
          dlclose(self);
        }
      }
    }
    return c;
  }();
  return control;
}

// Runs OpenBLAS single-threaded for its lifetime (a no-op with another BLAS).
class SingleThreadedBlas {
 public:
  SingleThreadedBlas() : control_(FindOpenBlas()) {
    if (control_.set_num_threads == nullptr) return;
    previous_ = control_.get_num_threads();
    if (previous_ != 1) control_.set_num_threads(1);
  }
  ~SingleThreadedBlas() {
    if (control_.set_num_threads != nullptr && previous_ > 1)
      control_.set_num_threads(previous_);
  }
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;

 private:
  const OpenBlasControl& control_;
  int previous_ = 1;
};

// ----- the program in CSDP's terms ------------------------------------------

// One block: value(z) = constant + Σⱼ zⱼ coefficients[j] ⪰ 0. A MATRIX block
// stores s×s matrices; the DIAG block stores its diagonal as s×1 columns.
struct Block {
  bool diagonal = false;
  Eigen::MatrixXd constant;
  std::vector<Eigen::MatrixXd> coefficients;
};

// y = y0 + N z; `identity` when there are no equalities (y = z, N = I).
struct Parametrisation {
  bool identity = true;
  Eigen::VectorXd y0;
  Eigen::MatrixXd n;
  std::string error;  // nonempty: the equalities are inconsistent
};

Parametrisation EliminateEqualities(const ConvexProgram& program) {
  const int nv = program.num_variables();
  Parametrisation p;
  p.y0 = Eigen::VectorXd::Zero(nv);
  const Eigen::MatrixXd& e_raw = program.equality_matrix();
  const Eigen::VectorXd& f_raw = program.equality_rhs();
  if (e_raw.rows() == 0) return p;
  p.identity = false;

  // Normalise the rows so that the tolerances below are relative.
  std::vector<int> kept;
  for (int r = 0; r < e_raw.rows(); ++r) {
    const double norm = e_raw.row(r).norm();
    if (norm > 0.0) {
      kept.push_back(r);
    } else if (std::abs(f_raw(r)) > kConsistencyTolerance) {
      p.error = "equality " + std::to_string(r) + " reads 0 = " + std::to_string(f_raw(r));
      return p;
    }
  }
  Eigen::MatrixXd e(static_cast<int>(kept.size()), nv);
  Eigen::VectorXd f(static_cast<int>(kept.size()));
  for (int i = 0; i < static_cast<int>(kept.size()); ++i) {
    const double norm = e_raw.row(kept[i]).norm();
    e.row(i) = e_raw.row(kept[i]) / norm;
    f(i) = f_raw(kept[i]) / norm;
  }
  if (e.rows() == 0) {
    p.identity = true;  // only 0 = 0 rows
    return p;
  }

  Eigen::JacobiSVD<Eigen::MatrixXd> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(kRankTolerance);
  const int rank = static_cast<int>(svd.rank());
  p.y0 = svd.solve(f);
  const Eigen::VectorXd residual = e * p.y0 - f;
  for (int i = 0; i < residual.size(); ++i) {
    const double tol = kConsistencyTolerance * (1.0 + std::abs(f(i)) + p.y0.norm());
    if (std::abs(residual(i)) > tol) {
      p.error = "the equalities E y = f are inconsistent (rank " + std::to_string(rank) +
                ", normalised residual " + std::to_string(residual.cwiseAbs().maxCoeff()) + ")";
      return p;
    }
  }
  p.n = svd.matrixV().rightCols(nv - rank);
  return p;
}

// The blocks in terms of y (the program's own variables).
std::vector<Block> BuildBlocks(const ConvexProgram& program) {
  const int nv = program.num_variables();
  std::vector<Block> blocks;
  // DIAG entries, collected as rows: value = d0 + D y ≥ 0.
  std::vector<double> d0;
  std::vector<Eigen::RowVectorXd> d;

  for (const auto& lmi : program.lmis()) {
    const auto s = lmi.constant.rows();
    if (s == 1) {
      Eigen::RowVectorXd row(nv);
      for (int i = 0; i < nv; ++i) row(i) = lmi.coefficients[i](0, 0);
      d0.push_back(lmi.constant(0, 0));
      d.push_back(row);
      continue;
    }
    Block b;
    b.constant = lmi.constant;
    b.coefficients = lmi.coefficients;
    blocks.push_back(std::move(b));
  }

  for (const auto& cone : program.cones()) {
    const auto m = cone.a.rows();
    if (m == 0) {  // 0 ≤ gᵀy + h
      d0.push_back(cone.h);
      d.push_back(cone.g.transpose());
      continue;
    }
    // Arrow: [[t I, u], [uᵀ, t]] ⪰ 0  ⇔  t ≥ ‖u‖, with t = gᵀy + h, u = A y + b.
    Block b;
    b.constant = Eigen::MatrixXd::Zero(m + 1, m + 1);
    b.constant.diagonal().setConstant(cone.h);
    b.constant.block(0, m, m, 1) = cone.b;
    b.constant.block(m, 0, 1, m) = cone.b.transpose();
    b.coefficients.resize(nv);
    for (int i = 0; i < nv; ++i) {
      Eigen::MatrixXd& c = b.coefficients[i];
      c = Eigen::MatrixXd::Zero(m + 1, m + 1);
      c.diagonal().setConstant(cone.g(i));
      c.block(0, m, m, 1) = cone.a.col(i);
      c.block(m, 0, 1, m) = cone.a.col(i).transpose();
    }
    blocks.push_back(std::move(b));
  }

  const Eigen::MatrixXd& g = program.inequality_matrix();
  const Eigen::VectorXd& h = program.inequality_rhs();
  for (int r = 0; r < g.rows(); ++r) {  // h − G y ≥ 0
    d0.push_back(h(r));
    d.push_back(-g.row(r));
  }

  if (!d0.empty()) {
    const int rows = static_cast<int>(d0.size());
    Block b;
    b.diagonal = true;
    b.constant.resize(rows, 1);
    b.coefficients.assign(nv, Eigen::MatrixXd(rows, 1));
    for (int r = 0; r < rows; ++r) {
      b.constant(r, 0) = d0[r];
      for (int i = 0; i < nv; ++i) b.coefficients[i](r, 0) = d[r](i);
    }
    blocks.push_back(std::move(b));
  }
  return blocks;
}

// Rewrites the blocks in terms of z (y = y0 + N z).
void ChangeVariables(const Parametrisation& p, std::vector<Block>& blocks) {
  if (p.identity) return;
  const int nv = static_cast<int>(p.n.rows());
  const int nz = static_cast<int>(p.n.cols());
  for (Block& b : blocks) {
    double scale = 0.0;
    for (const auto& c : b.coefficients) scale = std::max(scale, c.cwiseAbs().maxCoeff());
    for (int i = 0; i < nv; ++i)
      if (p.y0(i) != 0.0) b.constant += p.y0(i) * b.coefficients[i];
    std::vector<Eigen::MatrixXd> z_coefficients(
        nz, Eigen::MatrixXd::Zero(b.constant.rows(), b.constant.cols()));
    for (int j = 0; j < nz; ++j) {
      for (int i = 0; i < nv; ++i)
        if (p.n(i, j) != 0.0) z_coefficients[j] += p.n(i, j) * b.coefficients[i];
      const double cut = kRoundoffTolerance * scale;
      z_coefficients[j] = z_coefficients[j].unaryExpr(
          [cut](double v) { return std::abs(v) <= cut ? 0.0 : v; });
    }
    b.coefficients = std::move(z_coefficients);
  }
}

bool ConstantIsFeasible(const Block& b) {
  const double tol = kConstantTolerance * (1.0 + b.constant.cwiseAbs().maxCoeff());
  if (b.diagonal) return b.constant.minCoeff() >= -tol;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b.constant, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() >= -tol;
}

// ----- the CSDP driver ------------------------------------------------------

// Everything CSDP allocates or is handed for one solve, zero-initialised so
// that the destructor can free a partially built state (free(NULL) and
// free_mat of an empty blockmatrix are no-ops).
struct CsdpWorkspace {
  int n = 0;
  int k = 0;
  blockmatrix C{0, nullptr};
  double* a = nullptr;
  constraintmatrix* constraints = nullptr;
  blockmatrix X{0, nullptr}, Z{0, nullptr};
  double* y = nullptr;
  constraintmatrix fill{nullptr};
  sparseblock** byblocks = nullptr;
  blockmatrix work1{0, nullptr}, work2{0, nullptr}, work3{0, nullptr};
  blockmatrix bestx{0, nullptr}, bestz{0, nullptr};
  blockmatrix cholxinv{0, nullptr}, cholzinv{0, nullptr};
  blockmatrix Zi{0, nullptr}, dZ{0, nullptr}, dX{0, nullptr};
  double* workvec[8] = {};
  double* diagO = nullptr;
  double* besty = nullptr;
  double* O = nullptr;
  double* rhs = nullptr;
  double* dy = nullptr;
  double* dy1 = nullptr;
  double* Fp = nullptr;

  CsdpWorkspace() = default;
  CsdpWorkspace(const CsdpWorkspace&) = delete;
  CsdpWorkspace& operator=(const CsdpWorkspace&) = delete;

  ~CsdpWorkspace() {
    free_mat(work1);
    free_mat(work2);
    free_mat(work3);
    free_mat(Zi);
    free_mat(dZ);
    free_mat(dX);
    free_mat_packed(bestx);
    free_mat_packed(bestz);
    free_mat_packed(cholxinv);
    free_mat_packed(cholzinv);
    for (double* v : workvec) std::free(v);
    std::free(diagO);
    std::free(besty);
    std::free(O);
    std::free(rhs);
    std::free(dy);
    std::free(dy1);
    std::free(Fp);
    std::free(byblocks);
    for (sparseblock* p = fill.blocks; p != nullptr;) {
      sparseblock* next = p->next;
      std::free(p->entries);
      if (p->iindices != p->jindices) std::free(p->iindices);
      std::free(p->jindices);
      std::free(p);
      p = next;
    }
    // C, a, constraints (with their blocks), X, y, Z.
    free_prob(n, k, C, a, constraints, X, y, Z);
  }
};

template <typename T>
T* Allocate(std::size_t count) {
  void* p = std::calloc(count, sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<T*>(p);
}

struct CsdpRun {
  int code = -1;
  double pobj = 0.0;
  double dobj = 0.0;
  Eigen::VectorXd z;
  int iteration_calls = 0;
};

// Solves  min aᵀz  s.t.  Σⱼ zⱼ Aⱼ − C ⪰ 0  with Aⱼ = blocks' coefficients[j]
// and C = −constant. Every variable must have a nonzero entry in some block.
// Must be called with CsdpMutex() held.
CsdpRun RunCsdp(const std::vector<Block>& blocks, const Eigen::VectorXd& a_vector,
                const CsdpOptions& options) {
  CsdpWorkspace ws;
  const int nb = static_cast<int>(blocks.size());
  const int k = static_cast<int>(a_vector.size());

  // C = −F0, block by block; MATRIX blocks are full column-major arrays,
  // DIAG blocks 1-based vectors.
  ws.C.nblocks = nb;
  ws.C.blocks = Allocate<blockrec>(nb + 1);
  int n = 0;
  for (int b = 0; b < nb; ++b) {
    const Block& blk = blocks[b];
    const int s = static_cast<int>(blk.constant.rows());
    blockrec& rec = ws.C.blocks[b + 1];
    rec.blocksize = s;
    n += s;
    if (blk.diagonal) {
      rec.blockcategory = DIAG;
      rec.data.vec = Allocate<double>(s + 1);
      for (int i = 1; i <= s; ++i) rec.data.vec[i] = -blk.constant(i - 1, 0);
    } else {
      rec.blockcategory = MATRIX;
      rec.data.mat = Allocate<double>(static_cast<std::size_t>(s) * s);
      for (int j = 1; j <= s; ++j)
        for (int i = 1; i <= j; ++i) {  // mirror the upper triangle: exactly symmetric
          const double v = -blk.constant(i - 1, j - 1);
          rec.data.mat[ijtok(i, j, s)] = v;
          rec.data.mat[ijtok(j, i, s)] = v;
        }
    }
  }
  ws.n = n;

  ws.a = Allocate<double>(k + 1);
  for (int j = 1; j <= k; ++j) ws.a[j] = a_vector(j - 1);

  // Constraint j: one sparse block per block it enters, upper triangle only,
  // nonzero entries only, 1-based indices, blocks in increasing order.
  ws.constraints = Allocate<constraintmatrix>(k + 1);
  ws.k = k;  // from here free_prob walks constraints[1..k]
  for (int j = 1; j <= k; ++j) {
    sparseblock** tail = &ws.constraints[j].blocks;
    for (int b = 0; b < nb; ++b) {
      const Block& blk = blocks[b];
      const Eigen::MatrixXd& m = blk.coefficients[j - 1];
      const int s = static_cast<int>(blk.constant.rows());
      int count = 0;
      if (blk.diagonal) {
        for (int i = 0; i < s; ++i) count += m(i, 0) != 0.0;
      } else {
        for (int c = 0; c < s; ++c)
          for (int r = 0; r <= c; ++r) count += m(r, c) != 0.0;
      }
      if (count == 0) continue;
      sparseblock* p = Allocate<sparseblock>(1);
      *tail = p;
      tail = &p->next;
      p->entries = Allocate<double>(count + 1);
      p->iindices = Allocate<int>(count + 1);
      p->jindices = Allocate<int>(count + 1);
      p->numentries = count;
      p->blocknum = b + 1;
      p->blocksize = s;
      p->constraintnum = j;
      int e = 0;
      auto put = [&](int i, int jj, double v) {
        ++e;
        p->iindices[e] = i;
        p->jindices[e] = jj;
        p->entries[e] = v;
      };
      if (blk.diagonal) {
        for (int i = 0; i < s; ++i)
          if (m(i, 0) != 0.0) put(i + 1, i + 1, m(i, 0));
      } else {
        for (int c = 0; c < s; ++c)
          for (int r = 0; r <= c; ++r)
            if (m(r, c) != 0.0) put(r + 1, c + 1, m(r, c));
      }
    }
  }

  // What easy_sdp() prepares before sdp(): the dense/sparse choice per
  // constraint block (CSDP's hand-tuned rule: dense when nnz² k² exceeds
  // k s³/8 and nnz > 5; DIAG blocks always sparse), the per-block chains
  // (byblocks[b] → nextbyblock in increasing constraint order), the fill
  // structure, and entries sorted.
  ws.byblocks = Allocate<sparseblock*>(nb + 1);
  std::vector<sparseblock*> last(nb + 1, nullptr);
  for (int j = 1; j <= k; ++j) {
    for (sparseblock* p = ws.constraints[j].blocks; p != nullptr; p = p->next) {
      const double nnz = p->numentries;
      const double s = p->blocksize;
      const bool dense = (1.0 * k * k * nnz * nnz > 0.125 * k * s * s * s) && p->numentries > 5;
      p->issparse = (ws.C.blocks[p->blocknum].blockcategory == DIAG || !dense) ? 1 : 0;
      p->nextbyblock = nullptr;
      if (ws.byblocks[p->blocknum] == nullptr)
        ws.byblocks[p->blocknum] = p;
      else
        last[p->blocknum]->nextbyblock = p;
      last[p->blocknum] = p;
    }
  }

  alloc_mat(ws.C, &ws.work1);
  alloc_mat(ws.C, &ws.work2);
  alloc_mat(ws.C, &ws.work3);
  alloc_mat_packed(ws.C, &ws.bestx);
  alloc_mat_packed(ws.C, &ws.bestz);
  alloc_mat_packed(ws.C, &ws.cholxinv);
  alloc_mat_packed(ws.C, &ws.cholzinv);
  alloc_mat(ws.C, &ws.Zi);
  alloc_mat(ws.C, &ws.dZ);
  alloc_mat(ws.C, &ws.dX);
  const int wlen = std::max(n, k) + 1;
  for (double*& v : ws.workvec) v = Allocate<double>(wlen);
  ws.diagO = Allocate<double>(wlen);
  ws.besty = Allocate<double>(k + 1);
  ws.rhs = Allocate<double>(k + 1);
  ws.dy = Allocate<double>(k + 1);
  ws.dy1 = Allocate<double>(k + 1);
  ws.Fp = Allocate<double>(k + 1);
  const std::size_t ldam = (k % 2 == 0) ? k + 1 : k;  // as sdp() computes it
  ws.O = Allocate<double>(ldam * ldam);

  makefill(k, ws.C, ws.constraints, &ws.fill, ws.work1, /*printlevel=*/0);
  sort_entries(k, ws.C, ws.constraints);

  // CSDP's default starting point: X = αI, Z = βI scaled to the data, y = 0.
  initsoln(n, k, ws.C, ws.a, ws.constraints, &ws.X, &ws.y, &ws.Z);

  paramstruc params;
  params.axtol = options.axtol;
  params.atytol = options.atytol;
  params.objtol = options.objtol;
  params.pinftol = options.pinftol;
  params.dinftol = options.dinftol;
  params.maxiter = options.maxiter;
  params.minstepfrac = options.minstepfrac;
  params.maxstepfrac = options.maxstepfrac;
  params.minstepp = options.minstepp;
  params.minstepd = options.minstepd;
  params.usexzgap = options.usexzgap;
  params.tweakgap = options.tweakgap;
  params.affine = options.affine;
  params.perturbobj = options.perturbobj;
  params.fastmode = options.fastmode;

  CsdpRun run;
  run.z.resize(k);
  g_iteration_calls.store(0, std::memory_order_relaxed);
  g_tracked_y.store(ws.y, std::memory_order_relaxed);
  run.code = sdp(n, k, ws.C, ws.a, /*constant_offset=*/0.0, ws.constraints, ws.byblocks,
                 ws.fill, ws.X, ws.y, ws.Z, ws.cholxinv, ws.cholzinv, &run.pobj, &run.dobj,
                 ws.work1, ws.work2, ws.work3, ws.workvec[0], ws.workvec[1], ws.workvec[2],
                 ws.workvec[3], ws.workvec[4], ws.workvec[5], ws.workvec[6], ws.workvec[7],
                 ws.diagO, ws.bestx, ws.besty, ws.bestz, ws.Zi, ws.O, ws.rhs, ws.dZ, ws.dX,
                 ws.dy, ws.dy1, ws.Fp, /*printlevel=*/0, params);
  g_tracked_y.store(nullptr, std::memory_order_relaxed);
  run.iteration_calls = g_iteration_calls.load(std::memory_order_relaxed);
  for (int j = 1; j <= k; ++j) run.z(j - 1) = ws.y[j];
  return run;
}

// CSDP's "Total Iterations" from the number of iterations begun. sdp() counts
// an iteration when it completes; on codes 1 and 2 (certificate found at the
// top of an iteration) and 5–9 (failure inside one) the last one begun did not
// complete. (When a failure is overridden at the end because the best iterate
// turns out good enough, code 0 or 3, the count can be one above CSDP's.)
int IterationsFromHook(int calls, int code) {
  if (calls == 0) return -1;  // hook not reached: count unknown
  const bool cut_short = code == 1 || code == 2 || (code >= 5 && code <= 9);
  return std::max(0, cut_short ? calls - 1 : calls);
}

SolveStatus StatusOf(int code) {
  switch (code) {
    case 0: return SolveStatus::kOptimal;
    case 1: return SolveStatus::kUnbounded;   // CSDP's primal infeasible: our LMI form is its dual
    case 2: return SolveStatus::kInfeasible;  // CSDP's dual infeasible
    case 3: return SolveStatus::kReducedAccuracy;
    case 4: return SolveStatus::kIterationLimit;
    default: return SolveStatus::kFailed;
  }
}

// CSDP's own words (lib/sdp.c), with what they mean for the program we solve.
std::string MessageOf(int code) {
  switch (code) {
    case 0: return "CSDP 0: success, problem solved to optimality";
    case 1: return "CSDP 1: success, CSDP's primal is infeasible (certificate found); the LMI program, CSDP's dual, is unbounded";
    case 2: return "CSDP 2: success, CSDP's dual is infeasible (certificate found); the LMI program is infeasible";
    case 3: return "CSDP 3: partial success, solved to reduced accuracy (a tolerance missed by a factor below 1000)";
    case 4: return "CSDP 4: failure, maximum iterations reached";
    case 5: return "CSDP 5: failure, stuck at edge of primal feasibility";
    case 6: return "CSDP 6: failure, stuck at edge of dual feasibility";
    case 7: return "CSDP 7: failure, lack of progress";
    case 8: return "CSDP 8: failure, X, Z or O was singular";
    case 9: return "CSDP 9: failure, detected NaN or Inf values";
    case 10: return "CSDP 10: failure, stopped by a signal (user exit)";
    default: return "CSDP " + std::to_string(code) + ": unknown return code";
  }
}

void CheckOptions(const CsdpOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0)) throw SolverError(std::string("csdp: ") + name + " must be > 0");
  };
  positive(o.axtol, "axtol");
  positive(o.atytol, "atytol");
  positive(o.objtol, "objtol");
  positive(o.pinftol, "pinftol");
  positive(o.dinftol, "dinftol");
  positive(o.minstepp, "minstepp");
  positive(o.minstepd, "minstepd");
  if (o.maxiter < 1) throw SolverError("csdp: maxiter must be >= 1");
  if (!(o.minstepfrac > 0.0 && o.minstepfrac <= o.maxstepfrac && o.maxstepfrac < 1.0))
    throw SolverError("csdp: need 0 < minstepfrac <= maxstepfrac < 1");
  auto flag = [](int v, const char* name) {
    if (v != 0 && v != 1) throw SolverError(std::string("csdp: ") + name + " must be 0 or 1");
  };
  flag(o.usexzgap, "usexzgap");
  flag(o.tweakgap, "tweakgap");
  flag(o.affine, "affine");
  flag(o.fastmode, "fastmode");
  if (!(o.perturbobj >= 0.0)) throw SolverError("csdp: perturbobj must be >= 0");
}

}  // namespace

CsdpSolver::CsdpSolver(const CsdpOptions& options) : options_(options) {
  CheckOptions(options_);
}

SolveResult CsdpSolver::Solve(const ConvexProgram& program) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Clock::duration waited{0};
  SolveResult result;
  auto finish = [&](SolveResult& r) -> SolveResult {
    r.seconds = std::chrono::duration<double>(Clock::now() - start - waited).count();
    return std::move(r);
  };

  const int nv = program.num_variables();
  const Eigen::VectorXd& c = program.objective();

  // 1. Equalities: y = y0 + N z.
  const Parametrisation param = EliminateEqualities(program);
  if (!param.error.empty()) {
    result.status = SolveStatus::kInfeasible;
    result.solver_message = "not sent to CSDP: " + param.error;
    result.iterations = 0;
    return finish(result);
  }
  const int nz = param.identity ? nv : static_cast<int>(param.n.cols());
  Eigen::VectorXd c_z = param.identity ? c : Eigen::VectorXd(param.n.transpose() * c);
  if (!param.identity) {
    const double cut = kRoundoffTolerance * c.cwiseAbs().maxCoeff();
    for (int j = 0; j < nz; ++j)
      if (std::abs(c_z(j)) <= cut) c_z(j) = 0.0;
  }

  // 2. Blocks in terms of z.
  std::vector<Block> blocks = BuildBlocks(program);
  ChangeVariables(param, blocks);

  // 3. Variables that appear in no block are fixed at 0 (CSDP exits on an
  //    empty constraint); with a nonzero objective the program is unbounded.
  std::vector<int> active;
  bool free_direction = false;
  for (int j = 0; j < nz; ++j) {
    bool appears = false;
    for (const Block& b : blocks)
      if ((b.coefficients[j].array() != 0.0).any()) {
        appears = true;
        break;
      }
    if (appears)
      active.push_back(j);
    else if (c_z(j) != 0.0)
      free_direction = true;
  }

  // 4. Keep only the active variables; blocks (DIAG rows) that none of them
  //    enters are constant conditions, checked here and dropped.
  std::vector<Block> csdp_blocks;
  for (Block& b : blocks) {
    auto enters = [&](int r, int col) {
      for (int j : active)
        if (b.coefficients[j](r, col) != 0.0) return true;
      return false;
    };
    Block kept;
    kept.diagonal = b.diagonal;
    if (b.diagonal) {
      std::vector<int> rows;
      for (int r = 0; r < b.constant.rows(); ++r) {
        if (enters(r, 0)) {
          rows.push_back(r);
        } else if (b.constant(r, 0) <
                   -kConstantTolerance * (1.0 + std::abs(b.constant(r, 0)))) {
          result.status = SolveStatus::kInfeasible;
          result.solver_message = "not sent to CSDP: a linear constraint that no free variable enters is violated";
          result.iterations = 0;
          return finish(result);
        }
      }
      if (rows.empty()) continue;
      const int s = static_cast<int>(rows.size());
      kept.constant.resize(s, 1);
      for (int i = 0; i < s; ++i) kept.constant(i, 0) = b.constant(rows[i], 0);
      for (int j : active) {
        Eigen::MatrixXd col(s, 1);
        for (int i = 0; i < s; ++i) col(i, 0) = b.coefficients[j](rows[i], 0);
        kept.coefficients.push_back(std::move(col));
      }
    } else {
      bool any = false;
      for (int j : active) any = any || (b.coefficients[j].array() != 0.0).any();
      if (!any) {
        if (!ConstantIsFeasible(b)) {
          result.status = SolveStatus::kInfeasible;
          result.solver_message = "not sent to CSDP: an LMI or cone that no free variable enters is violated";
          result.iterations = 0;
          return finish(result);
        }
        continue;
      }
      kept.constant = std::move(b.constant);
      for (int j : active) kept.coefficients.push_back(std::move(b.coefficients[j]));
    }
    csdp_blocks.push_back(std::move(kept));
  }

  auto to_y = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    return param.identity ? z : Eigen::VectorXd(param.y0 + param.n * z);
  };

  // 5. Nothing left for CSDP (it needs k ≥ 1): the point y0 is feasible.
  if (active.empty()) {
    result.iterations = 0;
    if (free_direction) {
      result.status = SolveStatus::kUnbounded;
      result.solver_message = "not sent to CSDP: a variable that appears in no constraint has a nonzero objective";
      return finish(result);
    }
    result.status = SolveStatus::kOptimal;
    result.solver_message = "not sent to CSDP: no variable appears in any constraint";
    result.y = to_y(Eigen::VectorXd::Zero(nz));
    result.objective = c.dot(result.y);
    result.dual_objective = result.objective;
    return finish(result);
  }

  // 6. CSDP: a = −c (CSDP minimises aᵀz), Aⱼ = Fⱼ, C = −F0.
  const int k = static_cast<int>(active.size());
  Eigen::VectorXd a(k);
  for (int j = 0; j < k; ++j) a(j) = -c_z(active[j]);

  CsdpRun run;
  {
    const auto before_lock = Clock::now();
    std::lock_guard<std::mutex> lock(CsdpMutex());
    waited = Clock::now() - before_lock;
    SingleThreadedBlas single_thread;
    run = RunCsdp(csdp_blocks, a, options_);
  }

  result.solver_code = run.code;
  result.solver_message = MessageOf(run.code);
  result.status = StatusOf(run.code);
  result.iterations = IterationsFromHook(run.iteration_calls, run.code);

  if (free_direction) {
    // The rest decides feasibility; a feasible point with a free improving
    // direction means unbounded.
    if (IsUsable(result.status) || result.status == SolveStatus::kUnbounded) {
      result.status = SolveStatus::kUnbounded;
      result.solver_message += "; a variable that appears in no constraint has a nonzero objective: unbounded";
    }
    return finish(result);
  }
  if (!IsUsable(result.status)) return finish(result);

  Eigen::VectorXd z = Eigen::VectorXd::Zero(nz);
  for (int j = 0; j < k; ++j) z(active[j]) = run.z(j);
  result.y = to_y(z);
  result.objective = c.dot(result.y);
  // CSDP's primal value bounds its dual from below: tr(CX) ≤ aᵀz = −c_zᵀz,
  // so −pobj (+ cᵀy0) bounds our maximum from above.
  result.dual_objective = (param.identity ? 0.0 : c.dot(param.y0)) - run.pobj;
  return finish(result);
}

}  // namespace gig
