// Parameter schemas and validated parameters.
//
// A plugin declares what it accepts as a Schema: every key with its type,
// default, bounds and one line of documentation. The framework validates a
// YAML section against the schema before any factory runs (unknown key with
// "did you mean", wrong type, missing required value, out-of-range value),
// fills in the defaults, and hands the plugin a Params view of the result.
// Every error is a ConfigError carrying the key path and the YAML line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gig/error.h"

namespace gig {

enum class ParamType {
  kBool,
  kInt,
  kDouble,      // an int literal is accepted for a double
  kString,
  kEnum,        // a string from `choices`
  kNumberList,  // a flat list of numbers, e.g. a position [3, 1]
  kObject,      // a map validated against `element`
  kList,        // a list whose items are validated against `element`
                // (an object schema) or, when `element_type` is set, are
                // scalars of that type
  kAny,         // any YAML; the plugin validates it itself (and reports
                // errors with Params::Error so they carry path and line)
};

const char* ToString(ParamType type);

class Schema;

namespace detail {
// yaml-cpp writes doubles with max_digits10 (0.2 -> "0.20000000000000001");
// defaults are written with the shortest text that reads back the same.
inline std::string ShortestDouble(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}
template <typename T>
YAML::Node EncodeDefault(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    return YAML::Node(ShortestDouble(static_cast<double>(value)));
  } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                       std::is_same_v<T, std::vector<float>>) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (auto v : value) list.push_back(ShortestDouble(static_cast<double>(v)));
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  } else {
    return YAML::Node(value);
  }
}
}  // namespace detail

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::kAny;
  std::string doc;                       // one line: what it means, units
  std::optional<YAML::Node> default_value;
  bool required = false;                 // no default and must be given
  std::optional<double> min;             // numbers: inclusive lower bound
  std::optional<double> max;             // numbers: inclusive upper bound
  bool min_exclusive = false;            // min is a strict bound
  bool allow_non_finite = false;         // kDouble: also .inf, -.inf, .nan
  bool is_name = false;                  // kString: a name (gig/text.h IsName)
  std::vector<std::string> choices;      // kEnum
  std::shared_ptr<const Schema> element;  // kObject / kList of objects
  std::optional<ParamType> element_type;  // kList of scalars
  // kAny filled by a plugin of this kind ({plugin: <name>, ...}): the engine
  // validates it against that plugin's schema (see slot.h).
  std::string slot_kind;
};

// Fluent construction:
//   Schema s;
//   s.Double("max_move", "largest move per update (d_γ), metres")
//       .Default(0.2).Min(0.0, /*exclusive=*/true);
//   s.Enum("formulation", {"paper", "linearized"}, "...").Default("paper");
class Schema {
 public:
  class Builder {
   public:
    explicit Builder(ParamSpec* spec) : spec_(spec) {}
    template <typename T>
    Builder& Default(const T& value) {
      spec_->default_value = detail::EncodeDefault(value);
      spec_->required = false;
      return *this;
    }
    Builder& DefaultNode(const YAML::Node& value);
    Builder& Required();
    Builder& Min(double v, bool exclusive = false);
    Builder& Max(double v);
    // Numbers are finite (no .inf, .nan, 1e999) unless a schema says so.
    Builder& AllowNonFinite();
    // A string that must be a name: see gig/text.h.
    Builder& AsName();

   private:
    ParamSpec* spec_;
  };

  Builder Bool(const std::string& key, const std::string& doc);
  Builder Int(const std::string& key, const std::string& doc);
  Builder Double(const std::string& key, const std::string& doc);
  Builder String(const std::string& key, const std::string& doc);
  Builder Enum(const std::string& key, std::vector<std::string> choices,
               const std::string& doc);
  Builder NumberList(const std::string& key, const std::string& doc);
  Builder Object(const std::string& key, std::shared_ptr<const Schema> element,
                 const std::string& doc);
  Builder ListOf(const std::string& key, std::shared_ptr<const Schema> element,
                 const std::string& doc);
  Builder ListOfScalars(const std::string& key, ParamType element_type,
                        const std::string& doc);
  Builder Any(const std::string& key, const std::string& doc);
  // A nested plugin section {plugin: <name>, ...} of plugins of `kind`.
  Builder Slot(const std::string& key, const std::string& kind, const std::string& doc) {
    Builder b = Any(key, doc);
    specs_.back().slot_kind = kind;
    return Builder(&specs_.back());
  }

