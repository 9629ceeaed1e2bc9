#include "gig/single_threaded_blas.h"

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace gig {
namespace {

struct OpenBlasControl {
  void (*set_num_threads)(int) = nullptr;
  int (*get_num_threads)() = nullptr;
};

OpenBlasControl FindOpenBlasControl(void* handle) {
  OpenBlasControl c;
  c.set_num_threads = reinterpret_cast<void (*)(int)>(dlsym(handle, "openblas_set_num_threads"));
  c.get_num_threads = reinterpret_cast<int (*)()>(dlsym(handle, "openblas_get_num_threads"));
  if (c.set_num_threads == nullptr || c.get_num_threads == nullptr) c = {};
  return c;
}

int CollectName(dl_phdr_info* info, size_t /*size*/, void* out) {
  auto& names = *static_cast<std::vector<std::string>*>(out);
  if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0') names.emplace_back(info->dlpi_name);
  return 0;
}

// The number of objects the process has loaded so far (dl_iterate_phdr's
// dlpi_adds): a search that failed is repeated only once it has grown.
int CountAdds(dl_phdr_info* info, size_t /*size*/, void* out) {
  *static_cast<unsigned long long*>(out) = info->dlpi_adds;
  return 1;
}

// The object that holds `symbol` stays loaded for the process's lifetime,
// so that the cached pointers outlive the plugin that loaded it (a registry
// closes its plugins when it goes).
void Pin(void* symbol) {
  Dl_info info;
  if (dladdr(symbol, &info) != 0 && info.dli_fname != nullptr)
    dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);  // never closed
}

// OpenBLAS is usually loaded by a plugin opened with RTLD_LOCAL (a solver,
// the MAS game's LAPACK), out of reach of RTLD_DEFAULT from libgig: so every
// loaded object is asked, through a handle on it (dlsym with a handle
// searches the object and what it depends on). Names are collected first and
// opened outside dl_iterate_phdr, which holds the loader's lock. Called under
// the native numerics lock, which guards the cache.
const OpenBlasControl& FindOpenBlas() {
  static OpenBlasControl found;
  static unsigned long long searched_at = 0;
  if (found.set_num_threads != nullptr) return found;
  unsigned long long adds = 0;
  dl_iterate_phdr(CountAdds, &adds);
  if (adds == searched_at) return found;
  searched_at = adds;
  found = FindOpenBlasControl(RTLD_DEFAULT);
  if (found.set_num_threads != nullptr) return found;
  std::vector<std::string> names;
  dl_iterate_phdr(CollectName, &names);
  for (const std::string& name : names) {
    void* handle = dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD);
    if (handle == nullptr) continue;
    found = FindOpenBlasControl(handle);
    if (found.set_num_threads != nullptr) Pin(reinterpret_cast<void*>(found.set_num_threads));
    dlclose(handle);
    if (found.set_num_threads != nullptr) break;
  }
  return found;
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

}  // namespace gig
