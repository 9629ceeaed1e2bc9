// Declares a solver but its factory makes a plain PluginObject.
#include <memory>

#include "gig/plugin.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-wrong-kind";
  gig::PluginSpec spec;
  spec.name = "test-wrong-kind";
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
