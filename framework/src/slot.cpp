#include "gig/slot.h"

#include <map>
#include <mutex>

#include "gig/config.h"
#include "gig/provider.h"
#include "gig/text.h"
#include "node_marks.h"

namespace gig {

namespace {

// A slot's schema: the selecting key, the framework's keys, the plugin's.
Schema SlotSchema(const PluginSpec& spec, const std::string& kind, const std::string& selector,
                  const Schema* extra) {
  Schema schema;
  schema.String(selector, "the " + kind + " plugin").Required();
  if (extra) schema.Merge(*extra);
  schema.Merge(spec.schema);
  return schema;
}

// The parsed default section of an index's text, copied from a cache: an
// index's defaults are asked for more than once (validation, then `auto`
// deciding whether a tier can wait), and yaml-cpp's parse takes a hundred
// times as long as a copy (about 0.1 ms for CSDP's sixteen keys).
YAML::Node ParsedDefaults(const std::string& text) {
  static std::mutex mutex;
  static std::map<std::string, YAML::Node> parsed;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = parsed.find(text);
  if (found == parsed.end()) found = parsed.emplace(text, YAML::Load(text)).first;
  return YAML::Clone(found->second);
}

// "Not known from the indexes": an undefined node, false as a condition (a
// default-constructed YAML::Node is a defined null, true).
YAML::Node Unknown() { return YAML::Node(YAML::NodeType::Undefined); }

}  // namespace

std::string DefaultSectionText(const PluginSpec& spec) {
  YAML::Node node(YAML::NodeType::Map);
  node["plugin"] = spec.name;
  YAML::Node normalized;
  try {
    normalized = Validate(node, SlotSchema(spec, spec.kind, "plugin", nullptr), spec.name, SourceInfo{});
  } catch (const std::exception&) {
    return "";  // a required key: no section is complete with the name alone
  }
  const std::string text = EmitYaml(normalized);
  // What the registry would put into a document must read as validation's own.
  const YAML::Node back = YAML::Load(text);
  if (ToJson(back) != ToJson(normalized) || EmitYaml(back) != text) return "";
  return text;
}

YAML::Node IndexedDefaultSection(const Registry& registry, const std::string& kind,
                                 const YAML::Node& node) {
  if (!node || !node.IsMap() || node.size() != 1) return Unknown();
  const YAML::Node name = node["plugin"];
  if (!name || !name.IsScalar()) return Unknown();
  const IndexedPlugin* indexed = registry.IndexedDefaults(name.Scalar(), kind);
  if (indexed == nullptr) return Unknown();
  YAML::Node section = ParsedDefaults(indexed->defaults);
  for (const auto& [key, slot_kind] : indexed->slots) {
    const YAML::Node sub = section[key];
    if (!sub || sub.IsNull()) continue;
    YAML::Node expanded = IndexedDefaultSection(registry, slot_kind, sub);
    if (!expanded) return Unknown();  // a nested default the library must validate
    section[key] = expanded;
  }
  return section;
}

SlotSection ValidateSlot(const Registry& registry, const std::string& kind, const YAML::Node& node,
                         const std::string& path, const SourceInfo& source,
                         const std::string& selector, const Schema* extra) {
  if (node && node.IsScalar() && !node.IsNull()) {
    // Shorthand: `solver: csdp` means `solver: {plugin: csdp}`.
    // The new nodes keep the scalar's line for the messages about them.
    YAML::Node expanded(YAML::NodeType::Map);
    YAML::Node key(selector);
    internal::SetMarkLike(key, node);
    expanded.force_insert(key, internal::CopyKeepingMarks(node));
    internal::SetMarkLike(expanded, node);
    return ValidateSlot(registry, kind, expanded, path, source, selector, extra);
  }
  if (!node || node.IsNull() || !node.IsMap())
    throw ConfigError(path, "expected a map with a '" + selector + "' key naming a " + kind +
                                " plugin",
                      LineOf(node), source.file);
  const YAML::Node name = node[selector];
  if (!name || !name.IsScalar())
    throw ConfigError(path, "missing required key '" + selector + "' (the " + kind +
                                " plugin to use)",
                      LineOf(node), source.file);
  // A provided name, "<prefix>:<target>" (gig/provider.h), is two names.
  if (!IsName(name.Scalar()) && !SplitProvidedName(name.Scalar()))
    throw ConfigError(JoinPath(path, selector),
                      "expected the name of a " + kind + " plugin (" + NameRule() +
                          "; or <provider>:<target>, both such names), got '" +
                          Printable(name.Scalar()) + "'",
                      LineOf(name), source.file);
  const PluginSpec* found = nullptr;
  try {
    found = &registry.Require(name.Scalar(), kind, JoinPath(path, selector), LineOf(name));
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), e.message(), e.line(), source.file);
  }
  const PluginSpec& spec = *found;
  SlotSection slot;
  slot.spec = &spec;
  slot.normalized = Validate(node, SlotSchema(spec, kind, selector, extra), path, source);
  // Nested plugin sections are validated against their own plugins' schemas,
  // so that the whole tree is checked and echoed with its defaults; one that
  // names its plugin alone is read from the indexes, its library not loaded
  // (the conic `auto` solver's tiers of a run that solves no conic program).
  for (const ParamSpec& p : spec.schema.specs()) {
    if (p.slot_kind.empty()) continue;
    const YAML::Node sub = slot.normalized[p.key];
    if (!sub || sub.IsNull()) continue;
    YAML::Node indexed = IndexedDefaultSection(registry, p.slot_kind, sub);
    slot.normalized[p.key] =
        indexed ? indexed
                : ValidateSlot(registry, p.slot_kind, sub, JoinPath(path, p.key), source).normalized;
  }
  slot.params = Params(slot.normalized, path, source);
  return slot;
}

}  // namespace gig
