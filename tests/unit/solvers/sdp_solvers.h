// The SDP solvers that every solver-generic test runs on, by plugin name. A
// new solver joins every parametrised test (here, in the MAS tests and in the
// cross-checks) by adding its name to SdpSolverNames() and one line to
// MakeSdpSolver().
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "csdp_solver.h"
#include "gig/solver.h"
#include "sdpa_solver.h"

namespace gig::testing_solvers {

inline const std::vector<std::string>& SdpSolverNames() {
  static const std::vector<std::string> names{"csdp", "sdpa"};
  return names;
}

// The solver's default iteration limit (both plugins' defaults today).
inline constexpr int kDefaultMaxIterations = 100;

// The solver `name` with its defaults, or with an iteration limit when
// `max_iterations` > 0.
inline std::unique_ptr<ConicSolver> MakeSdpSolver(const std::string& name, int max_iterations = 0) {
  if (name == "csdp") {
    CsdpOptions o;
    if (max_iterations > 0) o.maxiter = max_iterations;
    return std::make_unique<CsdpSolver>(o);
  }
  if (name == "sdpa") {
    SdpaOptions o;
    if (max_iterations > 0) o.maxIteration = max_iterations;
    return std::make_unique<SdpaSolver>(o);
  }
  throw std::invalid_argument("no SDP solver named '" + name + "' in tests/unit/solvers/sdp_solvers.h");
}

// For INSTANTIATE_TEST_SUITE_P: the test name suffix is the solver's name.
struct SolverName {
  template <typename Info>
  std::string operator()(const Info& info) const {
    return info.param;
  }
};

}  // namespace gig::testing_solvers
