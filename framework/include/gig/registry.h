// The plugin registry: finds plugin libraries through their index files,
// loads the ones whose plugins are used, checks their ABI, reads their
// manifests and makes objects from them.
//
// Search order: <libdir>/gig/plugins beside the libgig.so in use (the build
// tree's plugin folder, or the install prefix's), the same folder relative to
// the running executable (<exe>/../lib/gig/plugins), then every folder in
// GIG_PLUGIN_PATH (colon-separated; empty entries ignored, relative ones
// resolved against the working directory with a warning), then folders added
// explicitly. The first plugin of a name wins; a later one of the same name is
// reported as shadowed.
//
// Discovering reads index files only (gig/plugin_index.h): no library is
// loaded, so no code of a library runs, until one of its plugins is asked for
// (Require, Find, Create). A library without an index is skipped, never
// loaded. When a library is loaded, its manifest must agree with its index.
// Every object created holds a reference to its library, so a library stays
// loaded while any object made from it lives.
//
// A name "<prefix>:<target>" that no index lists (e.g.
// "python:mymodule.MyAttacker") is asked of the provider plugin named
// <prefix> (kind "provider", gig/provider.h) when a config names it: only
// then is the provider's library loaded and the provider made (once per
// registry); the spec it makes is kept under the full name.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/plugin.h"
#include "gig/plugin_index.h"

namespace gig {

struct PluginInfo {
  std::string name;
  std::string kind;
  std::string version;
  std::string summary;
  std::string library_path;  // the file it came from
  std::string family;        // solvers: "conic" or "nonlinear" (PluginSpec::family)
  bool family_default = false;
  // Owned by the manifest, lives with the library; null until the library is
  // loaded (List() does not load; Find() does).
  const Schema* schema = nullptr;
};

class Registry {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // The default search folders (build tree, install tree, GIG_PLUGIN_PATH).
  // Notes on GIG_PLUGIN_PATH entries (a relative one resolved) go to `notes`.
  static std::vector<std::string> DefaultSearchPath(std::vector<std::string>* notes = nullptr);
  // gig's own plugin folders: beside libgig.so and beside the program (the
  // first folders of DefaultSearchPath).
  static std::vector<std::string> OwnPluginFolders();

  // Reads the index of every plugin library (file libgig-*.so) in the
  // folders, loading none. Libraries without an index, unreadable indexes and
  // indexes of another ABI are recorded in problems(), not thrown, so that one
  // bad file does not hide the others. Without folders: DefaultSearchPath(),
  // its notes recorded in problems() too. Of two plugins of one name the
  // first found is used, the other recorded as shadowed, except that a plugin
  // on GIG_PLUGIN_PATH takes the place of an installed one in gig's own
  // folders that is not gig's own (PluginIndex::builtin), with a warning in
  // problems(): a user's rebuilt plugin is never hidden by an older installed
  // copy, and gig's own plugins are never replaced.
  void Discover();
  void Discover(const std::vector<std::string>& folders);

  // Loads one library now and registers its plugins (an index beside it, if
  // any, must agree). Throws PluginError naming the file and, for an ABI
  // mismatch, both versions.
  void LoadLibrary(const std::string& path);

  // Loads every discovered library not loaded yet (`gig plugins --check`).
  // Returns one line per library that fails to load or disagrees with its
  // index; those are not added to problems().
  std::vector<std::string> LoadAll();

  // The library files loaded so far, in load order.
  std::vector<std::string> LoadedLibraries() const;

  // The index a loaded library's manifest makes (what gig-plugin-index
  // writes). Throws PluginError if `path` is not loaded.
  PluginIndex IndexOfLoaded(const std::string& path) const;

  // Registers a manifest linked into the process (no library to hold).
  void AddStatic(const Manifest& manifest, const std::string& origin);

  // Every plugin known (from indexes or loaded libraries), sorted by kind
  // then name. Loads nothing: the infos of unloaded libraries have no schema.
  std::vector<PluginInfo> List(const std::string& kind = "") const;
  // The plugin `name`, its library loaded (PluginError if that fails); null
  // if no plugin has that name (a provided name: none made yet by Require).
  const PluginInfo* Find(const std::string& name) const;

