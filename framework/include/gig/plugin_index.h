// A plugin library's index: the file beside it that says which plugins it
// provides, so that the registry can list plugins and pick the libraries a
// config needs without loading any library (loading runs its code).
//
// libgig-<name>.so has its index in libgig-<name>.index.json, written at build
// time by gig_add_plugin (cmake/GigPlugin.cmake), which runs the
// gig-plugin-index tool on the freshly built library:
//   {"gig_plugin_index": 2,
//    "library": "libgig-csdp.so",
//    "abi": 3,                       the manifest ABI (GIG_FRAMEWORK_ABI_VERSION)
//    "builtin": true,                built with gig itself (absent: false)
//    "plugins": [{"name": "csdp", "kind": "solver", "version": "1.0.0",
//                 "interface": 3,    its kind's interface version (interface_version.h)
//                 "family": "conic", "family_default": true, "summary": "...",
//                 "defaults": "plugin: csdp\naxtol: 1e-08\n...",
//                 "slots": [{"key": "inner", "kind": "solver"}]}]}
// Each plugin is an object so that fields can be added; readers ignore keys
// they do not know. "defaults" (YAML) is the plugin's section {plugin: <name>}
// as validation fills it in, its nested plugin sections ("slots") as their
// defaults name them: a section that names the plugin and nothing else is
// then known without loading the library (slot.h). An index without it (an
// older one, or a plugin with a required key) leaves that to the library.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gig/plugin.h"

namespace gig {

inline constexpr int kPluginIndexFormat = 2;

struct IndexedPlugin {
  std::string name;
  std::string kind;
  std::string version;
  std::string summary;
  int interface_version = 0;
  std::string family;
  bool family_default = false;
  std::string defaults;  // "" when the index does not say
  std::vector<std::pair<std::string, std::string>> slots;  // (key, kind) of nested plugin sections
};

struct PluginIndex {
  int format = kPluginIndexFormat;
  std::string library;  // the library's file name, no folder
  int abi = 0;
  // Built in gig's own tree (gig_add_plugin there passes --builtin): in
  // gig's own plugin folder, such a plugin is never shadowed by one of the
  // same name on GIG_PLUGIN_PATH; other installed plugins are.
  bool builtin = false;
  std::vector<IndexedPlugin> plugins;
};

// libgig-csdp.so -> libgig-csdp.index.json, in the same folder.
GIG_API std::string IndexPathFor(const std::string& library_path);

// What the index of a library with `manifest`, file `library_file`, says:
// its usable plugins (those with a name, a kind and a factory), sorted by name.
// Without `with_defaults` their defaults are left empty (validating every
// plugin's section costs time a library's load-time check need not spend).
GIG_API PluginIndex IndexOf(const Manifest& manifest, const std::string& library_file,
                            bool with_defaults = true);

// Reads and checks the shape of an index file. Throws PluginError naming the
// file for an unreadable file, invalid JSON or a missing or mistyped field.
GIG_API PluginIndex ReadPluginIndex(const std::string& path);

// Writes `index` as JSON to `path` (replacing it). Throws PluginError.
GIG_API void WritePluginIndex(const PluginIndex& index, const std::string& path);

// "" when both say the same; otherwise the first difference, e.g.
// "the index lists plugin 'csdp' version 1.0.0, the library's is 1.1.0".
// Defaults are compared where both have them.
GIG_API std::string IndexDifference(const PluginIndex& index, const PluginIndex& library);

}  // namespace gig
