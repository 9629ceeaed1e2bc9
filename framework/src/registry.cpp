// The plugin registry (see gig/registry.h).
//
// Before dlopen, a file's ELF headers are checked against its size
// (elf_image_check.h): the loader maps what the headers claim, and a
// truncated file would raise SIGBUS instead of an error.
//
// Libraries are opened with RTLD_LAZY | RTLD_LOCAL:
//  - RTLD_LOCAL keeps a plugin's symbols out of the global namespace. Every
//    plugin exports the same two names (gig_plugin_abi, gig_plugin_manifest);
//    with RTLD_GLOBAL the first plugin's would interpose later ones. The
//    libraries a plugin links (libgig.so, a game library) are shared anyway:
//    the dynamic loader reuses an object already loaded under the same soname,
//    so the interfaces' type information is still unique in the process.
//  - RTLD_LAZY so that the ABI check runs before any function of an
//    incompatible plugin is bound (an unresolvable function of a stale plugin
//    is then never called, rather than failing the load with a cryptic
//    "undefined symbol").
//
// Lifetime: a loaded library is held by a shared_ptr; the registry, each of
// its entries and each object created from it hold a reference, so the
// library is closed only when the registry and the last object are gone. The
// shared_ptr control blocks are created here, in libgig.so, so the code that
// runs the final dlclose never lives in the library being closed.
#include "gig/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>
#include <cstdlib>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "elf_image_check.h"
#include "gig/params.h"
#include "gig/provider.h"
#include "gig/text.h"

namespace gig {

// Not "fs": sources that share its unity batch alias std::filesystem so.
namespace bfs = boost::filesystem;

// One plugin library file, discovered through its index or loaded by path.
struct Registry::Library {
  std::string path;                  // canonical
  std::string index_path;            // "" when it has no index
  PluginIndex index;                 // what the index says, if it has one
  std::shared_ptr<void> handle;      // the loaded library, once loaded
  const Manifest* manifest = nullptr;
  std::string error;                 // why loading failed, once tried
};

// A provided plugin's spec, with what it needs kept alive: the provider that
// made it (whose factory code may live in the provider's library).
struct Registry::ProvidedSpec {
  PluginSpec spec;
  std::shared_ptr<PluginObject> provider;
};

struct Registry::Entry {
  PluginInfo info;
  // Both set when the library is loaded (at once for a static manifest).
  const PluginSpec* spec = nullptr;  // in the manifest kept alive by `holder`
  std::shared_ptr<void> holder;      // the library (or the static manifest)
  Library* library = nullptr;        // its file, null for a static manifest
};

namespace {

// Why a plugin of `kind` built against interface `version` cannot be used
// here ("" when it can). A family's own kind (Of() = 0) is checked when it is
// created (Registry::Create); 0 = stamped by this gig (a static manifest).
std::string StaleInterface(const std::string& name, const std::string& kind, int version) {
  const int ours = interface_version::Of(kind);
  if (ours == 0 || version == 0 || version == ours) return "";
  return "plugin '" + name + "' was built against version " + std::to_string(version) +
         " of gig's " + kind + " interface, this gig has version " + std::to_string(ours) +
         ": rebuild it against this gig";
}

// What the registry lists of a plugin, from its index entry or its spec
// (both have these fields).
template <typename Described>
PluginInfo InfoOf(const Described& plugin, const std::string& library_path) {
  PluginInfo info;
  info.name = plugin.name;
  info.kind = plugin.kind;
  info.version = plugin.version;
  info.summary = plugin.summary;
  info.family = plugin.family;
  info.family_default = plugin.family_default;
  info.library_path = library_path;
  return info;
}

// A canonical spelling for a path that may not exist.
std::string Canonical(const std::string& path) {
  boost::system::error_code ec;
  bfs::path absolute = bfs::absolute(bfs::path(path));
  bfs::path canonical = bfs::weakly_canonical(absolute, ec);
  return (ec ? absolute.lexically_normal() : canonical).string();
}

// The canonical spelling of `path` when it names a file directly in one of
// `canonical_folders` that is no symbolic link: the path itself, known from
// one lstat, where Canonical looks at every component (discovery meets some
// twenty files per folder). "" when that does not hold.
std::string CanonicalInFolder(const std::string& path,
                              const std::vector<std::string>& canonical_folders) {
  const bfs::path file(path);
  const std::string name = file.filename().string();
  if (name.empty() || name == "." || name == ".." ||
      std::find(canonical_folders.begin(), canonical_folders.end(),
                file.parent_path().string()) == canonical_folders.end())
    return "";
  boost::system::error_code ec;
  return bfs::symlink_status(file, ec).type() == bfs::regular_file ? path : "";
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += ", ";
    out += item;
  }
  return out;
}

// "a solver", "an attacker".
std::string WithArticle(const std::string& word) {
  bool vowel = !word.empty() &&
               std::string("aeiouAEIOU").find(word[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + word;
}

// The file of the library this code is in (libgig.so), "" if unknown. A
// function of this file, not an inline one, so that the address is ours.
// Found once: it is asked again for every plugin loaded, and each asking
// looks at every component of the path.
std::string ThisLibraryPath() {
  static const std::string path = [] {
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&ThisLibraryPath), &info) == 0 ||
        info.dli_fname == nullptr) {
      return std::string();
    }
    return Canonical(info.dli_fname);
  }();
  return path;
}

