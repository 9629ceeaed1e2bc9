#include "gig/params.h"

#include "node_marks.h"
#include "scalar_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "gig/error.h"
#include "gig/text.h"

namespace gig {
namespace {
// Gives access to a node's mark (YAML::Node befriends every as_if). The
// validated copy keeps the marks of the input, so that errors raised later
// through Params still name the right line; YAML::Clone would reset them.
struct MarkAccess {};
}  // namespace
}  // namespace gig

namespace YAML {
template <>
struct as_if<gig::MarkAccess, void> {
  static void SetMark(const Node& node, const Mark& mark) {
    node.EnsureNodeExists();
    node.m_pNode->set_mark(mark);
  }
};
}  // namespace YAML

namespace gig {
namespace {

using MarkSetter = YAML::as_if<MarkAccess, void>;
using internal::LooksLikeInteger;
using internal::ParseBool;
using internal::ParseInteger;
using internal::ParseNumber;

bool IsPresent(const YAML::Node& node) {
  return node.IsDefined() && !node.IsNull();
}

// A deep copy that keeps tags, styles and marks.
YAML::Node CopyNode(const YAML::Node& src) {
  if (!src.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node out;
  switch (src.Type()) {
    case YAML::NodeType::Scalar:
      out = YAML::Node(src.Scalar());
      break;
    case YAML::NodeType::Sequence:
      out = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& item : src) out.push_back(CopyNode(item));
      break;
    case YAML::NodeType::Map:
      out = YAML::Node(YAML::NodeType::Map);
      for (const auto& kv : src) out.force_insert(CopyNode(kv.first), CopyNode(kv.second));
      break;
    default:
      out = YAML::Node(YAML::NodeType::Null);
      break;
  }
  if (!src.Tag().empty()) out.SetTag(src.Tag());
  if (src.IsSequence() || src.IsMap()) out.SetStyle(src.Style());
  MarkSetter::SetMark(out, src.Mark());
  return out;
}

YAML::Node NewNodeLike(YAML::NodeType::value type, const YAML::Node& like) {
  YAML::Node out(type);
  if (like.IsDefined()) {
    MarkSetter::SetMark(out, like.Mark());
    if (like.IsSequence() || like.IsMap()) out.SetStyle(like.Style());
    if (!like.Tag().empty() && like.Tag() != "?" && like.Tag() != "!") out.SetTag(like.Tag());
  }
  return out;
}

// The value of `key` in `map` (an undefined node when absent or not a map).
YAML::Node Lookup(const YAML::Node& map, const std::string& key, YAML::Node* key_node = nullptr) {
  if (map.IsDefined() && map.IsMap()) {
    for (const auto& kv : map) {
      if (kv.first.IsScalar() && kv.first.Scalar() == key) {
        if (key_node) *key_node = kv.first;
        return kv.second;
      }
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// --- message pieces ------------------------------------------------------------

std::string FormatNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    return std::to_string(static_cast<long long>(v));
  }
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return detail::ShortestDouble(v);
}

std::string Bounds(const std::optional<double>& min, const std::optional<double>& max,
                   bool min_exclusive) {
  if (min && max) {
    return std::string(" in ") + (min_exclusive ? "(" : "[") + FormatNumber(*min) + ", " +
           FormatNumber(*max) + "]";
  }
  if (min) return std::string(min_exclusive ? " > " : " ≥ ") + FormatNumber(*min);
  if (max) return " ≤ " + FormatNumber(*max);
  return "";
}

std::string JoinList(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    out += items[i];
  }
  return out;
}

// What a spec expects, e.g. "an integer ≥ 1", "a number in [0, 1]".
std::string Expected(ParamType type, const ParamSpec& spec) {
  switch (type) {
    case ParamType::kBool: return "true or false";
    case ParamType::kInt: return "an integer" + Bounds(spec.min, spec.max, spec.min_exclusive);
    case ParamType::kDouble: return "a number" + Bounds(spec.min, spec.max, spec.min_exclusive);
    case ParamType::kString: return spec.is_name ? NameRule() : "a string";
    case ParamType::kEnum: return "one of " + JoinList(spec.choices);
    case ParamType::kNumberList: return "a list of numbers";
    case ParamType::kObject: return "a map";
    case ParamType::kList: return "a list";
    case ParamType::kAny: return "a value";
  }
  return "a value";
}

// How a value reads in "got ...": numbers as written, other scalars quoted,
// containers by kind.
std::string Got(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  const std::string& text = node.Scalar();
  if (node.Tag() != "!" && ParseNumber(text)) return Printable(text);
  return "\"" + Printable(text) + "\"";
}

// For containers expected, a scalar is "a scalar" (its text does not help).
std::string GotForContainer(const YAML::Node& node) {
  if (node.IsDefined() && node.IsScalar()) return "a scalar";
  return Got(node);
}

std::optional<std::string> Suggest(const std::string& given,
                                   const std::vector<std::string>& candidates) {
  int limit = std::max(2, static_cast<int>(given.size()) / 3);
  int best = limit + 1;
  std::optional<std::string> out;
  for (const auto& c : candidates) {
    int d = EditDistance(given, c);
    if (d < best) {
      best = d;
      out = c;
    }
  }
  return out;
}

bool CanDefault(const Schema& schema) {
  for (const auto& spec : schema.specs())
    if (spec.required) return false;
  return true;
}

// --- the validator ---------------------------------------------------------------

class Validator {
 public:
  explicit Validator(const SourceInfo& source) : source_(source) {}

