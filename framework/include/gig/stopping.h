// Stopping a run part way, when asked (gig run: SIGINT, SIGTERM). The request
// is a flag holding the signal number (0: none), set from a signal handler;
// the run checks it between solves and after every step, and long searches
// inside a solve (an exact attacker's branch and bound, an equilibrium
// enumeration, a solver's rounds) check the process's flag as they go; either
// stops by throwing Interrupted. Steps already recorded are complete; the
// step under way is dropped.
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

// The process's stop request: gig's SIGINT and SIGTERM handlers set it (the
// gig program's runs also take it as RunOptions::stop). One flag for the
// whole process, plugins included (they link this library), so that a search
// anywhere can ask without being handed a flag.
GIG_API StopFlag& ProcessStopFlag();
// Whether the process was asked to stop: one atomic load, cheap enough to
// ask at every node of a search.
GIG_API bool StopRequested();
// Throws Interrupted (with the signal) when the process was asked to stop.
// Safe to throw from a plugin's search: the run records its steps so far
// with status "interrupted", as it does between solves.
GIG_API void ThrowIfStopRequested();

// `solver` that checks `flag` before every solve.
GIG_API std::shared_ptr<Solver> StoppableSolver(std::shared_ptr<Solver> solver,
                                                const StopFlag* flag);

}  // namespace gig