// A library built with gig_add_plugin(KIND ...) says which kinds it makes
// (gig_plugin_kinds, comma-separated); every plugin of its manifest must be
// of one of them. Libraries without that symbol are not checked.
void CheckDeclaredKinds(const boost::dll::shared_library& library,
                        const Manifest& manifest, const std::string& path) {
  if (!library.has("gig_plugin_kinds")) return;
  const char* text = library.get<const char*()>("gig_plugin_kinds")();
  std::vector<std::string> kinds;
  std::stringstream stream(text ? text : "");
  for (std::string kind; std::getline(stream, kind, ',');) {
    if (!kind.empty()) kinds.push_back(kind);
  }
  for (const PluginSpec& spec : manifest.plugins) {
    if (std::find(kinds.begin(), kinds.end(), spec.kind) != kinds.end()) continue;
    throw PluginError(path + ": plugin '" + spec.name + "' is " +
                      WithArticle(spec.kind) +
                      " plugin, but the library was built with gig_add_plugin(KIND " +
                      Join(kinds) + "): make the KIND of its CMakeLists.txt and the "
                      "kind in its manifest agree");
  }
}

// The loaded library and the manifest inside it.
struct LoadedLibrary {
  boost::dll::shared_library library;
  std::string path;
};

struct OpenedLibrary {
  std::shared_ptr<void> handle;  // a LoadedLibrary
  const Manifest* manifest = nullptr;
};

// Loads the library at `canonical` and reads its manifest, checking the file
// (before dlopen), the ABI (before anything else of the library is called)
// and the declared kinds. Throws PluginError naming the file.
// gig's own libraries a plugin links (libgig-mas.so, ...) come from the
// folder of the libgig.so in use, loaded before the plugin: the plugin's
// RUNPATH may name the prefix it was built against, which may have moved
// since. The dynamic loader then finds them by soname, already loaded. Each
// returned handle is closed after the plugin is loaded (which holds them).
std::vector<std::shared_ptr<void>> LoadGigLibrariesNeededBy(const std::string& canonical) {
  std::vector<std::shared_ptr<void>> handles;
  const std::string own = ThisLibraryPath();
  if (own.empty()) return handles;
  const bfs::path folder = bfs::path(own).parent_path();
  for (const std::string& needed : ElfNeededLibraries(canonical)) {
    if (needed.compare(0, 6, "libgig") != 0 || needed.find('/') != std::string::npos) continue;
    if (void* loaded = dlopen(needed.c_str(), RTLD_LAZY | RTLD_NOLOAD)) {  // already there
      dlclose(loaded);
      continue;
    }
    const std::string candidate = (folder / needed).string();
    boost::system::error_code ec;
    if (!bfs::is_regular_file(candidate, ec) || !ElfImageProblem(candidate).empty()) continue;
    if (void* handle = dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL))
      handles.emplace_back(handle, [](void* h) { dlclose(h); });
  }
  return handles;
}