  // `fallback_line`: where to point for keys missing from a null map.
  YAML::Node Map(const YAML::Node& node, const Schema& schema, const std::string& path,
                 int fallback_line) {
    if (IsPresent(node) && !node.IsMap()) {
      Fail(path, "expected a map, got " + GotForContainer(node), LineOf(node));
    }
    int map_line = IsPresent(node) ? LineOf(node) : fallback_line;
    YAML::Node out = NewNodeLike(YAML::NodeType::Map, node);
    std::set<std::string> seen;
    if (IsPresent(node)) {
      for (const auto& kv : node) {
        const YAML::Node& key_node = kv.first;
        const YAML::Node& value = kv.second;
        if (!key_node.IsScalar()) {
          Fail(path, "a key must be a name, got " + Got(key_node), LineOf(key_node));
        }
        const std::string key = key_node.Scalar();
        // Shown shortened: a key may be megabytes long.
        const std::string key_path = JoinPath(path, Printable(key));
        if (!seen.insert(key).second) {
          Fail(key_path, "duplicate key '" + Printable(key) + "'", LineOf(key_node));
        }
        const ParamSpec* spec = schema.Find(key);
        if (!spec) {
          if (schema.allows_unknown_keys()) {
            out.force_insert(CopyNode(key_node), CopyNode(value));
            continue;
          }
          Fail(key_path, UnknownKeyMessage(key, schema), LineOf(key_node));
        }
        if (!IsPresent(value)) {
          std::optional<YAML::Node> filled = Missing(*spec, key_path, LineOf(key_node));
          if (filled) out.force_insert(CopyNode(key_node), *filled);
          continue;
        }
        out.force_insert(CopyNode(key_node), Value(value, *spec, spec->type, key_path,
                                                   LineOf(key_node)));
      }
    }
    for (const auto& spec : schema.specs()) {
      if (seen.count(spec.key)) continue;
      std::optional<YAML::Node> filled = Missing(spec, JoinPath(path, spec.key), map_line);
      if (filled) out.force_insert(YAML::Node(spec.key), *filled);
    }
    return out;
  }

 private:
  [[noreturn]] void Fail(const std::string& path, const std::string& message, int line) const {
    throw ConfigError(path, message, line, source_.file);
  }

  static std::string UnknownKeyMessage(const std::string& key, const Schema& schema) {
    std::vector<std::string> known;
    for (const auto& spec : schema.specs()) known.push_back(spec.key);
    std::string message = "unknown key '" + Printable(key) + "'";
    if (key.size() > kMaxNameLength) return message + "; known keys: " + JoinList(known);
    if (auto suggestion = Suggest(key, known)) return message + "; did you mean '" + *suggestion + "'?";
    if (known.empty()) return message + "; this section takes no keys";
    return message + "; known keys: " + JoinList(known);
  }