  // Keys matching none of the specs are errors unless allowed here.
  Schema& AllowUnknownKeys(bool allow = true);
  bool allows_unknown_keys() const { return allow_unknown_; }

  // Adds every spec of `other` (used to merge framework keys of a slot with
  // the keys of the plugin that fills it).
  Schema& Merge(const Schema& other);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* Find(const std::string& key) const;

 private:
  Builder Add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
  bool allow_unknown_ = false;
};

// Where a document came from, for error messages.
struct SourceInfo {
  std::string file;  // "" for an embedded or command-line document
};

// Validates `node` (a map; a null node counts as an empty map) at `path`
// against `schema`. Returns a new node with every default filled in (deep:
// nested objects and lists of objects too). Throws ConfigError on the first
// problem, with path (e.g. "game.players[1].max_move") and line.
//   unknown key:   "unknown key 'max_mvoe'; did you mean 'max_move'?"
//                  "unknown key 'zzz'; known keys: a, b, c"
//   wrong type:    "expected an integer ≥ 1, got \"two\""
//   missing:       "missing required key 'plugin' (<doc>)"
//   out of range:  "expected a number > 0, got -0.2"
//   not finite:    "expected a number > 0, got .inf (numbers must be finite)"
//   not a name:    "expected a name of 1 to 128 characters ..., got \"a b\""
// Integers are read as 64-bit and then held to the bounds and to int.
// A key present with no value (`max_move:`) counts as missing.
YAML::Node Validate(const YAML::Node& node, const Schema& schema,
                    const std::string& path, const SourceInfo& source);

// Path helpers: "a.b" + "c" -> "a.b.c", "a" + 2 -> "a[2]".
std::string JoinPath(const std::string& base, const std::string& key);
std::string JoinPath(const std::string& base, int index);

// 1-based line of a node, -1 when unknown.
int LineOf(const YAML::Node& node);

// The edit distance used for "did you mean" (Levenshtein).
int EditDistance(const std::string& a, const std::string& b);

// A validated section of the document, read by the plugin that owns it.
class Params {
 public:
  Params() = default;
  Params(YAML::Node node, std::string path, SourceInfo source);
  Params(const Params&) = default;
  Params(Params&&) = default;
  // YAML::Node's own assignment rebinds the node it referred to (it would
  // overwrite the previously viewed section of the document); these only
  // rebind the view.
  Params& operator=(const Params& other);
  Params& operator=(Params&& other);

  // Typed access to a key that the schema declared; the value is present
  // because validation filled in its default. Throws ConfigError otherwise.
  bool GetBool(const std::string& key) const;
  int GetInt(const std::string& key) const;
  double GetDouble(const std::string& key) const;
  std::string GetString(const std::string& key) const;
  std::vector<double> GetNumberList(const std::string& key) const;
  bool Has(const std::string& key) const;  // present and not null

  // A nested section (kObject) or an item of a list (kList of objects).
  Params Child(const std::string& key) const;
  std::vector<Params> Children(const std::string& key) const;

  const YAML::Node& node() const { return node_; }
  YAML::Node Raw(const std::string& key) const;  // for kAny values
  const std::string& path() const { return path_; }
  const SourceInfo& source() const { return source_; }

  // A ConfigError about `key` of this section (path and line filled in);
  // plugins use it for semantic checks the schema cannot express.
  ConfigError Error(const std::string& key, const std::string& message) const;
  // The same about a given node under this section (sub_path relative).
  ConfigError ErrorAt(const std::string& sub_path, const YAML::Node& at,
                      const std::string& message) const;

 private:
  YAML::Node node_;
  std::string path_;
  SourceInfo source_;
};

}  // namespace gig
