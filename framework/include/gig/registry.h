// The plugin registry: finds plugin libraries, checks their ABI, reads their
// manifests and makes objects from them.
//
// Search order: <libdir>/gig/plugins beside the libgig.so in use (the build
// tree's plugin folder, or the install prefix's), the same folder relative to
// the running executable (<exe>/../lib/gig/plugins), then every folder in
// GIG_PLUGIN_PATH (colon-separated), then folders added explicitly. The first
// plugin of a name wins; a later one of the same name is reported as shadowed.
// Every object created holds a reference to its library, so a library stays
// loaded while any object made from it lives.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/plugin.h"

namespace gig {

struct PluginInfo {
  std::string name;
  std::string kind;
  std::string version;
  std::string summary;
  std::string library_path;  // the file it came from
  const Schema* schema = nullptr;  // owned by the manifest, lives with the library
};

class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // The default search folders (build tree, install tree, GIG_PLUGIN_PATH).
  static std::vector<std::string> DefaultSearchPath();

  // Scans every folder of the search path for plugin libraries
  // (files named libgig-*.so). Libraries that fail to load or have another
  // ABI are recorded in problems(), not thrown, so that one bad file does not
  // hide the others; loading a single file with LoadLibrary throws instead.
  void Discover(const std::vector<std::string>& folders = DefaultSearchPath());

  // Loads one library and registers its plugins. Throws PluginError naming
  // the file and, for an ABI mismatch, both versions.
  void LoadLibrary(const std::string& path);

  // Registers a manifest linked into the process (no library to hold).
  void AddStatic(const Manifest& manifest, const std::string& origin);

  std::vector<PluginInfo> List(const std::string& kind = "") const;
  const PluginInfo* Find(const std::string& name) const;

  // The spec of `name`, which must be of `kind`. Throws ConfigError at
  // `path` (and `line`) listing the available plugins of that kind.
  const PluginSpec& Require(const std::string& name, const std::string& kind,
                            const std::string& path, int line = -1) const;

  // Makes an object of plugin `name` (of `kind`) from validated params and
  // casts it to T. Throws PluginError if the factory throws, returns null, or
  // returns an object that is not a T (the manifest lied about the kind).
  template <typename T>
  std::shared_ptr<T> Create(const std::string& name, const std::string& kind,
                            const CreateContext& context) const {
    std::shared_ptr<PluginObject> object = CreateObject(name, kind, context);
    auto typed = std::dynamic_pointer_cast<T>(object);
    if (!typed) ThrowWrongKind(name, kind);
    return typed;
  }

  // Problems met while discovering (unloadable files, ABI mismatches, names
  // shadowed by an earlier folder), one line each.
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  struct Entry;
  std::shared_ptr<PluginObject> CreateObject(const std::string& name,
                                             const std::string& kind,
                                             const CreateContext& context) const;
  [[noreturn]] void ThrowWrongKind(const std::string& name,
                                   const std::string& kind) const;
  void Register(const Manifest& manifest, const std::string& origin,
                std::shared_ptr<void> library);

  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::vector<std::shared_ptr<void>> libraries_;
  std::vector<std::string> problems_;
  std::vector<std::string> searched_;    // folders Discover looked in
  std::set<std::string> loaded_paths_;   // libraries already registered
};

}  // namespace gig
