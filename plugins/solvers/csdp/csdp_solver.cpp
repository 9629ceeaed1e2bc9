// gig::CsdpSolver: the block form of a gig::ConvexProgram (block_form.h) in
// CSDP's data structures, our own driver around CSDP's sdp() (in place of easy_sdp, which reads
// param.csdp from the working directory and prints), and the mapping of CSDP's
// answer back. See csdp_solver.h for the formulation.
#include "csdp_solver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "block_form.h"
#include "gig/error.h"
#include "gig/native_lock.h"
#include "gig/single_threaded_blas.h"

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
// Must be called with the native numerics lock held (CSDP's static state).
CsdpRun RunCsdp(const std::vector<sdp::Block>& blocks, const Eigen::VectorXd& a_vector,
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
    const sdp::Block& blk = blocks[b];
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
      const sdp::Block& blk = blocks[b];
      const SparseMatrix& m = blk.coefficients[j - 1];
      const int s = static_cast<int>(blk.constant.rows());
      int count = 0;
      sdp::ForEachUpperEntry(blk, m, [&](int, int, double) { ++count; });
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
      sdp::ForEachUpperEntry(blk, m, [&](int i, int jj, double v) {
        ++e;
        p->iindices[e] = i + 1;
        p->jindices[e] = jj + 1;
        p->entries[e] = v;
      });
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
  run.code = ::sdp(n, k, ws.C, ws.a, /*constant_offset=*/0.0, ws.constraints, ws.byblocks,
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


}  // namespace

CsdpSolver::CsdpSolver(const CsdpOptions& options) : options_(options) {
  CsdpOptionBinding().Check(options_);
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

  // 1. The block form: equalities eliminated, cones as arrow blocks, linear
  //    rows in one DIAG block, unused variables and constant blocks dropped.
  //    (CSDP needs at least one variable, so a program with none left is
  //    decided here.)
  const sdp::BlockForm form = sdp::ReduceToBlocks(program);
  if (auto decided = sdp::DecidedWithoutSolver(form, program, "CSDP")) return finish(*decided);

  // 2. CSDP: a = −c (CSDP minimises aᵀz), Aⱼ = Fⱼ, C = −F0.
  const Eigen::VectorXd a = -form.objective;
  CsdpRun run;
  {
    const auto before_lock = Clock::now();
    const NativeNumericsLock lock;
    waited = Clock::now() - before_lock;
    const SingleThreadedBlas single_thread(lock);
    run = RunCsdp(form.blocks, a, options_);
  }

  result.solver_code = run.code;
  result.solver_message = MessageOf(run.code);
  result.status = StatusOf(run.code);
  result.iterations = IterationsFromHook(run.iteration_calls, run.code);

  if (form.free_direction) {
    // The rest decides feasibility; a feasible point with a free improving
    // direction means unbounded.
    if (IsUsable(result.status) || result.status == SolveStatus::kUnbounded) {
      result.status = SolveStatus::kUnbounded;
      result.solver_message += "; a variable that appears in no constraint has a nonzero objective: unbounded";
    }
    return finish(result);
  }
  if (!IsUsable(result.status)) return finish(result);

  result.y = form.ToY(run.z);
  result.objective = program.objective().dot(result.y);
  // CSDP's primal value bounds its dual from below: tr(CX) ≤ aᵀz = −c_zᵀz,
  // so −pobj (+ cᵀy0) bounds our maximum from above.
  result.dual_objective = form.objective_offset - run.pobj;
  return finish(result);
}

}  // namespace gig
