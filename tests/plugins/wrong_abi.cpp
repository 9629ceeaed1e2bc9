// Built with -DGIG_FRAMEWORK_ABI_VERSION=999: the registry must refuse it
// without calling gig_plugin_manifest. The exported counter lets a test check
// that the manifest was never built.
#include <memory>

#include "gig/plugin.h"

extern "C" {
__attribute__((visibility("default"))) int gig_test_manifest_built = 0;
}

namespace {

gig::Manifest BuildManifest() {
  ++gig_test_manifest_built;
  gig::Manifest manifest;
  manifest.library = "gig-test-wrong-abi";
  gig::PluginSpec spec;
  spec.name = "test-wrong-abi-solver";
  spec.kind = gig::kind::kSolver;
  spec.factory = [](const gig::CreateContext&) {
    return std::make_unique<gig::PluginObject>();
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