OpenedLibrary OpenPluginLibrary(const std::string& canonical) {
  const std::string problem = ElfImageProblem(canonical);
  if (!problem.empty())
    throw PluginError("cannot load plugin library " + canonical + ": " + problem);
  const std::vector<std::shared_ptr<void>> gig_libraries = LoadGigLibrariesNeededBy(canonical);

  auto loaded = std::make_shared<LoadedLibrary>();
  loaded->path = canonical;
  boost::system::error_code ec;
  dlerror();  // clear a stale message
  loaded->library.load(canonical,
                       boost::dll::load_mode::rtld_local |
                           boost::dll::load_mode::rtld_lazy,
                       ec);
  if (ec || !loaded->library.is_loaded()) {
    const char* reason = dlerror();
    throw PluginError("cannot load plugin library " + canonical + ": " +
                      (reason ? std::string(reason) : ec.message()));
  }

  if (!loaded->library.has("gig_plugin_abi")) {
    throw PluginError(canonical +
                      " is not a gig plugin: it exports no gig_plugin_abi");
  }
  const int theirs = loaded->library.get<int()>("gig_plugin_abi")();
  const int ours = GIG_FRAMEWORK_ABI_VERSION;
  if (theirs != ours) {
    throw PluginError(canonical + " was built for gig framework ABI " +
                      std::to_string(theirs) + ", this gig has ABI " +
                      std::to_string(ours) +
                      ": rebuild the plugin against this gig");
  }
  if (!loaded->library.has("gig_plugin_manifest")) {
    throw PluginError(canonical +
                      " is not a gig plugin: it exports no gig_plugin_manifest");
  }

  const Manifest* manifest = nullptr;
  try {
    manifest =
        loaded->library.get<const Manifest*()>("gig_plugin_manifest")();
  } catch (const std::exception& e) {
    throw PluginError(canonical + " failed to build its manifest: " +
                      std::string(e.what()));
  } catch (...) {
    throw PluginError(canonical +
                      " failed to build its manifest: unknown exception");
  }
  if (manifest == nullptr) {
    throw PluginError(canonical + " returned no manifest");
  }
  if (manifest->abi_version != ours) {
    throw PluginError(canonical + " has a manifest for gig framework ABI " +
                      std::to_string(manifest->abi_version) +
                      ", this gig has ABI " + std::to_string(ours) +
                      ": rebuild the plugin against this gig");
  }

  CheckDeclaredKinds(loaded->library, *manifest, canonical);
  return {loaded, manifest};
}

// A loaded library's manifest must say what its index said: the index chose
// this library for the plugins a config names.
// `with_defaults`: also the plugins' default sections (gig plugins --check);
// a load leaves them out, for the time validating every plugin's takes.
void CheckAgainstIndex(const std::string& index_path, const PluginIndex& index,
                       const Manifest& manifest, const std::string& canonical,
                       bool with_defaults = false) {
  const std::string difference = IndexDifference(
      index, IndexOf(manifest, bfs::path(canonical).filename().string(), with_defaults));
  if (!difference.empty())
    throw PluginError(index_path + " does not match the manifest of " + canonical + ": " +
                      difference + "; rebuild the plugin (gig_add_plugin writes its index)");
}

}  // namespace

bool SplitProvidedName(const std::string& name, std::string* prefix, std::string* target) {
  const std::size_t colon = name.find(':');
  if (colon == std::string::npos) return false;
  const std::string head = name.substr(0, colon), tail = name.substr(colon + 1);
  if (!IsName(head) || !IsName(tail)) return false;
  if (prefix) *prefix = head;
  if (target) *target = tail;
  return true;
}

Registry::Registry() = default;
Registry::~Registry() = default;

namespace {

// DefaultSearchPath with gig's own folders given (already canonical).
std::vector<std::string> SearchPathFrom(const std::vector<std::string>& own,
                                        std::vector<std::string>* notes) {
  std::vector<std::string> candidates;
  // Empty entries are ignored (never read as the working directory); a
  // relative one is resolved against the working directory, with a note.
  if (const char* env = std::getenv("GIG_PLUGIN_PATH")) {
    std::stringstream stream(env);
    std::string entry;
    while (std::getline(stream, entry, ':')) {
      if (entry.empty()) continue;
      if (!bfs::path(entry).is_absolute()) {
        boost::system::error_code ec;
        const std::string resolved = (bfs::current_path(ec) / entry).lexically_normal().string();
        if (notes)
          notes->push_back("GIG_PLUGIN_PATH entry '" + entry +
                           "' is relative: resolved against the working directory as " + resolved);
        entry = resolved;
      }
      candidates.push_back(entry);
    }
  }

  std::vector<std::string> folders;
  std::set<std::string> seen;
  for (const std::string& folder : own)
    if (seen.insert(folder).second) folders.push_back(folder);
  for (const std::string& candidate : candidates) {
    std::string canonical = Canonical(candidate);
    if (seen.insert(canonical).second) folders.push_back(canonical);
  }
  return folders;
}

}  // namespace

