// The native numerics lock (gig/native_lock.h): CSDP, SDPA and Ipopt, each
// both linked into this test and loaded as its plugin (two copies of every
// adapter), solving from several threads at once. Every answer is checked
// against its closed form, and the process-wide state the solvers touch
// (std::cout, which SDPA redirects while it solves) is as it was. Run under
// ThreadSanitizer by `make test-tsan`.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "csdp_solver.h"
#include "gig/config.h"
#include "gig/native_lock.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "ipopt_solver.h"
#include "sdpa_solver.h"
#include "solver_from_yaml.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing_solvers::Plugins;

std::shared_ptr<Solver> PluginSolver(const std::string& name) {
  Document doc = LoadDocumentString("solver: {plugin: " + name + "}", "<test>");
  SlotSection slot = ValidateSlot(Plugins(), kind::kSolver, doc.root["solver"], "solver", doc.source);
  return CreateFromSlot<Solver>(Plugins(), kind::kSolver, slot, nullptr);
}

// max cᵀx  s.t.  l ≤ x ≤ u: x = u where c > 0, else l. Its one diagonal
// block of 2n entries makes a sparse Schur complement.
struct BoxLp {
  explicit BoxLp(int n) : program(n) {}
  ConvexProgram program;
  Eigen::VectorXd optimum;
};

BoxLp RandomBoxLp(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  BoxLp lp(n);
  lp.optimum.resize(n);
  for (int i = 0; i < n; ++i) {
    const double lower = uniform(rng) - 1.0, upper = uniform(rng) + 1.0;
    double c = uniform(rng);
    if (std::abs(c) < 0.1) c = 0.5;
    lp.program.objective()(i) = c;
    Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
    e(i) = 1.0;
    lp.program.AddInequality(e, upper);
    lp.program.AddInequality(-e, -lower);
    lp.optimum(i) = c > 0 ? upper : lower;
  }
  return lp;
}

// Checks one SDP answer against its known optimum y*; "" when right.
std::string CheckSdp(const SolveResult& r, const Eigen::VectorXd& optimum, const std::string& who) {
  if (!IsUsable(r.status)) return who + ": status " + ToString(r.status) + " (" + r.solver_message + ")";
  if (r.y.size() != optimum.size() || !r.y.allFinite()) return who + ": no finite answer of the right size";
  const double error = (r.y - optimum).lpNorm<Eigen::Infinity>();
  if (!(error <= 1e-5)) return who + ": off the optimum by " + std::to_string(error);
  return "";
}

// min ½‖x − p‖²  s.t.  aᵀx ≤ b: x = p − max(0, aᵀp − b)/‖a‖² a.
struct Projection {
  explicit Projection(int n) : program(n) {}
  NonlinearProgram program;
  Eigen::VectorXd optimum;
};

Projection RandomProjection(int n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd p(n), a(n);
  for (int i = 0; i < n; ++i) {
    p(i) = normal(rng) + 2.0;
    a(i) = normal(rng);
  }
  const double b = a.dot(p) - 1.0 - std::abs(normal(rng));  // p outside: the constraint is active
  Projection proj(n);
  SmoothFunction f;
  f.value = [p](const Eigen::VectorXd& x) { return 0.5 * (x - p).squaredNorm(); };
  f.gradient = [p](const Eigen::VectorXd& x, Eigen::VectorXd& g) { g = x - p; };
  f.hessian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& h) {
    h = Eigen::MatrixXd::Identity(x.size(), x.size());
  };
  proj.program.SetObjective(f);
  SmoothFunction g;
  g.value = [a](const Eigen::VectorXd& x) { return a.dot(x); };
  g.gradient = [a](const Eigen::VectorXd&, Eigen::VectorXd& grad) { grad = a; };
  g.hessian = [](const Eigen::VectorXd&, Eigen::MatrixXd&) {};
  g.label = "half-space";
  proj.program.AddConstraint(g, -kInfinity, b);
  proj.optimum = p - (a.dot(p) - b) / a.squaredNorm() * a;
  return proj;
}

// Ipopt may report success after an aborted factorisation: the point itself
// is checked.
std::string CheckNlp(const NonlinearResult& r, const Projection& proj, const std::string& who) {
  if (!IsUsable(r.status)) return who + ": status " + ToString(r.status) + " (" + r.solver_message + ")";
  if (r.y.size() != proj.optimum.size() || !r.y.allFinite()) return who + ": no finite answer of the right size";
  if (!(proj.program.MaxViolation(r.y) <= 1e-6)) return who + ": infeasible answer";
  const double error = (r.y - proj.optimum).lpNorm<Eigen::Infinity>();
  if (!(error <= 1e-5)) return who + ": off the projection by " + std::to_string(error);
  return "";
}

// One thread's work: `rounds` fresh programs for one solver, every answer checked.
std::vector<std::string> SolveSdps(Solver& solver, const std::string& who, unsigned seed, int rounds) {
  std::mt19937 rng(seed);
  std::vector<std::string> errors;
  for (int k = 0; k < rounds; ++k) {
    if (k % 2 == 0) {
      const Eigen::MatrixXd m = RandomSymmetric(6, rng);
      Eigen::VectorXd optimum(1);
      optimum(0) = MinEigenvalue(m);
      const std::string e = CheckSdp(AsConic(solver).Solve(MinEigenvalueProgram(m)), optimum, who + " λ_min");
      if (!e.empty()) errors.push_back(e);
    } else {
      const BoxLp lp = RandomBoxLp(24, rng);
      const std::string e = CheckSdp(AsConic(solver).Solve(lp.program), lp.optimum, who + " box LP");
      if (!e.empty()) errors.push_back(e);
    }
  }
  return errors;
}

