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

// The section {plugin: <name>} of `spec` with the plugin's defaults filled
// in, as ValidateSlot makes it before it looks into nested sections, as YAML
// text (what a plugin index records, plugin_index.h); "" when the plugin
// has a required key, or when its defaults would not read back the same.
std::string DefaultSectionText(const PluginSpec& spec);

// The section `node` of a slot of `kind` as ValidateSlot would make it, when
// `node` names an indexed plugin and nothing else ({plugin: csdp}), from the
// indexes alone (nested default sections too): no library is loaded. An
// undefined node (false) when that is not known so (other keys, a static or
// unknown plugin, an index without defaults): then ValidateSlot, which loads
// the library, says.
YAML::Node IndexedDefaultSection(const Registry& registry, const std::string& kind,
                                 const YAML::Node& node);

template <typename T>
std::shared_ptr<T> CreateFromSlot(const Registry& registry, const std::string& kind,
                                  const SlotSection& slot, std::shared_ptr<const Game> game) {
  CreateContext ctx{slot.params, std::move(game), &registry};
  return registry.Create<T>(slot.spec->name, kind, ctx);
}

}  // namespace gig