std::vector<std::string> Registry::DefaultSearchPath(std::vector<std::string>* notes) {
  return SearchPathFrom(OwnPluginFolders(), notes);
}

std::vector<std::string> Registry::OwnPluginFolders() {
  std::vector<std::string> candidates;
#ifndef GIG_INSTALL_PLUGIN_SUBDIR
#define GIG_INSTALL_PLUGIN_SUBDIR "lib/gig/plugins"
#endif
  // Beside this library (libgig.so): <libdir>/gig/plugins. In the build
  // tree that is the build's plugin folder, in a prefix the installed one;
  // it also serves programs that link libgig.so but live elsewhere (a
  // plugin's own tests). An installed gig never looks into a build tree.
  {
    const std::string library = ThisLibraryPath();
    if (!library.empty()) {
      candidates.push_back(
          (bfs::path(library).parent_path() / "gig" / "plugins").string());
    }
  }
  // Beside the program: <exe>/../<libdir>/gig/plugins.
  {
    boost::system::error_code ec;
    bfs::path program = boost::dll::program_location(ec);
    if (!ec && program.has_parent_path()) {
      bfs::path prefix = program.parent_path().parent_path();
      candidates.push_back((prefix / GIG_INSTALL_PLUGIN_SUBDIR).string());
    }
  }
  std::vector<std::string> folders;
  for (const std::string& candidate : candidates) folders.push_back(Canonical(candidate));
  return folders;
}

bool Registry::InOwnFolder(const std::string& library) const {
  const std::string folder = bfs::path(library).parent_path().string();
  return std::find(own_folders_.begin(), own_folders_.end(), folder) != own_folders_.end();
}

void Registry::Discover(const std::vector<std::string>& folders) {
  for (const std::string& folder : folders) {
    std::string canonical = Canonical(folder);
    if (std::find(searched_.begin(), searched_.end(), canonical) !=
        searched_.end()) {
      continue;
    }
    searched_.push_back(canonical);

    boost::system::error_code ec;
    if (!bfs::is_directory(canonical, ec)) continue;  // missing: skipped
    std::vector<bfs::path> files;
    for (bfs::directory_iterator it(canonical, ec), end; !ec && it != end;
         it.increment(ec)) {
      std::string name = it->path().filename().string();
      if (name.size() <= 10 || name.compare(0, 7, "libgig-") != 0 ||
          name.compare(name.size() - 3, 3, ".so") != 0)
        continue;
      // The type the folder listing gave (no stat), unless it is a link.
      boost::system::error_code type_ec;
      const bfs::file_type type = it->symlink_status(type_ec).type();
      if (type == bfs::regular_file ||
          (type != bfs::directory_file && bfs::is_regular_file(it->path(), type_ec)))
        files.push_back(it->path());
    }
    if (ec) {
      problems_.push_back("cannot read plugin folder " + canonical + ": " +
                          ec.message());
    }
    std::sort(files.begin(), files.end(),
              [](const bfs::path& a, const bfs::path& b) {
                return a.filename().string() < b.filename().string();
              });
    for (const bfs::path& file : files) DiscoverLibrary(file.string());
  }
}

void Registry::Discover() {
  own_folders_ = OwnPluginFolders();
  std::vector<std::string> notes;
  std::vector<std::string> folders = SearchPathFrom(own_folders_, &notes);
  problems_.insert(problems_.end(), notes.begin(), notes.end());
  Discover(folders);
}

void Registry::LoadLibrary(const std::string& path) {
  const std::string canonical = Canonical(path);
  auto known = files_.find(canonical);
  if (known != files_.end()) {
    // Discovered through its index, or loaded before.
    if (!known->second->handle) LoadIndexed(*known->second);
    return;
  }
  auto library = std::make_shared<Library>();
  library->path = canonical;
  const std::string index_path = IndexPathFor(canonical);
  boost::system::error_code ec;
  if (bfs::exists(index_path, ec)) {
    library->index_path = index_path;
    library->index = ReadPluginIndex(index_path);
  }
  OpenedLibrary opened = OpenPluginLibrary(canonical);
  if (!library->index_path.empty())
    CheckAgainstIndex(library->index_path, library->index, *opened.manifest, canonical);
  library->handle = opened.handle;
  library->manifest = opened.manifest;
  files_.emplace(canonical, library);
  load_order_.push_back(canonical);
  Register(*opened.manifest, canonical, opened.handle);
}