  // The index entry of plugin `name` when it is of `kind` and its index
  // records its default section (plugin_index.h), its library not loaded;
  // null otherwise (unknown, of another kind, a static manifest, a provided
  // name, an index without defaults). See IndexedDefaultSection (slot.h).
  const IndexedPlugin* IndexedDefaults(const std::string& name, const std::string& kind) const;

  // The spec of `name`, which must be of `kind`, its library loaded. Throws
  // ConfigError at `path` (and `line`) listing the available plugins of that
  // kind, PluginError if the library fails to load or disagrees with its index.
  const PluginSpec& Require(const std::string& name, const std::string& kind,
                            const std::string& path, int line = -1) const;

  // Makes an object of plugin `name` (of `kind`) from validated params and
  // casts it to T. Throws PluginError if the factory throws, returns null, or
  // returns an object that is not a T (the manifest lied about the kind).
  // When T states its interface version (T::kInterfaceVersion, as a
  // family's own kind does), a plugin built against another one is refused.
  template <typename T>
  std::shared_ptr<T> Create(const std::string& name, const std::string& kind,
                            const CreateContext& context) const {
    if constexpr (requires { T::kInterfaceVersion; })
      CheckInterface(name, T::kInterfaceVersion);
    std::shared_ptr<PluginObject> object = CreateObject(name, kind, context);
    auto typed = std::dynamic_pointer_cast<T>(object);
    if (!typed) ThrowWrongKind(name, kind);
    return typed;
  }

  // The solver a config gets when it names none: the default of `family`
  // ("conic", "nonlinear"). Throws ConfigError at `path` when no solver of
  // that family, or more than one, says it is the default.
  std::string DefaultSolver(const std::string& family, const std::string& path,
                            const std::string& file = "") const;

  // Problems met while discovering (unloadable files, ABI mismatches, names
  // shadowed by an earlier folder), one line each.
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  struct Entry;
  struct Library;
  struct ProvidedSpec;
  // The entry of `name`: indexed, static or provided; null if none.
  const Entry* FindEntry(const std::string& name) const;
  // The entry a provider makes for "<prefix>:<target>" as a plugin of
  // `kind`, made on first use; null when `name` has no provider.
  const Entry* Provided(const std::string& name, const std::string& kind,
                        const std::string& path, int line) const;
  std::shared_ptr<PluginObject> CreateObject(const std::string& name,
                                             const std::string& kind,
                                             const CreateContext& context) const;
  [[noreturn]] void ThrowWrongKind(const std::string& name,
                                   const std::string& kind) const;
  void CheckInterface(const std::string& name, int expected) const;
  void Register(const Manifest& manifest, const std::string& origin,
                std::shared_ptr<void> library);
  void DiscoverLibrary(const std::string& path);
  // Whether `library` lies in one of own_folders_.
  bool InOwnFolder(const std::string& library) const;
  // Loads the library of `entry` if it is not loaded yet.
  void EnsureLoaded(const Entry& entry) const;
  void LoadIndexed(Library& library) const;

  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::vector<std::shared_ptr<void>> libraries_;  // static manifests
  std::map<std::string, std::shared_ptr<Library>> files_;  // by canonical path
  mutable std::vector<std::string> load_order_;
  mutable std::mutex load_mutex_;  // loading on demand from const lookups
  std::vector<std::string> problems_;
  std::vector<std::string> searched_;    // folders Discover looked in
  std::vector<std::string> own_folders_;  // OwnPluginFolders(), set by Discover()
  // Provided names and the providers that made them (by prefix), filled from
  // const lookups under provide_mutex_.
  mutable std::map<std::string, std::shared_ptr<Entry>> provided_;
  mutable std::map<std::string, std::shared_ptr<PluginObject>> providers_;
  mutable std::mutex provide_mutex_;
};

}  // namespace gig
