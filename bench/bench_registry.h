// The plugin registry every benchmark loads its plugins from, discovered
// once per process (the build tree's plugins, as `gig run` finds them).
#pragma once

#include "gig/registry.h"

namespace gig::bench {

inline const Registry& Plugins() {
  static Registry* r = [] {
    auto* reg = new Registry();
    reg->Discover();
    return reg;
  }();
  return *r;
}

}  // namespace gig::bench
