// An example config section for a plugin, generated from its schema: where
// a plugin of its kind goes in a document, every key at its default, required
// keys with a placeholder, each key's documentation as a comment.
#pragma once

#include <string>

#include "gig/registry.h"

namespace gig::app {

// YAML text (block style, no trailing indentation) for plugin `info`.
// Nested plugin slots (a game's weight function) are filled with the first
// plugin of their kind that `registry` has.
std::string ConfigSnippet(const Registry& registry, const PluginInfo& info);

}  // namespace gig::app
