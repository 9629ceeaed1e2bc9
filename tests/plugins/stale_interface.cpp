// A library as an older gig would have built it for one interface only: its
// follower says it was built against the previous follower interface, its
// widget (a kind of its own) is current. The registry must refuse the
// follower alone, from the index, and keep the widget usable.
#include <memory>

#include "gig/plugin.h"

namespace {

class Widget : public gig::PluginObject {};

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-stale-interface";

  gig::PluginSpec stale;
  stale.name = "test-stale-follower";
  stale.kind = gig::kind::kFollower;
  stale.version = "1.0.0";
  stale.interface_version = gig::interface_version::kFollower - 1;
  stale.factory = [](const gig::CreateContext&) -> std::unique_ptr<gig::PluginObject> {
    return nullptr;  // never called: refused before
  };
  manifest.plugins.push_back(std::move(stale));

  gig::PluginSpec widget;
  widget.name = "test-current-widget";
  widget.kind = "widget";
  widget.version = "1.0.0";
  widget.factory = [](const gig::CreateContext&) { return std::make_unique<Widget>(); };
  manifest.plugins.push_back(std::move(widget));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