  // The value for a key that is absent (or null): its default, validated so
  // that nested defaults are filled in too; nothing when optional.
  std::optional<YAML::Node> Missing(const ParamSpec& spec, const std::string& path, int line) {
    if (spec.required) {
      std::string message = "missing required key '" + spec.key + "'";
      if (!spec.doc.empty()) message += " (" + spec.doc + ")";
      Fail(path, message, line);
    }
    if (spec.default_value && IsPresent(*spec.default_value)) {
      return Value(*spec.default_value, spec, spec.type, path, line);
    }
    if (spec.type == ParamType::kObject && spec.element && CanDefault(*spec.element)) {
      return Map(YAML::Node(), *spec.element, path, line);
    }
    return std::nullopt;
  }

  void CheckRange(double v, const YAML::Node& node, const ParamSpec& spec, ParamType type,
                  const std::string& path) {
    bool low = spec.min && (spec.min_exclusive ? v <= *spec.min : v < *spec.min);
    bool high = spec.max && v > *spec.max;
    if (low || high) Fail(path, "expected " + Expected(type, spec) + ", got " + Got(node), LineOf(node));
  }

  YAML::Node Scalar(const YAML::Node& node, const ParamSpec& spec, ParamType type,
                    const std::string& path) {
    auto wrong = [&](const std::string& extra = "") {
      Fail(path, "expected " + Expected(type, spec) + ", got " + Got(node) + extra, LineOf(node));
    };
    if (!IsPresent(node) || !node.IsScalar()) wrong();
    const std::string& text = node.Scalar();
    switch (type) {
      case ParamType::kBool:
        if (!ParseBool(text)) wrong();
        break;
      case ParamType::kInt: {
        if (!LooksLikeInteger(text)) wrong();
        const auto v = ParseInteger(text);  // 64-bit
        if (!v) wrong(" (beyond the range of a 64-bit integer)");
        CheckRange(static_cast<double>(*v), node, spec, type, path);
        if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
          wrong(" (beyond " + std::to_string(std::numeric_limits<int>::max()) +
                ", the range of this parameter)");
        break;
      }
      case ParamType::kDouble: {
        auto v = ParseNumber(text);
        if (!v) wrong();
        if (!spec.allow_non_finite && !std::isfinite(*v)) wrong(" (numbers must be finite)");
        CheckRange(*v, node, spec, type, path);
        break;
      }
      case ParamType::kString:
        if (spec.is_name && !IsName(text)) wrong();
        break;
      case ParamType::kEnum:
        if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
          auto suggestion = Suggest(text, spec.choices);
          wrong(suggestion ? "; did you mean '" + *suggestion + "'?" : "");
        }
        break;
      default:
        break;
    }
    return CopyNode(node);
  }

  YAML::Node Value(const YAML::Node& node, const ParamSpec& spec, ParamType type,
                   const std::string& path, int key_line) {
    switch (type) {
      case ParamType::kBool:
      case ParamType::kInt:
      case ParamType::kDouble:
      case ParamType::kString:
      case ParamType::kEnum:
        return Scalar(node, spec, type, path);
      case ParamType::kNumberList: {
        if (!node.IsSequence()) {
          Fail(path, "expected a list of numbers, got " + GotForContainer(node), LineOf(node));
        }
        YAML::Node out = NewNodeLike(YAML::NodeType::Sequence, node);
        for (size_t i = 0; i < node.size(); ++i) {
          out.push_back(Scalar(node[i], spec, ParamType::kDouble,
                               JoinPath(path, static_cast<int>(i))));
        }
        return out;
      }
      case ParamType::kObject:
        if (spec.element) return Map(node, *spec.element, path, key_line);
        if (!node.IsMap()) Fail(path, "expected a map, got " + GotForContainer(node), LineOf(node));
        return CopyNode(node);
      case ParamType::kList: {
        if (!node.IsSequence()) {
          Fail(path, "expected a list, got " + GotForContainer(node), LineOf(node));
        }
        YAML::Node out = NewNodeLike(YAML::NodeType::Sequence, node);
        for (size_t i = 0; i < node.size(); ++i) {
          const YAML::Node item = node[i];
          const std::string item_path = JoinPath(path, static_cast<int>(i));
          if (spec.element) {
            out.push_back(Map(item, *spec.element, item_path, LineOf(item)));
          } else if (spec.element_type) {
            out.push_back(Value(item, spec, *spec.element_type, item_path, LineOf(item)));
          } else {
            out.push_back(CopyNode(item));
          }
        }
        return out;
      }
      case ParamType::kAny:
        return CopyNode(node);
    }
    return CopyNode(node);
  }

