// Plugin index files (see gig/plugin_index.h).
#include "gig/plugin_index.h"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "gig/error.h"
#include "gig/file_kind.h"
#include "gig/slot.h"

namespace gig {

namespace {

using IndexJson = nlohmann::json;  // an index keeps no key order

// An index is a few hundred bytes per plugin; a larger file is not one.
constexpr std::streamoff kMaxIndexBytes = 1 << 20;

std::string Field(const IndexJson& object, const char* key, const std::string& where,
                  const std::string& file) {
  if (!object.contains(key) || !object[key].is_string() || object[key].get<std::string>().empty())
    throw PluginError(file + ": " + where + key + ": expected a non-empty string");
  return object[key].get<std::string>();
}

int IntField(const IndexJson& object, const char* key, const std::string& where,
             const std::string& file) {
  if (!object.contains(key) || !object[key].is_number_integer())
    throw PluginError(file + ": " + where + key + ": expected an integer");
  return object[key].get<int>();
}

}  // namespace

std::string IndexPathFor(const std::string& library_path) {
  const std::string suffix = ".so";
  std::string stem = library_path;
  if (stem.size() >= suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
    stem.resize(stem.size() - suffix.size());
  return stem + ".index.json";
}

PluginIndex IndexOf(const Manifest& manifest, const std::string& library_file,
                    bool with_defaults) {
  PluginIndex index;
  index.library = library_file;
  index.abi = manifest.abi_version;
  for (const PluginSpec& spec : manifest.plugins) {
    if (spec.name.empty() || spec.kind.empty() || !spec.factory) continue;
    const int version =
        spec.interface_version != 0 ? spec.interface_version : interface_version::Of(spec.kind);
    IndexedPlugin plugin{spec.name, spec.kind, spec.version, spec.summary, version,
                         spec.family, spec.family_default};
    if (with_defaults) {
      plugin.defaults = DefaultSectionText(spec);
      if (!plugin.defaults.empty())
        for (const ParamSpec& p : spec.schema.specs())
          if (!p.slot_kind.empty()) plugin.slots.emplace_back(p.key, p.slot_kind);
    }
    index.plugins.push_back(std::move(plugin));
  }
  std::sort(index.plugins.begin(), index.plugins.end(),
            [](const IndexedPlugin& a, const IndexedPlugin& b) { return a.name < b.name; });
  return index;
}

PluginIndex ReadPluginIndex(const std::string& path) {
  // Read with the system's calls, not a stream: discovery reads some twenty
  // indexes at every start, and a stream's set-up was half of each read.
  std::string text;
  try {
    text = ReadRegularFile(path, static_cast<std::size_t>(kMaxIndexBytes));
  } catch (const InputFileError&) {
    throw PluginError(path + ": cannot read the plugin index");
  }
  if (text.size() > static_cast<std::size_t>(kMaxIndexBytes)) {
    struct stat st {};
    const long long size = ::stat(path.c_str(), &st) == 0 ? st.st_size : static_cast<long long>(text.size());
    throw PluginError(path + ": " + std::to_string(size) +
                      " bytes is too large for a plugin index");
  }
  IndexJson json;
  try {
    json = IndexJson::parse(text);
  } catch (const IndexJson::exception& e) {
    throw PluginError(path + ": not a valid plugin index (invalid JSON: " + e.what() + ")");
  }
  if (!json.is_object()) throw PluginError(path + ": a plugin index is a JSON object");
  PluginIndex index;
  index.format = IntField(json, "gig_plugin_index", "", path);
  if (index.format != kPluginIndexFormat)
    throw PluginError(path + ": plugin index format " + std::to_string(index.format) +
                      ", this gig reads format " + std::to_string(kPluginIndexFormat) +
                      ": rebuild the plugin against this gig");
  index.library = Field(json, "library", "", path);
  index.abi = IntField(json, "abi", "", path);
  if (json.contains("builtin") && json["builtin"].is_boolean()) index.builtin = json["builtin"];
  if (!json.contains("plugins") || !json["plugins"].is_array())
    throw PluginError(path + ": plugins: expected a list of plugin objects");
  for (std::size_t i = 0; i < json["plugins"].size(); ++i) {
    const IndexJson& item = json["plugins"][i];
    const std::string where = "plugins[" + std::to_string(i) + "].";
    if (!item.is_object())
      throw PluginError(path + ": plugins[" + std::to_string(i) + "]: expected an object");
    IndexedPlugin plugin;
    plugin.name = Field(item, "name", where, path);
    plugin.kind = Field(item, "kind", where, path);
    // A plugin may leave its version and summary empty.
    if (item.contains("version") && item["version"].is_string()) plugin.version = item["version"];
    if (item.contains("summary") && item["summary"].is_string()) plugin.summary = item["summary"];
    plugin.interface_version = IntField(item, "interface", where, path);
    if (item.contains("family") && item["family"].is_string()) plugin.family = item["family"];
    if (item.contains("family_default") && item["family_default"].is_boolean())
      plugin.family_default = item["family_default"];
    // Optional (older indexes have neither): then the library says.
    if (item.contains("defaults")) {
      if (!item["defaults"].is_string())
        throw PluginError(path + ": " + where + "defaults: expected a string (YAML)");
      plugin.defaults = item["defaults"];
      if (item.contains("slots")) {
        if (!item["slots"].is_array())
          throw PluginError(path + ": " + where + "slots: expected a list of {key, kind} objects");
        for (std::size_t k = 0; k < item["slots"].size(); ++k) {
          const IndexJson& slot = item["slots"][k];
          const std::string at = where + "slots[" + std::to_string(k) + "].";
          if (!slot.is_object())
            throw PluginError(path + ": " + where + "slots[" + std::to_string(k) + "]: expected an object");
          plugin.slots.emplace_back(Field(slot, "key", at, path), Field(slot, "kind", at, path));
        }
      }
    }
    index.plugins.push_back(std::move(plugin));
  }
  return index;
}

void WritePluginIndex(const PluginIndex& index, const std::string& path) {
  nlohmann::ordered_json plugins = nlohmann::ordered_json::array();
  for (const IndexedPlugin& p : index.plugins) {
    nlohmann::ordered_json plugin{{"name", p.name}, {"kind", p.kind}, {"version", p.version},
                                  {"interface", p.interface_version}, {"family", p.family},
                                  {"family_default", p.family_default}, {"summary", p.summary}};
    if (!p.defaults.empty()) {
      plugin["defaults"] = p.defaults;
      nlohmann::ordered_json slots = nlohmann::ordered_json::array();
      for (const auto& [key, kind] : p.slots) slots.push_back({{"key", key}, {"kind", kind}});
      plugin["slots"] = slots;
    }
    plugins.push_back(std::move(plugin));
  }
  const nlohmann::ordered_json json = {{"gig_plugin_index", index.format},
                     {"library", index.library},
                     {"abi", index.abi},
                     {"builtin", index.builtin},
                     {"plugins", plugins}};
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << json.dump(2) << "\n";
  out.close();
  if (!out) throw PluginError(path + ": cannot write the plugin index");
}

std::string IndexDifference(const PluginIndex& index, const PluginIndex& library) {
  if (index.library != library.library)
    return "the index is for library '" + index.library + "', not '" + library.library + "'";
  if (index.abi != library.abi)
    return "the index says ABI " + std::to_string(index.abi) + ", the library has ABI " +
           std::to_string(library.abi);
  auto find = [](const PluginIndex& in, const std::string& name) -> const IndexedPlugin* {
    for (const IndexedPlugin& p : in.plugins)
      if (p.name == name) return &p;
    return nullptr;
  };
  for (const IndexedPlugin& listed : index.plugins) {
    const IndexedPlugin* actual = find(library, listed.name);
    if (!actual) return "the index lists plugin '" + listed.name + "', the library has none of that name";
    if (listed.kind != actual->kind)
      return "the index lists plugin '" + listed.name + "' as " + listed.kind +
             ", the library's is " + actual->kind;
    if (listed.version != actual->version)
      return "the index lists plugin '" + listed.name + "' version " + listed.version +
             ", the library's is " + actual->version;
    if (listed.interface_version != actual->interface_version)
      return "the index lists plugin '" + listed.name + "' with " + listed.kind +
             " interface version " + std::to_string(listed.interface_version) +
             ", the library's has " + std::to_string(actual->interface_version);
    if (listed.family != actual->family || listed.family_default != actual->family_default)
      return "the index lists plugin '" + listed.name + "' in family '" + listed.family +
             "', the library's is in '" + actual->family + "'";
    if (listed.summary != actual->summary)
      return "the index lists plugin '" + listed.name + "' with another summary than the library's";
    // Compared where both say (an older index has none; a load's check skips them).
    if (!listed.defaults.empty() && !actual->defaults.empty() &&
        (listed.defaults != actual->defaults || listed.slots != actual->slots))
      return "the index lists plugin '" + listed.name +
             "' with other defaults than the library's (its section {plugin: " + listed.name +
             "} as validation fills it in)";
  }
  for (const IndexedPlugin& actual : library.plugins)
    if (!find(index, actual.name))
      return "the library has plugin '" + actual.name + "', which the index does not list";
  return "";
}

}  // namespace gig