void Registry::DiscoverLibrary(const std::string& path) {
  const std::string in_folder = CanonicalInFolder(path, searched_);
  const std::string canonical = in_folder.empty() ? Canonical(path) : in_folder;
  if (files_.count(canonical)) return;  // already registered
  const std::string index_path = IndexPathFor(canonical);
  boost::system::error_code ec;
  if (!bfs::exists(index_path, ec)) {
    problems_.push_back(canonical + " has no index file " + index_path +
                        ": skipped, not loaded (gig_add_plugin writes the index "
                        "when it builds the library)");
    return;
  }
  PluginIndex index;
  try {
    index = ReadPluginIndex(index_path);
  } catch (const PluginError& e) {
    problems_.push_back(std::string(e.what()) + " (" + canonical + " skipped, not loaded)");
    return;
  }
  const std::string file_name = bfs::path(canonical).filename().string();
  if (index.library != file_name) {
    problems_.push_back(index_path + " is the index of '" + index.library + "', not of " +
                        canonical + ": skipped, not loaded");
    return;
  }
  const int ours = GIG_FRAMEWORK_ABI_VERSION;
  const int theirs = index.abi;
  if (theirs != ours) {
    problems_.push_back(canonical + " was built for gig framework ABI " + std::to_string(theirs) +
                        ", this gig has ABI " + std::to_string(ours) +
                        ": rebuild the plugin against this gig (its index " + index_path +
                        " says so; not loaded)");
    return;
  }

  auto library = std::make_shared<Library>();
  library->path = canonical;
  library->index_path = index_path;
  library->index = std::move(index);
  files_.emplace(canonical, library);
  for (const IndexedPlugin& plugin : library->index.plugins) {
    if (const std::string stale = StaleInterface(plugin.name, plugin.kind, plugin.interface_version);
        !stale.empty()) {
      problems_.push_back(stale + " (" + canonical + ", as its index says; not usable)");
      continue;
    }
    auto found = entries_.find(plugin.name);
    if (found != entries_.end() && found->second->library == library.get()) continue;
    if (found != entries_.end()) {
      const Library* installed = found->second->library;
      // An installed plugin that is not gig's own gives way to one found
      // later on GIG_PLUGIN_PATH (say, the user's rebuilt copy).
      const bool replaceable = installed != nullptr && !installed->index.builtin &&
                               InOwnFolder(installed->path) && !InOwnFolder(canonical);
      if (!replaceable) {
        problems_.push_back("plugin '" + plugin.name + "' in " + canonical +
                            " is shadowed by " + found->second->info.library_path);
        continue;
      }
      problems_.push_back("plugin '" + plugin.name + "' in " + canonical +
                          " (GIG_PLUGIN_PATH) takes the place of the installed " +
                          found->second->info.library_path +
                          ": GIG_PLUGIN_PATH comes first for plugins that are not gig's own");
      entries_.erase(found);
    }
    auto entry = std::make_shared<Entry>();
    entry->info = InfoOf(plugin, canonical);
    entry->library = library.get();
    entries_.emplace(plugin.name, std::move(entry));
  }
}

void Registry::EnsureLoaded(const Entry& entry) const {
  {
    std::lock_guard<std::mutex> lock(load_mutex_);
    if (entry.spec) return;
  }
  if (entry.library == nullptr)  // cannot happen: static entries have a spec
    throw PluginError("plugin '" + entry.info.name + "' has no library");
  LoadIndexed(*entry.library);
  std::lock_guard<std::mutex> lock(load_mutex_);
  if (!entry.spec)
    throw PluginError(entry.library->path + " did not provide plugin '" + entry.info.name +
                      "' when loaded");
}

