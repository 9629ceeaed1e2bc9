#include "single_threaded_blas.h"

#include <dlfcn.h>

namespace gig::sdp {
namespace {

struct OpenBlasControl {
  void (*set_num_threads)(int) = nullptr;
  int (*get_num_threads)() = nullptr;
};

// Looked up once. RTLD_DEFAULT sees the global scope only; when this code is in
// a plugin opened with RTLD_LOCAL, OpenBLAS is in the plugin's own dependency
// tree, so also ask through a handle on the object that contains this code.
const OpenBlasControl& FindOpenBlas() {
  static const OpenBlasControl control = [] {
    OpenBlasControl c;
    auto lookup = [&c](void* handle) {
      c.set_num_threads =
          reinterpret_cast<void (*)(int)>(dlsym(handle, "openblas_set_num_threads"));
      c.get_num_threads = reinterpret_cast<int (*)()>(dlsym(handle, "openblas_get_num_threads"));
      if (c.set_num_threads == nullptr || c.get_num_threads == nullptr) c = {};
    };
    lookup(RTLD_DEFAULT);
    if (c.set_num_threads == nullptr) {
      Dl_info info;
      if (dladdr(reinterpret_cast<void*>(&FindOpenBlas), &info) != 0 &&
          info.dli_fname != nullptr) {
        void* self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
        if (self != nullptr) {
          lookup(self);
          dlclose(self);
        }
      }
    }
    return c;
  }();
  return control;
}

}  // namespace

SingleThreadedBlas::SingleThreadedBlas(const NativeNumericsLock& /*held*/) {
  const OpenBlasControl& c = FindOpenBlas();
  if (c.set_num_threads == nullptr) return;
  previous_ = c.get_num_threads();
  if (previous_ != 1) c.set_num_threads(1);
}

SingleThreadedBlas::~SingleThreadedBlas() {
  const OpenBlasControl& c = FindOpenBlas();
  if (c.set_num_threads != nullptr && previous_ > 1) c.set_num_threads(previous_);
}

}  // namespace gig::sdp
