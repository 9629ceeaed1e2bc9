// Factories that fail: a std::exception, a ConfigError (which must reach the
// caller unchanged), and a null result.
#include <memory>
#include <stdexcept>

#include "gig/error.h"
#include "gig/plugin.h"

namespace {

gig::PluginSpec Spec(const char* name, gig::Factory factory) {
  gig::PluginSpec spec;
  spec.name = name;
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.factory = std::move(factory);
  return spec;
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-throwing";
  manifest.plugins.push_back(Spec(
      "test-throwing", [](const gig::CreateContext&) -> std::unique_ptr<gig::PluginObject> {
        throw std::runtime_error("boom");
      }));
  manifest.plugins.push_back(Spec(
      "test-config-throwing",
      [](const gig::CreateContext&) -> std::unique_ptr<gig::PluginObject> {
        throw gig::ConfigError("solver.tolerance", "must be positive", 7,
                               "run.yaml");
      }));
  manifest.plugins.push_back(Spec(
      "test-null", [](const gig::CreateContext&) -> std::unique_ptr<gig::PluginObject> {
        return nullptr;
      }));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
