// gig::SingleThreadedBlas: runs OpenBLAS with one thread for its lifetime (a
// no-op with another BLAS). Debian's OpenBLAS is multi-threaded and makes the
// small dense solves gig does slower on few cores. The thread count is
// process-wide, so it is changed only under the native numerics lock
// (native_lock.h), which the constructor asks for as proof. It lives in libgig
// beside the lock so that solver plugins and games (a dense eigen-solve) share
// one, and no game depends on a solver plugin.
#pragma once

#include "gig/native_lock.h"
#include "gig/plugin_object.h"

namespace gig {

class GIG_API SingleThreadedBlas {
 public:
  explicit SingleThreadedBlas(const NativeNumericsLock& held);
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;

 private:
  int previous_ = 1;
};

}  // namespace gig
