// Stopping a run part way, when asked (gig run: SIGINT, SIGTERM). The request
// is a flag holding the signal number (0: none), set from a signal handler;
// the run checks it between solves and after every step, and stops there by
// throwing Interrupted. Steps already recorded are complete; the step under
// way is dropped.
#pragma once

#include <atomic>
#include <memory>

#include "gig/error.h"
#include "gig/solver.h"

namespace gig {

using StopFlag = std::atomic<int>;
static_assert(StopFlag::is_always_lock_free, "a signal handler must be able to set it");

class GIG_API Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  ~Interrupted() override;
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted when `flag` is set (a null flag is never set).
GIG_API void ThrowIfStopRequested(const StopFlag* flag);

// `solver` that checks `flag` before every solve.
GIG_API std::shared_ptr<Solver> StoppableSolver(std::shared_ptr<Solver> solver,
                                                const StopFlag* flag);

}  // namespace gig