void Registry::LoadIndexed(Library& library) const {
  std::lock_guard<std::mutex> lock(load_mutex_);
  if (library.handle) return;
  if (!library.error.empty()) throw PluginError(library.error);
  OpenedLibrary opened;
  try {
    opened = OpenPluginLibrary(library.path);
    if (!library.index_path.empty())
      CheckAgainstIndex(library.index_path, library.index, *opened.manifest, library.path);
  } catch (const PluginError& e) {
    library.error = e.what();
    throw;
  }
  library.handle = opened.handle;
  library.manifest = opened.manifest;
  load_order_.push_back(library.path);
  // The entries its index made get their specs; a name an earlier library
  // already had stays that library's (reported as shadowed at discovery).
  for (const PluginSpec& spec : opened.manifest->plugins) {
    auto found = entries_.find(spec.name);
    if (found == entries_.end() || found->second->library != &library) continue;
    Entry& entry = *found->second;
    entry.spec = &spec;
    entry.holder = opened.handle;
    entry.info.summary = spec.summary;
    entry.info.schema = &spec.schema;
  }
}

std::vector<std::string> Registry::LoadAll() {
  std::vector<std::string> failures;
  for (const auto& [path, library] : files_) {
    try {
      LoadIndexed(*library);
      // What composition reads from the index without loading must agree too.
      if (!library->index_path.empty())
        CheckAgainstIndex(library->index_path, library->index, *library->manifest, library->path,
                          /*with_defaults=*/true);
    } catch (const PluginError& e) {
      failures.push_back(e.what());
    }
  }
  return failures;
}

std::vector<std::string> Registry::LoadedLibraries() const {
  std::lock_guard<std::mutex> lock(load_mutex_);
  return load_order_;
}

PluginIndex Registry::IndexOfLoaded(const std::string& path) const {
  const std::string canonical = Canonical(path);
  auto found = files_.find(canonical);
  std::lock_guard<std::mutex> lock(load_mutex_);
  if (found == files_.end() || !found->second->manifest)
    throw PluginError(canonical + " is not loaded");
  return IndexOf(*found->second->manifest, bfs::path(canonical).filename().string());
}

const IndexedPlugin* Registry::IndexedDefaults(const std::string& name,
                                               const std::string& kind) const {
  const auto found = entries_.find(name);
  if (found == entries_.end() || found->second->library == nullptr ||
      found->second->info.kind != kind)
    return nullptr;
  for (const IndexedPlugin& plugin : found->second->library->index.plugins)
    if (plugin.name == name) return plugin.defaults.empty() ? nullptr : &plugin;
  return nullptr;
}

void Registry::AddStatic(const Manifest& manifest, const std::string& origin) {
  // A copy, so that a temporary manifest may be passed; objects created from
  // it keep the copy alive like a library.
  auto copy = std::make_shared<Manifest>(manifest);
  libraries_.push_back(copy);
  Register(*copy, origin, copy);
}

void Registry::Register(const Manifest& manifest, const std::string& origin,
                        std::shared_ptr<void> library) {
  for (const PluginSpec& spec : manifest.plugins) {
    if (spec.name.empty() || spec.kind.empty() || !spec.factory) {
      problems_.push_back(
          "a plugin in " + origin + " is skipped: it has no " +
          (spec.name.empty() ? "name" : spec.kind.empty() ? "kind" : "factory") +
          (spec.name.empty() ? "" : " ('" + spec.name + "')"));
      continue;
    }
    if (const std::string stale = StaleInterface(spec.name, spec.kind, spec.interface_version);
        !stale.empty()) {
      problems_.push_back(stale + " (" + origin + "; not usable)");
      continue;
    }
    auto found = entries_.find(spec.name);
    if (found != entries_.end()) {
      problems_.push_back("plugin '" + spec.name + "' in " + origin +
                          " is shadowed by " + found->second->info.library_path);
      continue;
    }
    auto entry = std::make_shared<Entry>();
    entry->info = InfoOf(spec, origin);
    entry->info.schema = &spec.schema;
    entry->spec = &spec;
    entry->holder = library;
    entries_.emplace(spec.name, std::move(entry));
  }
}

std::vector<PluginInfo> Registry::List(const std::string& kind) const {
  std::vector<PluginInfo> out;
  for (const auto& [name, entry] : entries_) {
    if (kind.empty() || entry->info.kind == kind) out.push_back(entry->info);
  }
  std::sort(out.begin(), out.end(),
            [](const PluginInfo& a, const PluginInfo& b) {
              return std::tie(a.kind, a.name) < std::tie(b.kind, b.name);
            });
  return out;
}

// Said when a name matches nothing: where an out-of-tree plugin must be.
constexpr const char* kPluginPathHint =
    "an out-of-tree plugin is found when its folder is on GIG_PLUGIN_PATH (colon-separated folders)";

