#include "gig/native_lock.h"

namespace gig {

std::recursive_mutex& NativeNumericsMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

NativeNumericsLock::NativeNumericsLock() { NativeNumericsMutex().lock(); }

NativeNumericsLock::~NativeNumericsLock() { NativeNumericsMutex().unlock(); }

}  // namespace gig
