#include "config_snippet.h"


#include <algorithm>
#include <sstream>
#include <vector>

#include "gig/config.h"
#include "gig/params.h"
#include "gig/plugin.h"

namespace gig::app {

namespace {

// One line of YAML: a default (flow style) or a placeholder for a required key.
std::string ValueText(const ParamSpec& p) {
  if (p.default_value) {
    YAML::Emitter out;
    out << YAML::Flow << *p.default_value;
    return out.c_str();
  }
  switch (p.type) {
    case ParamType::kBool: return "false";
    case ParamType::kInt: return "<integer>";
    case ParamType::kDouble: return "<number>";
    case ParamType::kEnum: return p.choices.empty() ? "<choice>" : p.choices.front();
    case ParamType::kNumberList: return "[<number>, <number>]";
    case ParamType::kList:
      if (p.element_type) return "[<" + std::string(ToString(*p.element_type)) + ">]";
      return "[]";
    default: return "<" + std::string(ToString(p.type)) + ">";
  }
}

std::string Comment(const ParamSpec& p) {
  std::string text = "  # ";
  if (p.required) text += "required: ";
  text += p.doc;
  if (p.type == ParamType::kEnum) {
    text += " (";
    for (std::size_t i = 0; i < p.choices.size(); ++i) text += (i ? " | " : "") + p.choices[i];
    text += ")";
  }
  return text;
}

// The plugins whose sections are being written, outermost first: a nested
// slot never reopens one of them (the auto solver's slots are solvers).
using Open = std::vector<std::string>;

void WriteKeys(std::ostringstream& out, const Registry& registry, const Schema& schema,
               const std::string& indent, std::string first_prefix, Open& open);

// The plugin to show in a nested slot: the default's, else the first of its
// kind that is not open; null if none.
const PluginInfo* SlotPlugin(const Registry& registry, const ParamSpec& p, const Open& open) {
  auto is_open = [&](const std::string& name) {
    return std::find(open.begin(), open.end(), name) != open.end();
  };
  if (p.default_value && p.default_value->IsMap() && (*p.default_value)["plugin"]) {
    const PluginInfo* info = registry.Find((*p.default_value)["plugin"].Scalar());
    if (info && info->schema && !is_open(info->name)) return info;
  }
  // List() loads nothing; Find() loads the one library shown.
  for (const PluginInfo& candidate : registry.List(p.slot_kind)) {
    if (is_open(candidate.name)) continue;
    const PluginInfo* info = registry.Find(candidate.name);
    if (info && info->schema) return info;
  }
  return nullptr;
}

// `key: value` or a nested block for one parameter.
void WriteKey(std::ostringstream& out, const Registry& registry, const ParamSpec& p,
              const std::string& indent, const std::string& prefix, Open& open) {
  if (!p.slot_kind.empty()) {
    // A nested plugin: its own keys at their defaults.
    if (const PluginInfo* nested = SlotPlugin(registry, p, open)) {
      out << prefix << p.key << ":" << Comment(p) << "\n";
      out << indent << "  plugin: " << nested->name << "\n";
      open.push_back(nested->name);
      WriteKeys(out, registry, *nested->schema, indent + "  ", indent + "  ", open);
      open.pop_back();
      return;
    }
  }
  if (p.element && p.type == ParamType::kObject && !p.default_value) {
    out << prefix << p.key << ":" << Comment(p) << "\n";
    WriteKeys(out, registry, *p.element, indent + "  ", indent + "  ", open);
    return;
  }
  if (p.element && p.type == ParamType::kList && p.required) {
    out << prefix << p.key << ":" << Comment(p) << "\n";
    WriteKeys(out, registry, *p.element, indent + "    ", indent + "  - ", open);
    return;
  }
  out << prefix << p.key << ": " << ValueText(p) << Comment(p) << "\n";
}

// Every key of `schema`; the first line starts with `first_prefix` (a list
// item's "- "), the others with `indent`.
void WriteKeys(std::ostringstream& out, const Registry& registry, const Schema& schema,
               const std::string& indent, std::string first_prefix, Open& open) {
  for (const ParamSpec& p : schema.specs()) {
    WriteKey(out, registry, p, indent, first_prefix, open);
    first_prefix = indent;
  }
}

}  // namespace

std::string ConfigSnippet(const Registry& registry, const PluginInfo& info) {
  static const Schema kNone;
  const Schema& schema = info.schema ? *info.schema : kNone;
  std::ostringstream out;
  Open open{info.name};
  if (info.kind == kind::kGame) {
    out << "model:\n  game: " << info.name << "\n";
    WriteKeys(out, registry, schema, "  ", "  ", open);
  } else if (info.kind == kind::kPlayer) {
    out << "game:\n  players:\n    - name: P1\n      plugin: " << info.name << "\n"
        << "      period: 1  # framework key: the player updates at steps that are multiples of this\n"
        << "      anticipates: none  # framework key: none, or {concept: stackelberg, follower: "
           "{plugin: <follower>, ...}}\n";
    WriteKeys(out, registry, schema, "      ", "      ", open);
  } else if (info.kind == kind::kFollower) {
    out << "game:\n  players:\n    - name: P1\n      # ... the player's own keys\n"
        << "      anticipates:\n        concept: stackelberg\n"
        << "        anticipation: scenarios  # framework key: scenarios or enumerate (the follower's "
           "actions), reaction (a follower anticipated through its reaction, e.g. random-failures); "
           "composition names the one that fits\n"
        << "        follower:\n"
        << "          plugin: " << info.name << "\n";
    WriteKeys(out, registry, schema, "          ", "          ", open);
  } else if (info.kind == kind::kSolver) {
    out << "solver:\n  plugin: " << info.name << "\n";
    WriteKeys(out, registry, schema, "  ", "  ", open);
  } else if (info.kind == kind::kConcept) {
    // A dynamics concept solves the top game (game.concept), a subgame
    // concept a player's subgame (anticipates.concept); both take these keys.
    out << "# the top game (game.concept) or a player's subgame (anticipates.concept)\n"
        << "game:\n  concept: " << info.name << "\n";
    WriteKeys(out, registry, schema, "  ", "  ", open);
  } else if (info.kind == kind::kGenerator) {
    // Not a section of a config: its parameters, as a --params file takes them.
    out << "# gig generate " << info.name << " --PARAM VALUE ... (a --params file: the keys below generator:)\n"
        << "generator:\n  plugin: " << info.name << "\n";
    WriteKeys(out, registry, schema, "  ", "  ", open);
  } else if (info.kind == kind::kProvider) {
    // Never named alone: it makes the plugins "<name>:<target>" (gig/provider.h).
    out << "# a provider: name its plugins as " << info.name << ":<target> where a plugin goes, e.g.\n"
        << "game:\n  players:\n    - name: P1\n      plugin: " << info.name << ":<target>\n";
  } else {
    // A family's own kind: the key of whichever schema has a slot of it.
    std::string key = info.kind;
    for (const PluginInfo& other : registry.List())
      if (other.schema)
        for (const ParamSpec& p : other.schema->specs())
          if (p.slot_kind == info.kind) key = p.key;
    out << key << ":\n  plugin: " << info.name << "\n";
    WriteKeys(out, registry, schema, "  ", "  ", open);
  }
  return out.str();
}

}  // namespace gig::app