  const SourceInfo& source_;
};

}  // namespace

const char* ToString(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kString: return "string";
    case ParamType::kEnum: return "enum";
    case ParamType::kNumberList: return "number list";
    case ParamType::kObject: return "object";
    case ParamType::kList: return "list";
    case ParamType::kAny: return "any";
  }
  return "?";
}

// --- Schema ------------------------------------------------------------------------

Schema::Builder& Schema::Builder::DefaultNode(const YAML::Node& value) {
  spec_->default_value = CopyNode(value);
  spec_->required = false;
  return *this;
}

Schema::Builder& Schema::Builder::Required() {
  spec_->required = true;
  spec_->default_value.reset();
  return *this;
}

Schema::Builder& Schema::Builder::Min(double v, bool exclusive) {
  spec_->min = v;
  spec_->min_exclusive = exclusive;
  return *this;
}

Schema::Builder& Schema::Builder::Max(double v) {
  spec_->max = v;
  return *this;
}

Schema::Builder& Schema::Builder::AllowNonFinite() {
  spec_->allow_non_finite = true;
  return *this;
}

Schema::Builder& Schema::Builder::AsName() {
  spec_->is_name = true;
  return *this;
}

Schema::Builder Schema::Add(ParamSpec spec) {
  for (auto& existing : specs_) {
    if (existing.key == spec.key) {
      existing = std::move(spec);
      return Builder(&existing);
    }
  }
  specs_.push_back(std::move(spec));
  return Builder(&specs_.back());
}

namespace {
ParamSpec MakeSpec(const std::string& key, ParamType type, const std::string& doc) {
  ParamSpec spec;
  spec.key = key;
  spec.type = type;
  spec.doc = doc;
  return spec;
}
}  // namespace

Schema::Builder Schema::Bool(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kBool, doc));
}
Schema::Builder Schema::Int(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kInt, doc));
}
Schema::Builder Schema::Double(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kDouble, doc));
}
Schema::Builder Schema::String(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kString, doc));
}
Schema::Builder Schema::Enum(const std::string& key, std::vector<std::string> choices,
                             const std::string& doc) {
  ParamSpec spec = MakeSpec(key, ParamType::kEnum, doc);
  spec.choices = std::move(choices);
  return Add(std::move(spec));
}
Schema::Builder Schema::NumberList(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kNumberList, doc));
}
Schema::Builder Schema::Object(const std::string& key, std::shared_ptr<const Schema> element,
                               const std::string& doc) {
  ParamSpec spec = MakeSpec(key, ParamType::kObject, doc);
  spec.element = std::move(element);
  return Add(std::move(spec));
}
Schema::Builder Schema::ListOf(const std::string& key, std::shared_ptr<const Schema> element,
                               const std::string& doc) {
  ParamSpec spec = MakeSpec(key, ParamType::kList, doc);
  spec.element = std::move(element);
  return Add(std::move(spec));
}
Schema::Builder Schema::ListOfScalars(const std::string& key, ParamType element_type,
                                      const std::string& doc) {
  ParamSpec spec = MakeSpec(key, ParamType::kList, doc);
  spec.element_type = element_type;
  return Add(std::move(spec));
}
Schema::Builder Schema::Any(const std::string& key, const std::string& doc) {
  return Add(MakeSpec(key, ParamType::kAny, doc));
}

Schema& Schema::AllowUnknownKeys(bool allow) {
  allow_unknown_ = allow;
  return *this;
}

Schema& Schema::Merge(const Schema& other) {
  for (const auto& spec : other.specs_) Add(spec);
  allow_unknown_ = allow_unknown_ || other.allow_unknown_;
  return *this;
}

const ParamSpec* Schema::Find(const std::string& key) const {
  for (const auto& spec : specs_)
    if (spec.key == key) return &spec;
  return nullptr;
}

// --- free functions ------------------------------------------------------------------

namespace internal {
YAML::Node CopyKeepingMarks(const YAML::Node& src) { return CopyNode(src); }
void SetMarkLike(const YAML::Node& node, const YAML::Node& like) {
  if (like.IsDefined()) MarkSetter::SetMark(node, like.Mark());
}
}  // namespace internal

