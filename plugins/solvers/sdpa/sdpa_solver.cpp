// gig::SdpaSolver: the block form (block_form.h) handed to SDPA's callable
// library, and SDPA's phase mapped back. See sdpa_solver.h.
#include "sdpa_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "block_form.h"
#include "gig/error.h"
#include "gig/native_lock.h"
#include "gig/single_threaded_blas.h"

// SDPA's headers declare `using namespace std` and short macros: keep them
// after everything else and in this file only.
#include <sdpa_call.h>

namespace gig {
namespace {

// SDPA writes some messages (rMessage) on std::cout; collect them instead.
// Only std::cout is redirected, and only under the native numerics lock.
class CoutCapture {
 public:
  CoutCapture() : previous_(std::cout.rdbuf(buffer_.rdbuf())) {}
  ~CoutCapture() { std::cout.rdbuf(previous_); }
  CoutCapture(const CoutCapture&) = delete;
  CoutCapture& operator=(const CoutCapture&) = delete;
  std::string Text() const { return buffer_.str(); }

 private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
};

struct SdpaRun {
  SDPA::PhaseType phase = SDPA::noINFO;
  std::string phase_name;
  int iterations = 0;
  double pobj = 0.0;  // SDPA's primal objective: −(our objective)
  double dobj = 0.0;  // SDPA's dual objective
  double primal_error = 0.0;
  double dual_error = 0.0;
  Eigen::VectorXd x;  // SDPA's primal x: our active variables
  std::string said;   // what SDPA wrote on std::cout
};

SDPA::PhaseType PhaseFromName(const std::string& name) {
  static const std::pair<const char*, SDPA::PhaseType> kPhases[] = {
      {"noINFO", SDPA::noINFO}, {"pFEAS", SDPA::pFEAS},           {"dFEAS", SDPA::dFEAS},
      {"pdFEAS", SDPA::pdFEAS}, {"pdINF", SDPA::pdINF},           {"pFEAS_dINF", SDPA::pFEAS_dINF},
      {"pINF_dFEAS", SDPA::pINF_dFEAS}, {"pdOPT", SDPA::pdOPT}, {"pUNBD", SDPA::pUNBD},
      {"dUNBD", SDPA::dUNBD}};
  for (const auto& [n, phase] : kPhases)
    if (name == n) return phase;
  return SDPA::noINFO;
}

// SDPA's relative duality gap (its own definition, used for pdOPT).
double RelativeGap(double p, double d) {
  return std::abs(p - d) / std::max(1.0, 0.5 * (std::abs(p) + std::abs(d)));
}

// Must be called with the native numerics lock held (SDPA's and MUMPS's
// static state, std::cout).
SdpaRun RunSdpa(const sdp::BlockForm& form, const SdpaOptions& o) {
  const int m = static_cast<int>(form.active.size());
  const int nb = static_cast<int>(form.blocks.size());
  CoutCapture capture;
  auto sdpa = std::make_unique<SDPA>();
  sdpa->setDisplay(nullptr);
  sdpa->setResultFile(nullptr);
  sdpa->setParameterType(SDPA::PARAMETER_DEFAULT);
  sdpa->setParameterMaxIteration(o.maxIteration);
  sdpa->setParameterEpsilonStar(o.epsilonStar);
  sdpa->setParameterLambdaStar(o.lambdaStar);
  sdpa->setParameterOmegaStar(o.omegaStar);
  sdpa->setParameterLowerBound(o.lowerBound);
  sdpa->setParameterUpperBound(o.upperBound);
  sdpa->setParameterBetaStar(o.betaStar);
  sdpa->setParameterBetaBar(o.betaBar);
  sdpa->setParameterGammaStar(o.gammaStar);
  sdpa->setParameterEpsilonDash(o.epsilonDash);
  sdpa->setNumThreads(1);

  sdpa->inputConstraintNumber(m);
  sdpa->inputBlockNumber(nb);
  for (int b = 0; b < nb; ++b) {
    const sdp::Block& blk = form.blocks[b];
    // SDPA's convention: an LP block has a negative size.
    sdpa->inputBlockSize(b + 1, blk.diagonal ? -blk.size() : blk.size());
    sdpa->inputBlockType(b + 1, blk.diagonal ? SDPA::LP : SDPA::SDP);
  }
  sdpa->initializeUpperTriangleSpace();
  for (int k = 0; k < m; ++k) sdpa->inputCVec(k + 1, -form.objective(k));

  // F0 = −constant (dense); Fₖ = coefficients[k]; upper triangle, nonzeros only.
  for (int b = 0; b < nb; ++b) {
    const sdp::Block& blk = form.blocks[b];
    const Eigen::MatrixXd& f0 = blk.constant;
    const int s = blk.size();
    if (blk.diagonal) {
      for (int i = 0; i < s; ++i)
        if (f0(i, 0) != 0.0) sdpa->inputElement(0, b + 1, i + 1, i + 1, -f0(i, 0));
    } else {
      for (int c = 0; c < s; ++c)
        for (int r = 0; r <= c; ++r)
          if (f0(r, c) != 0.0) sdpa->inputElement(0, b + 1, r + 1, c + 1, -f0(r, c));
    }
    for (int k = 0; k < m; ++k)
      sdp::ForEachUpperEntry(blk, blk.coefficients[k], [&](int r, int c, double v) {
        sdpa->inputElement(k + 1, b + 1, r + 1, c + 1, v);
      });
  }
  sdpa->initializeUpperTriangle();
  sdpa->initializeSolve();
  sdpa->solve();

  SdpaRun run;
  // The phase by its name: in SDPA 7.3.16 getPhaseValue() returns the phase
  // of SDPA's internal, primal-dual reversed problem (pUNBD for dUNBD, ...),
  // getPhaseString() the phase of the documented problem.
  char phase_name[64] = {};
  sdpa->getPhaseString(phase_name);
  run.phase_name = phase_name;
  run.phase_name.erase(run.phase_name.find_last_not_of(' ') + 1);
  run.phase = PhaseFromName(run.phase_name);
  run.iterations = sdpa->getIteration();
  run.pobj = sdpa->getPrimalObj();
  run.dobj = sdpa->getDualObj();
  run.primal_error = sdpa->getPrimalError();
  run.dual_error = sdpa->getDualError();
  const double* x = sdpa->getResultXVec();
  run.x.resize(m);
  for (int k = 0; k < m; ++k) run.x(k) = x[k];
  sdpa.reset();  // SDPA's destructor frees its storage
  run.said = capture.Text();
  std::replace(run.said.begin(), run.said.end(), '\n', ' ');
  run.said.erase(run.said.find_last_not_of(' ') + 1);
  return run;
}

std::string Scientific(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", v);
  return buffer;
}

// SDPA's phase, in terms of the program we solve (SDPA's primal).
std::string PhaseMeaning(SDPA::PhaseType phase) {
  switch (phase) {
    case SDPA::pdOPT: return "optimal";
    case SDPA::pdFEAS: return "primal and dual feasible, gap not closed";
    case SDPA::pFEAS: return "only the primal (the LMI program) found feasible";
    case SDPA::dFEAS: return "only the dual found feasible";
    case SDPA::pdINF: return "primal and dual infeasible: the LMI program is infeasible";
    case SDPA::pFEAS_dINF: return "primal feasible, dual infeasible: the LMI program is unbounded";
    case SDPA::pINF_dFEAS: return "primal infeasible, dual feasible: the LMI program is infeasible";
    case SDPA::pUNBD: return "primal unbounded (objective below lowerBound): the LMI program is unbounded";
    case SDPA::dUNBD: return "dual unbounded (objective above upperBound): the LMI program is infeasible";
    case SDPA::noINFO: return "no information";
  }
  return "unknown phase";
}


}  // namespace

SdpaSolver::SdpaSolver(const SdpaOptions& options) : options_(options) {
  SdpaOptionBinding().Check(options_);
}

SolveResult SdpaSolver::Solve(const ConvexProgram& program) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Clock::duration waited{0};
  SolveResult result;
  auto finish = [&](SolveResult& r) -> SolveResult {
    r.seconds = std::chrono::duration<double>(Clock::now() - start - waited).count();
    return std::move(r);
  };

