// gig::NativeNumericsLock: the one process-wide critical section for native
// numerical libraries.
//
// CSDP, SDPA and Ipopt with MUMPS keep static state and are not re-entrant;
// SDPA and Ipopt share one copy of MUMPS (libdmumps_seq); every solver holds
// OpenBLAS to one thread by changing its process-wide thread count; SDPA
// redirects the process-wide std::cout. So a solve in any of them may not
// overlap a solve in any other, nor in a second copy of the same adapter (a
// test that links an adapter and also loads its plugin has two). One lock
// per adapter cannot give that: the lock lives here, in libgig, of which a
// process has exactly one copy.
//
// Every solver adapter, in tree and out of tree, holds a NativeNumericsLock
// around every call into native numerical code (and around changes to
// process-wide state such as BLAS threads or standard streams):
//
//   SolveResult MySolver::Solve(const ConvexProgram& program) {
//     Prepare(program);                 // own code, in parallel
//     { gig::NativeNumericsLock lock;   // the native library, alone
//       CallTheLibrary(); }
//     ...
//   }
//
// The lock is recursive: a native library's callback that solves a program
// on the same thread (an Ipopt function evaluation that solves an SDP) does
// not deadlock.
#pragma once

#include <mutex>

#include "gig/plugin_object.h"

namespace gig {

// The mutex itself, for code that needs std::unique_lock or try_lock.
GIG_API std::recursive_mutex& NativeNumericsMutex();

class GIG_API NativeNumericsLock {
 public:
  NativeNumericsLock();
  ~NativeNumericsLock();
  NativeNumericsLock(const NativeNumericsLock&) = delete;
  NativeNumericsLock& operator=(const NativeNumericsLock&) = delete;
};

}  // namespace gig