YAML::Node Validate(const YAML::Node& node, const Schema& schema, const std::string& path,
                    const SourceInfo& source) {
  Validator validator(source);
  return validator.Map(node, schema, path, LineOf(node));
}

std::string JoinPath(const std::string& base, const std::string& key) {
  if (base.empty()) return key;
  if (key.empty()) return base;
  if (key.front() == '[') return base + key;
  return base + "." + key;
}

std::string JoinPath(const std::string& base, int index) {
  return base + "[" + std::to_string(index) + "]";
}

int LineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return -1;
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return -1;
  return mark.line + 1;
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// --- Params ----------------------------------------------------------------------------

Params::Params(YAML::Node node, std::string path, SourceInfo source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {}

Params& Params::operator=(const Params& other) {
  if (this != &other) {
    node_.reset(other.node_);
    path_ = other.path_;
    source_ = other.source_;
  }
  return *this;
}

Params& Params::operator=(Params&& other) {
  if (this != &other) {
    node_.reset(other.node_);
    path_ = std::move(other.path_);
    source_ = std::move(other.source_);
  }
  return *this;
}

namespace {
YAML::Node Required(const Params& params, const std::string& key) {
  YAML::Node value = Lookup(params.node(), key);
  if (!IsPresent(value)) throw params.Error(key, "missing key '" + key + "'");
  return value;
}
}  // namespace

bool Params::GetBool(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (value.IsScalar())
    if (auto v = ParseBool(value.Scalar())) return *v;
  throw Error(key, "expected true or false, got " + Got(value));
}

int Params::GetInt(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (value.IsScalar()) {
    auto v = ParseInteger(value.Scalar());
    if (v && *v >= std::numeric_limits<int>::min() && *v <= std::numeric_limits<int>::max())
      return static_cast<int>(*v);
  }
  throw Error(key, "expected an integer, got " + Got(value));
}

double Params::GetDouble(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (value.IsScalar())
    if (auto v = ParseNumber(value.Scalar())) return *v;
  throw Error(key, "expected a number, got " + Got(value));
}

std::string Params::GetString(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (value.IsScalar()) return value.Scalar();
  throw Error(key, "expected a string, got " + Got(value));
}

std::vector<double> Params::GetNumberList(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (!value.IsSequence()) throw Error(key, "expected a list of numbers, got " + GotForContainer(value));
  std::vector<double> out;
  out.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    std::optional<double> v;
    if (item.IsDefined() && item.IsScalar()) v = ParseNumber(item.Scalar());
    if (!v) {
      throw ErrorAt(JoinPath(key, static_cast<int>(i)), item, "expected a number, got " + Got(item));
    }
    out.push_back(*v);
  }
  return out;
}

bool Params::Has(const std::string& key) const { return IsPresent(Lookup(node_, key)); }

Params Params::Child(const std::string& key) const {
  YAML::Node value = Required(*this, key);
  if (!value.IsMap()) throw Error(key, "expected a map, got " + GotForContainer(value));
  return Params(value, JoinPath(path_, key), source_);
}

std::vector<Params> Params::Children(const std::string& key) const {
  YAML::Node value = Lookup(node_, key);
  std::vector<Params> out;
  if (!IsPresent(value)) return out;
  if (!value.IsSequence()) throw Error(key, "expected a list, got " + GotForContainer(value));
  const std::string list_path = JoinPath(path_, key);
  for (size_t i = 0; i < value.size(); ++i) {
    out.emplace_back(value[i], JoinPath(list_path, static_cast<int>(i)), source_);
  }
  return out;
}

YAML::Node Params::Raw(const std::string& key) const { return Lookup(node_, key); }

ConfigError Params::Error(const std::string& key, const std::string& message) const {
  YAML::Node key_node;
  YAML::Node value = Lookup(node_, key, &key_node);
  int line;
  if (!value.IsDefined()) {
    line = LineOf(node_);
  } else if (value.IsNull()) {
    line = LineOf(key_node);  // `key:` with nothing: the key's own line
  } else {
    line = LineOf(value);
  }
  return ConfigError(JoinPath(path_, key), message, line, source_.file);
}

ConfigError Params::ErrorAt(const std::string& sub_path, const YAML::Node& at,
                            const std::string& message) const {
  return ConfigError(JoinPath(path_, sub_path), message, LineOf(at), source_.file);
}

}  // namespace gig