const Registry::Entry* Registry::FindEntry(const std::string& name) const {
  auto found = entries_.find(name);
  if (found != entries_.end()) return found->second.get();
  std::lock_guard<std::mutex> lock(provide_mutex_);
  auto provided = provided_.find(name);
  return provided == provided_.end() ? nullptr : provided->second.get();
}

const PluginInfo* Registry::Find(const std::string& name) const {
  const Entry* entry = FindEntry(name);
  if (entry == nullptr) return nullptr;
  EnsureLoaded(*entry);
  return &entry->info;
}

const Registry::Entry* Registry::Provided(const std::string& name, const std::string& kind,
                                          const std::string& path, int line) const {
  std::string prefix, target;
  if (!SplitProvidedName(name, &prefix, &target)) return nullptr;
  auto found = entries_.find(prefix);
  if (found == entries_.end() || found->second->info.kind != kind::kProvider) return nullptr;
  // Held while the provider works: one spec per name, made once.
  std::lock_guard<std::mutex> lock(provide_mutex_);
  if (auto made = provided_.find(name); made != provided_.end()) return made->second.get();
  std::shared_ptr<PluginObject>& provider = providers_[prefix];
  if (!provider) {
    const Params none(YAML::Node(YAML::NodeType::Map), prefix, SourceInfo{});
    provider = Create<PluginProvider>(prefix, kind::kProvider, CreateContext{none, nullptr, this});
  }
  auto owned = std::make_shared<ProvidedSpec>();
  owned->provider = provider;
  // Copied out of the provider's exceptions, as CreateObject does.
  try {
    owned->spec = static_cast<const PluginProvider&>(*provider).Provide(target, kind, path, line);
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), e.message(), e.line(), e.file());
  } catch (const std::exception& e) {
    throw PluginError("plugin provider '" + prefix + "' (" + found->second->info.library_path +
                      ") cannot provide '" + name + "': " + e.what());
  }
  PluginSpec& spec = owned->spec;
  spec.name = name;
  if (spec.kind.empty()) spec.kind = kind;
  if (spec.interface_version == 0) spec.interface_version = interface_version::Of(spec.kind);
  if (!spec.factory)
    throw PluginError("plugin provider '" + prefix + "' made no factory for '" + name + "'");
  if (const std::string stale = StaleInterface(name, spec.kind, spec.interface_version); !stale.empty())
    throw PluginError(stale);
  auto entry = std::make_shared<Entry>();
  entry->info = InfoOf(spec, found->second->info.library_path);
  entry->info.schema = &spec.schema;
  entry->spec = &spec;
  entry->holder = owned;
  return provided_.emplace(name, std::move(entry)).first->second.get();
}

const PluginSpec& Registry::Require(const std::string& name,
                                    const std::string& kind,
                                    const std::string& path, int line) const {
  std::vector<std::string> available;
  for (const auto& [candidate, entry] : entries_) {
    if (kind.empty() || entry->info.kind == kind) available.push_back(candidate);
  }
  const std::string kind_words = kind.empty() ? "" : kind + " ";
  std::string listing = "available " + kind_words + "plugins: ";
  if (available.empty()) {
    listing += searched_.empty()
                   ? "none found (no plugin folder was searched)"
                   : "none found (searched: " + Join(searched_) + ")";
  } else {
    listing += Join(available);
  }

  const Entry* found = FindEntry(name);
  if (found == nullptr) found = Provided(name, kind, path, line);
  if (found == nullptr) {
    std::string message = "unknown " + kind_words + "plugin '" + name + "'";
    std::string prefix;
    if (SplitProvidedName(name, &prefix))
      message += " (no plugin provider '" + prefix + "' is installed for names '" + prefix +
                 ":...'; `gig plugins` lists the providers)";
    const int limit = std::max<int>(2, static_cast<int>(name.size()) / 3);
    int best = limit + 1;
    std::string suggestion;
    for (const std::string& candidate : available) {
      int distance = EditDistance(name, candidate);
      if (distance < best) {
        best = distance;
        suggestion = candidate;
      }
    }
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    message += (suggestion.empty() ? "; " : " ") + listing;
    // The plugin may be in a library that was refused (another ABI, ...):
    // say so, with the library's file and what to do.
    if (!problems_.empty()) {
      message += "; plugin files that could not be used: ";
      for (std::size_t i = 0; i < problems_.size(); ++i)
        message += (i ? "; " : "") + problems_[i];
    }
    if (suggestion.empty()) message += std::string("; ") + kPluginPathHint;
    throw ConfigError(path, message, line);
  }
  const Entry& entry = *found;
  if (!kind.empty() && entry.info.kind != kind) {
    throw ConfigError(path,
                      "'" + name + "' is " + WithArticle(entry.info.kind) +
                          " plugin, expected " + WithArticle(kind) +
                          " plugin; " + listing,
                      line);
  }
  EnsureLoaded(entry);
  return *entry.spec;
}