std::vector<std::string> SolveNlps(Solver& solver, const std::string& who, unsigned seed, int rounds) {
  std::mt19937 rng(seed);
  std::vector<std::string> errors;
  for (int k = 0; k < rounds; ++k) {
    const Projection proj = RandomProjection(8, rng);
    const std::string e = CheckNlp(AsNonlinear(solver).Solve(proj.program), proj, who);
    if (!e.empty()) errors.push_back(e);
  }
  return errors;
}

// MUMPS stops the process with exit(0) when its state is corrupted ("PB
// allocation in DMUMPS_LOAD_INIT"), which a test runner would count as a
// pass: while this is alive, exit() fails the process instead.
std::atomic<bool> g_exit_is_failure{false};

class ExitIsFailure {
 public:
  ExitIsFailure() {
    static const int registered = std::atexit([] {
      if (g_exit_is_failure) {
        std::fputs("exit() called while native solvers were running\n", stderr);
        std::_Exit(70);
      }
    });
    (void)registered;
    g_exit_is_failure = true;
  }
  ~ExitIsFailure() { g_exit_is_failure = false; }
};

TEST(NativeNumericsLock, SolversOfEveryKindAndCopyRunTogether) {
  const ExitIsFailure exit_is_failure;
  struct Worker {
    std::string who;
    std::shared_ptr<Solver> solver;
    bool nonlinear;
  };
  const std::vector<Worker> workers = {
      {"csdp (linked)", std::make_shared<CsdpSolver>(), false},
      {"csdp (plugin)", PluginSolver("csdp"), false},
      {"sdpa (linked)", std::make_shared<SdpaSolver>(), false},
      {"sdpa (plugin)", PluginSolver("sdpa"), false},
      {"ipopt (linked)", std::make_shared<IpoptSolver>(), true},
      {"ipopt (plugin)", PluginSolver("ipopt"), true},
  };
  std::streambuf* const cout_before = std::cout.rdbuf();
  constexpr int kRounds = 12;
  // Each worker twice, so that two threads also share one solver object.
  std::vector<std::future<std::vector<std::string>>> results;
  for (int copy = 0; copy < 2; ++copy) {
    for (size_t i = 0; i < workers.size(); ++i) {
      const Worker& w = workers[i];
      const unsigned seed = static_cast<unsigned>(100 * copy + i);
      results.push_back(std::async(std::launch::async, [&w, seed] {
        return w.nonlinear ? SolveNlps(*w.solver, w.who, seed, kRounds)
                           : SolveSdps(*w.solver, w.who, seed, kRounds);
      }));
    }
  }
  int wrong = 0;
  for (auto& f : results) {
    for (const std::string& e : f.get()) {
      ADD_FAILURE() << e;
      ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << results.size() * kRounds << " solves";
  EXPECT_EQ(std::cout.rdbuf(), cout_before) << "std::cout was left redirected";
}

// Each adapter waits for the one lock: while this thread holds it, a solve on
// another thread cannot finish; once released, it does.
void ExpectWaitsForTheLock(const std::function<void()>& solve, const std::string& who) {
  std::atomic<bool> done{false};
  std::thread worker;
  {
    const NativeNumericsLock lock;
    worker = std::thread([&] {
      solve();
      done = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(done) << who << " solved while another thread held the native numerics lock";
  }
  worker.join();
  EXPECT_TRUE(done) << who;
}

TEST(NativeNumericsLock, EveryAdapterTakesIt) {
  std::mt19937 rng(7);
  const ConvexProgram sdp = MinEigenvalueProgram(RandomSymmetric(4, rng));
  const Projection nlp = RandomProjection(3, rng);
  for (const std::string name : {"csdp", "sdpa"}) {
    const std::shared_ptr<Solver> solver = PluginSolver(name);
    ExpectWaitsForTheLock([&] { AsConic(*solver).Solve(sdp); }, name + " (plugin)");
  }
  CsdpSolver csdp;
  ExpectWaitsForTheLock([&] { csdp.Solve(sdp); }, "csdp (linked)");
  SdpaSolver sdpa;
  ExpectWaitsForTheLock([&] { sdpa.Solve(sdp); }, "sdpa (linked)");
  const std::shared_ptr<Solver> ipopt = PluginSolver("ipopt");
  ExpectWaitsForTheLock([&] { AsNonlinear(*ipopt).Solve(nlp.program); }, "ipopt (plugin)");
  auto linked = std::make_unique<IpoptSolver>();
  ExpectWaitsForTheLock([&] { AsNonlinear(*linked).Solve(nlp.program); }, "ipopt (linked)");
  // Releasing Ipopt's application frees its MUMPS instance, a MUMPS call.
  ExpectWaitsForTheLock([&] { linked.reset(); }, "ipopt's destructor");
}

TEST(NativeNumericsLock, IsRecursiveOnOneThread) {
  const NativeNumericsLock outer;
  CsdpSolver csdp;
  std::mt19937 rng(3);
  const Eigen::MatrixXd m = RandomSymmetric(3, rng);
  Eigen::VectorXd optimum(1);
  optimum(0) = MinEigenvalue(m);
  EXPECT_EQ(CheckSdp(csdp.Solve(MinEigenvalueProgram(m)), optimum, "csdp"), "");
}

}  // namespace
}  // namespace gig
