// gig::SingleThreadedBlas (gig/single_threaded_blas.h) lives in libgig, which
// links no BLAS; OpenBLAS comes with a solver engine its plugin opens with
// RTLD_LOCAL (gig/deferred_solver.h), out of the global scope. The guard must
// still find it, hold it to one thread and give the count back. (This
// program links no BLAS either: it loads the CSDP engine as its plugin does.)
#include "gig/single_threaded_blas.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

namespace gig {
namespace GIG_TEST_LOCAL {

TEST(SingleThreadedBlas, HoldsTheOpenBlasOfALocallyLoadedPluginToOneThread) {
  const std::string engine = std::string(GIG_BINARY_DIR) + "/lib/gig/engines/libgig-csdp-engine.so";
  void* handle = dlopen(engine.c_str(), RTLD_LAZY | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  const auto set = reinterpret_cast<void (*)(int)>(dlsym(handle, "openblas_set_num_threads"));
  const auto get = reinterpret_cast<int (*)()>(dlsym(handle, "openblas_get_num_threads"));
  if (set == nullptr || get == nullptr) GTEST_SKIP() << "the CSDP engine's BLAS is not OpenBLAS";
  ASSERT_EQ(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"), nullptr)
      << "OpenBLAS is in the global scope: the test would not test the engine's scope";
  const int before = get();
  set(2);
  if (get() != 2) GTEST_SKIP() << "this OpenBLAS runs one thread only";
  {
    const NativeNumericsLock lock;
    const SingleThreadedBlas one_thread(lock);
    EXPECT_EQ(get(), 1);
  }
  EXPECT_EQ(get(), 2);
  set(before);
}

}  // namespace
}  // namespace gig
