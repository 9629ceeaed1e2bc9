// Checks of gig's own invariants that are too costly, or too unexpected, to
// keep in a release build: in a debug build (NDEBUG not defined, as in the
// sanitizer builds) a broken invariant prints where and what, and aborts, so
// that a test sees a crash instead of a silently weaker result. In a release
// build the condition is not evaluated, and the caller's safe fallback runs.
#pragma once

#include <cstdio>
#include <cstdlib>

#ifdef NDEBUG
#define GIG_DEBUG_CHECK(condition, what) ((void)0)
#else
#define GIG_DEBUG_CHECK(condition, what)                                              \
  do {                                                                                \
    if (!(condition)) {                                                               \
      std::fprintf(stderr, "gig internal error at %s:%d: %s (%s)\n", __FILE__, __LINE__, \
                   what, #condition);                                                 \
      std::abort();                                                                   \
    }                                                                                 \
  } while (false)
#endif