  const sdp::BlockForm form = sdp::ReduceToBlocks(program);
  if (auto decided = sdp::DecidedWithoutSolver(form, program, "SDPA")) return finish(*decided);

  SdpaRun run;
  {
    const auto before_lock = Clock::now();
    const NativeNumericsLock lock;
    waited = Clock::now() - before_lock;
    const SingleThreadedBlas single_thread(lock);
    run = RunSdpa(form, options_);
  }

  const double gap = RelativeGap(run.pobj, run.dobj);
  result.solver_code = static_cast<int>(run.phase);
  result.iterations = run.iterations;
  std::string message = "SDPA " + run.phase_name + ": " + PhaseMeaning(run.phase);
  switch (run.phase) {
    case SDPA::pdOPT:
      result.status = SolveStatus::kOptimal;
      break;
    case SDPA::pdFEAS:
      if (gap <= options_.accept_gap) {
        result.status = SolveStatus::kOptimal;
        message += "; accepted as optimal: relative gap " + Scientific(gap) +
                   " <= accept_gap " + Scientific(options_.accept_gap);
      } else {
        result.status = run.iterations >= options_.maxIteration ? SolveStatus::kIterationLimit
                                                                : SolveStatus::kFailed;
        message += "; not accepted: relative gap " + Scientific(gap) + " > accept_gap " +
                   Scientific(options_.accept_gap);
      }
      break;
    case SDPA::pUNBD:
    case SDPA::pFEAS_dINF:
      result.status = SolveStatus::kUnbounded;
      break;
    case SDPA::dUNBD:
    case SDPA::pINF_dFEAS:
    case SDPA::pdINF:
      result.status = SolveStatus::kInfeasible;
      break;
    default:
      result.status = run.iterations >= options_.maxIteration ? SolveStatus::kIterationLimit
                                                              : SolveStatus::kFailed;
      break;
  }
  if (result.status == SolveStatus::kIterationLimit)
    message += "; maximum iterations (" + std::to_string(options_.maxIteration) + ") reached";
  if (!run.said.empty()) message += " (SDPA said: " + run.said + ")";
  result.solver_message = message;

  if (form.free_direction) {
    // The blocks decide feasibility; a feasible point with a free improving
    // direction means unbounded.
    if (IsUsable(result.status) || result.status == SolveStatus::kUnbounded) {
      result.status = SolveStatus::kUnbounded;
      result.solver_message +=
          "; a variable that appears in no constraint has a nonzero objective: unbounded";
    }
    return finish(result);
  }
  if (!IsUsable(result.status)) return finish(result);

  result.y = form.ToY(run.x);
  result.objective = program.objective().dot(result.y);
  // SDPA's dual objective bounds its primal minimum from below, so its
  // negative bounds our maximum from above.
  result.dual_objective = form.objective_offset - run.dobj;
  return finish(result);
}

}  // namespace gig
