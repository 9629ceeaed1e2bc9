// Loading and editing a configuration document.
//
// A document is a YAML map of sections (model, game, solver, ...). It is
// loaded from a file or from an embedded string, edited by command-line
// overrides (`--set game.players[0].max_move=0.1`), then each section is
// validated against the schema of the plugin that owns it (see params.h).
// Every problem is a ConfigError naming the file, the line and the key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "gig/error.h"
#include "gig/params.h"

namespace gig {

struct Document {
  YAML::Node root;    // a map
  SourceInfo source;  // where it came from

  Document() = default;
  Document(YAML::Node root_node, SourceInfo source_info)
      : root(root_node), source(std::move(source_info)) {}
  Document(const Document&) = default;
  Document(Document&&) = default;
  // YAML::Node's assignment overwrites the node it referred to (so assigning
  // a document would rewrite the tree it held before, and everything sharing
  // it); these rebind to the other document instead.
  Document& operator=(const Document& other) {
    if (this != &other) {
      root.reset(other.root);
      source = other.source;
    }
    return *this;
  }
  Document& operator=(Document&& other) { return *this = static_cast<const Document&>(other); }
};

// Limits of every document (docs/config.md, "Limits"): the file's size, and
// the tree its aliases expand to (nodes, bytes of scalar text, nesting).
inline constexpr std::size_t kMaxConfigBytes = 8u << 20;           // 8 MiB
inline constexpr std::size_t kMaxConfigNodes = 1'000'000;
inline constexpr std::size_t kMaxConfigExpandedBytes = 64u << 20;  // 64 MiB
inline constexpr int kMaxConfigDepth = 64;

// Reads and parses a file. Throws ConfigError:
//   "cannot read config file: <reason>"                 (file set, no line)
//   "the file is larger than 8388608 bytes ..."         (file set, no line)
//   "the file is not valid UTF-8 ..."                   (the line of the bad byte)
//   "the document expands to more than ... nodes", "an alias refers to a node
//   that contains it (a cycle)", "nested deeper than 64 levels"
//                                                       (key path and line)
//   "invalid YAML: <parser message>"                    (with the parser's line)
//   "the document must be a map of sections (model, game, solver, ...)"
Document LoadDocumentFile(const std::string& path);

// The same for a document held in memory; `name` stands for the file in
// messages, e.g. "<embedded case1>".
Document LoadDocumentString(const std::string& text, const std::string& name);

// Applies one `key.path=value` override: keys separated by dots, list items
// by [i] (e.g. `game.players[0].max_move=0.1`, `model.layers[1].robots[0]=[0.5, 0]`).
// The value is parsed as YAML (`[1, 2]`, `true`, `{a: 1}`); missing map keys
// on the way are created. Throws ConfigError at path "--set <assignment>"
// for a malformed assignment, an index out of range or an index into
// something that is not a list, and for a value that breaks the limits above. The values set carry no line (-1).
void ApplyOverride(Document& doc, const std::string& assignment);

// Removes the key or list item at `path` (`--unset game.players[1]`, same
// path syntax as ApplyOverride), so that its default applies again. Throws
// ConfigError at "--unset <path>" when there is no such key or item.
void RemoveKey(Document& doc, const std::string& path);

// The node as block-style YAML (lists of scalars stay on one line: [3, 1]).
std::string EmitYaml(const YAML::Node& node);

// The node as JSON: plain scalars become numbers (int when integral text),
// booleans (true/false) or null (null, ~, empty) where they read as such;
// quoted scalars stay strings. Map key order is preserved.
nlohmann::ordered_json ToJson(const YAML::Node& node);

// The inverse of ToJson: strings become quoted scalars (so "1" stays a
// string), numbers plain scalars that read back as the same double, null an
// empty node. ToJson(FromJson(j)) == j for every j without NaN or infinity.
YAML::Node FromJson(const nlohmann::ordered_json& json);

}  // namespace gig
