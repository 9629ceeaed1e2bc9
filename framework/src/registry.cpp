// The plugin registry (see gig/registry.h).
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

#include "gig/params.h"

namespace gig {

namespace fs = boost::filesystem;

struct Registry::Entry {
  PluginInfo info;
  const PluginSpec* spec = nullptr;  // in the manifest kept alive by `holder`
  std::shared_ptr<void> holder;      // the library (or the static manifest)
};

namespace {

// A canonical spelling for a path that may not exist.
std::string Canonical(const std::string& path) {
  boost::system::error_code ec;
  fs::path absolute = fs::absolute(fs::path(path));
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  return (ec ? absolute.lexically_normal() : canonical).string();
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
std::string ThisLibraryPath() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&ThisLibraryPath), &info) == 0 ||
      info.dli_fname == nullptr) {
    return "";
  }
  return Canonical(info.dli_fname);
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

}  // namespace

Registry::Registry() = default;
Registry::~Registry() = default;

std::vector<std::string> Registry::DefaultSearchPath() {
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
          (fs::path(library).parent_path() / "gig" / "plugins").string());
    }
  }
  // Beside the program: <exe>/../<libdir>/gig/plugins.
  {
    boost::system::error_code ec;
    fs::path program = boost::dll::program_location(ec);
    if (!ec && program.has_parent_path()) {
      fs::path prefix = program.parent_path().parent_path();
      candidates.push_back((prefix / GIG_INSTALL_PLUGIN_SUBDIR).string());
    }
  }
  if (const char* env = std::getenv("GIG_PLUGIN_PATH")) {
    std::stringstream stream(env);
    std::string entry;
    while (std::getline(stream, entry, ':')) {
      if (!entry.empty()) candidates.push_back(entry);
    }
  }

  std::vector<std::string> folders;
  std::set<std::string> seen;
  for (const std::string& candidate : candidates) {
    std::string canonical = Canonical(candidate);
    if (seen.insert(canonical).second) folders.push_back(canonical);
  }
  return folders;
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
    if (!fs::is_directory(canonical, ec)) continue;  // missing: skipped
    std::vector<fs::path> files;
    for (fs::directory_iterator it(canonical, ec), end; !ec && it != end;
         it.increment(ec)) {
      std::string name = it->path().filename().string();
      boost::system::error_code type_ec;
      if (name.size() > 10 && name.compare(0, 7, "libgig-") == 0 &&
          name.compare(name.size() - 3, 3, ".so") == 0 &&
          fs::is_regular_file(it->path(), type_ec)) {
        files.push_back(it->path());
      }
    }
    if (ec) {
      problems_.push_back("cannot read plugin folder " + canonical + ": " +
                          ec.message());
    }
    std::sort(files.begin(), files.end(),
              [](const fs::path& a, const fs::path& b) {
                return a.filename().string() < b.filename().string();
              });
    for (const fs::path& file : files) {
      try {
        LoadLibrary(file.string());
      } catch (const PluginError& e) {
        problems_.push_back(e.what());
      }
    }
  }
}

void Registry::LoadLibrary(const std::string& path) {
  const std::string canonical = Canonical(path);
  if (loaded_paths_.count(canonical)) return;  // already registered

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

  std::shared_ptr<void> holder = loaded;
  libraries_.push_back(holder);
  loaded_paths_.insert(canonical);
  Register(*manifest, canonical, std::move(holder));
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
    auto found = entries_.find(spec.name);
    if (found != entries_.end()) {
      problems_.push_back("plugin '" + spec.name + "' in " + origin +
                          " is shadowed by " + found->second->info.library_path);
      continue;
    }
    auto entry = std::make_shared<Entry>();
    entry->info.name = spec.name;
    entry->info.kind = spec.kind;
    entry->info.version = spec.version;
    entry->info.summary = spec.summary;
    entry->info.library_path = origin;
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

const PluginInfo* Registry::Find(const std::string& name) const {
  auto found = entries_.find(name);
  return found == entries_.end() ? nullptr : &found->second->info;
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

  auto found = entries_.find(name);
  if (found == entries_.end()) {
    std::string message = "unknown " + kind_words + "plugin '" + name + "'";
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
    throw ConfigError(path, message, line);
  }
  const Entry& entry = *found->second;
  if (!kind.empty() && entry.info.kind != kind) {
    throw ConfigError(path,
                      "'" + name + "' is " + WithArticle(entry.info.kind) +
                          " plugin, expected " + WithArticle(kind) +
                          " plugin; " + listing,
                      line);
  }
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
  const Entry& entry = *entries_.at(name);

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
  auto found = entries_.find(name);
  const std::string library =
      found == entries_.end() ? "?" : found->second->info.library_path;
  throw PluginError("plugin '" + name + "' (" + library + ") declares kind '" +
                    kind + "' but its factory made an object that is not " +
                    WithArticle(kind) + ": fix the plugin's manifest");
}

}  // namespace gig
