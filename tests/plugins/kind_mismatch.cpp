// Built with gig_add_plugin(KIND follower) but its manifest declares a
// solver: the registry must refuse the library at load, naming the file.
#include <memory>

#include "gig/plugin.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-kind-mismatch";
  gig::PluginSpec spec;
  spec.name = "test-kind-mismatch";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.factory = [](const gig::CreateContext&) {
    return std::make_unique<gig::PluginObject>();
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
