// Fuzz target `config`: a config file loaded, validated and composed into its
// games-in-games tree from the real plugins, as `gig run` does before its
// first step (nothing is solved), and the config as run serialised as
// run.json writes it. A rejected config is a ConfigError or PluginError
// (exit 2 in `gig run`); anything else is a finding.
#include <string>

#include "fuzz_entry.h"
#include "gig/config.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/registry.h"

namespace {

const gig::Registry& Plugins() {
  static const gig::Registry* registry = [] {
    auto* r = new gig::Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gig::Document doc = gig::LoadDocumentString(text, "<fuzz>");
    const gig::Composition composition = gig::Compose(Plugins(), doc);
    // run.json holds these two as JSON text.
    (void)composition.config.dump();
    (void)composition.plugins.dump();
  } catch (const gig::ConfigError&) {
  } catch (const gig::PluginError&) {
  }
  return 0;
}