std::shared_ptr<PluginObject> Registry::CreateObject(
    const std::string& name, const std::string& kind,
    const CreateContext& context) const {
  // Name errors point at the section's `plugin` key when it has one.
  std::string path = context.params.path();
  int line = LineOf(context.params.node());
  const YAML::Node& section = context.params.node();
  if (section.IsMap()) {
    const YAML::Node key = section["plugin"];
    if (key.IsDefined()) {
      path = JoinPath(path, "plugin");
      if (LineOf(key) > 0) line = LineOf(key);
    }
  }
  try {
    Require(name, kind, path, line);
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), e.message(), e.line(),
                      context.params.source().file);
  }
  const Entry& entry = *FindEntry(name);

  // Exceptions are copied into objects made here: an exception object thrown
  // by the plugin has its vtable in the plugin, and the caller may catch it
  // after the registry (and so the library) is gone.
  std::unique_ptr<PluginObject> made;
  const std::string who =
      "plugin '" + name + "' (" + entry.info.library_path + ")";
  try {
    made = entry.spec->factory(context);
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), e.message(), e.line(), e.file());
  } catch (const std::exception& e) {
    throw PluginError(who + " failed to create: " + std::string(e.what()) +
                      " (its factory threw; `gig plugins " + name +
                      "` shows the parameters it takes)");
  } catch (...) {
    throw PluginError(who + " failed to create: unknown exception (its factory threw; `gig plugins " +
                      name + "` shows the parameters it takes)");
  }
  if (!made) throw PluginError(who + " returned nothing");

  // The deleter holds the library: it is closed after the object is deleted.
  std::shared_ptr<void> holder = entry.holder;
  return std::shared_ptr<PluginObject>(
      made.release(), [holder = std::move(holder)](PluginObject* object) {
        delete object;
      });
}

void Registry::ThrowWrongKind(const std::string& name,
                              const std::string& kind) const {
  const Entry* found = FindEntry(name);
  const std::string library = found == nullptr ? "?" : found->info.library_path;
  throw PluginError("plugin '" + name + "' (" + library + ") declares kind '" +
                    kind + "' but its factory made an object that is not " +
                    WithArticle(kind) + ": fix the plugin's manifest");
}

void Registry::CheckInterface(const std::string& name, int expected) const {
  const Entry* found = FindEntry(name);
  if (found == nullptr) return;  // CreateObject reports the unknown name
  EnsureLoaded(*found);
  const int theirs = found->spec->interface_version;
  if (theirs != 0 && theirs != expected)
    throw PluginError("plugin '" + name + "' (" + found->info.library_path +
                      ") was built against version " + std::to_string(theirs) + " of its " +
                      found->info.kind + " interface, this gig has version " +
                      std::to_string(expected) + ": rebuild it against this gig");
}

std::string Registry::DefaultSolver(const std::string& family, const std::string& path,
                                    const std::string& file) const {
  std::vector<std::string> defaults, members;
  for (const auto& [name, entry] : entries_) {
    if (entry->info.kind != kind::kSolver || entry->info.family != family) continue;
    members.push_back(name);
    if (entry->info.family_default) defaults.push_back(name);
  }
  if (defaults.size() == 1) return defaults.front();
  if (defaults.empty())
    throw ConfigError(path, "no solver of the " + family + " family is installed as its default" +
                                (members.empty() ? "" : " (name one: " + Join(members) + ")") +
                                "; name one, e.g. solver: {plugin: <name>}",
                      -1, file);
  throw ConfigError(path, "several " + family + " solvers say they are the default (" +
                              Join(defaults) + "); name one, e.g. solver: {plugin: " +
                              defaults.front() + "}",
                    -1, file);
}

}  // namespace gig
