// A slot is a section of the document filled by a plugin chosen by name:
//   solver: {plugin: csdp, maxiter: 80}
// CreateFromSlot finds the plugin (a clear error listing the available ones
// if there is none of that name), validates the section against the plugin's
// schema plus the selecting key, and makes the object.
#pragma once

#include <memory>
#include <string>

#include "gig/params.h"
#include "gig/registry.h"

namespace gig {

struct SlotSection {
  const PluginSpec* spec = nullptr;
  YAML::Node normalized;  // the section with the plugin's defaults filled in
  Params params;
};

// Validates `node` at `path` as a slot of `kind` whose plugin is named by
// `selector` (e.g. "plugin", "concept", "game"). `extra` are keys the
// framework owns in this slot (merged with the plugin's schema).
SlotSection ValidateSlot(const Registry& registry, const std::string& kind, const YAML::Node& node,
                         const std::string& path, const SourceInfo& source,
                         const std::string& selector = "plugin", const Schema* extra = nullptr);

template <typename T>
std::shared_ptr<T> CreateFromSlot(const Registry& registry, const std::string& kind,
                                  const SlotSection& slot, std::shared_ptr<const Game> game) {
  CreateContext ctx{slot.params, std::move(game), &registry};
  return registry.Create<T>(slot.spec->name, kind, ctx);
}

}  // namespace gig
