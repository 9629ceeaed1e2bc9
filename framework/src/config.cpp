#include "gig/config.h"
#include "gig/file_kind.h"

#include "document_limits.h"
#include "scalar_text.h"
#include "gig/text.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace gig {
namespace {

const char* kNotAMap = "the document must be a map of sections (model, game, solver, ...)";

// Where each document of a YAML stream starts, read with a handler that
// builds nothing. This replaces YAML::LoadAll, which in yaml-cpp 0.7 never
// returns on some malformed input (a stray ',' or ':' where a node should
// start, e.g. "key:\n  , x"): its parser then reports an empty document
// without consuming the token, again and again, and LoadAll collects them
// until memory runs out (fixed upstream in yaml-cpp 0.8, jbeder/yaml-cpp#1319).
class DocumentStarts : public YAML::EventHandler {
 public:
  const YAML::Mark& start() const { return start_; }
  void OnDocumentStart(const YAML::Mark& mark) override { start_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  YAML::Mark start_ = YAML::Mark::null_mark();
};

int MarkLine(const YAML::Mark& mark) { return mark.is_null() || mark.line < 0 ? -1 : mark.line + 1; }

// The first document of `text`, after checking that it is the only one.
// Every document but a stuck one consumes at least one token, so a document
// that starts where the one before started is the parser going round.
std::optional<YAML::Node> OnlyDocument(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  std::vector<YAML::Mark> starts;
  for (DocumentStarts handler; parser.HandleNextDocument(handler); handler = DocumentStarts()) {
    const YAML::Mark& mark = handler.start();
    if (!starts.empty() && mark.pos == starts.back().pos) {
      const std::size_t pos = static_cast<std::size_t>(std::max(mark.pos, 0));
      const std::string at = pos < text.size() ? " '" + Printable(text.substr(pos, 1)) + "'" : "";
      throw ConfigError("", "invalid YAML: unexpected" + at + " at column " + std::to_string(mark.column + 1) +
                                ", where a value should start",
                        MarkLine(mark), file);
    }
    starts.push_back(mark);
  }
  if (starts.size() > 1) {
    throw ConfigError("", "invalid YAML: the file holds " + std::to_string(starts.size()) +
                              " documents (separated by ---); expected one",
                      MarkLine(starts[1]), file);
  }
  if (starts.empty()) return std::nullopt;
  return YAML::Load(text);  // one document: Load reads just that one
}

Document Parse(const std::string& text, const std::string& file) {
  if (text.size() > kMaxConfigBytes) {
    throw ConfigError("", "the file is larger than " + std::to_string(kMaxConfigBytes) +
                              " bytes, the most a config may hold",
                      -1, file);
  }
  internal::CheckUtf8Text(text, file);
  std::optional<YAML::Node> document;
  try {
    document = OnlyDocument(text, file);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("", "invalid YAML: " + e.msg, MarkLine(e.mark), file);
  } catch (const YAML::Exception& e) {
    throw ConfigError("", std::string("invalid YAML: ") + e.what(), -1, file);
  }
  Document doc;
  doc.source.file = file;
  if (!document || !document->IsMap()) {
    throw ConfigError("", kNotAMap, document ? LineOf(*document) : -1, file);
  }
  internal::CheckDocumentTree(*document, "", file);
  doc.root.reset(*document);
  return doc;
}

// A deep copy made of new nodes (so it carries no marks: line -1).
YAML::Node Fresh(const YAML::Node& src) {
  YAML::Node out;
  switch (src.Type()) {
    case YAML::NodeType::Scalar:
      out = YAML::Node(src.Scalar());
      if (!src.Tag().empty()) out.SetTag(src.Tag());
      break;
    case YAML::NodeType::Sequence:
      out = YAML::Node(YAML::NodeType::Sequence);
      for (const auto& item : src) out.push_back(Fresh(item));
      out.SetStyle(src.Style());
      break;
    case YAML::NodeType::Map:
      out = YAML::Node(YAML::NodeType::Map);
      for (const auto& kv : src) out.force_insert(Fresh(kv.first), Fresh(kv.second));
      out.SetStyle(src.Style());
      break;
    default:
      out = YAML::Node(YAML::NodeType::Null);
      break;
  }
  return out;
}

std::string Trim(const std::string& s) {
  size_t begin = 0, end = s.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(s[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(s[end - 1]))) --end;
  return s.substr(begin, end - begin);
}

struct Step {
  bool is_index = false;
  std::string key;
  size_t index = 0;
  std::string path;  // the path up to and including this step
};

const char* Kind(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "empty";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "a scalar";
}

// --- scalar reading for ToJson (YAML 1.2 core schema, decimal) ----------------

bool IsNullText(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}


// Block style, except that a list holding only scalars stays on one line.
YAML::Node Styled(const YAML::Node& src) {
  if (!src.IsDefined()) return YAML::Node();
  switch (src.Type()) {
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      bool flat = src.size() > 0;
      for (const auto& item : src) {
        if (!item.IsScalar() && !item.IsNull()) flat = false;
        out.push_back(Styled(item));
      }
      out.SetStyle(flat ? YAML::EmitterStyle::Flow : YAML::EmitterStyle::Block);
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& kv : src) out.force_insert(Styled(kv.first), Styled(kv.second));
      out.SetStyle(YAML::EmitterStyle::Block);
      return out;
    }
    default:
      return Fresh(src);
  }
}

}  // namespace

Document LoadDocumentFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError("", "cannot read config file: it is a directory", -1, path);
  }
  // A regular file only (a FIFO would block the open, a device never ends),
  // read at most one byte past the limit.
  std::string text;
  try {
    text = ReadRegularFile(path, kMaxConfigBytes);
  } catch (const InputFileError& e) {
    throw ConfigError("", "cannot read config file: " + e.reason(), -1, path);
  }
  return Parse(text, path);
}

Document LoadDocumentString(const std::string& text, const std::string& name) {
  return Parse(text, name);
}

namespace {

// The steps of a key path such as game.players[0].max_move; `fail` throws.
template <typename Fail>
std::vector<Step> ParseKeyPath(const std::string& path_text, const Fail& fail) {
  std::vector<Step> steps;
  std::string so_far;
  size_t i = 0;
  bool expect_key = true;  // at the start and after a '.'
  while (i < path_text.size()) {
    char c = path_text[i];
    if (c == '[') {
      size_t close = path_text.find(']', i);
      if (close == std::string::npos) fail("unclosed '[' in '" + path_text + "'");
      std::string digits = Trim(path_text.substr(i + 1, close - i - 1));
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        fail("bad index '[" + path_text.substr(i + 1, close - i - 1) + "]' in '" + path_text +
             "' (expected [<non-negative integer>])");
      }
      if (steps.empty()) fail("'" + path_text + "' starts with an index; it must start with a key");
      Step step;
      step.is_index = true;
      auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), step.index);
      if (ec != std::errc()) fail("index '" + digits + "' is too large");
      so_far += "[" + digits + "]";
      step.path = so_far;
      steps.push_back(step);
      i = close + 1;
      expect_key = false;
      if (i < path_text.size() && path_text[i] != '.' && path_text[i] != '[') {
        fail("expected '.' or '[' after ']' in '" + path_text + "'");
      }
    } else if (c == ']') {
      fail("unmatched ']' in '" + path_text + "'");
    } else if (c == '.') {
      if (expect_key) fail("empty key in '" + path_text + "'");
      expect_key = true;
      ++i;
    } else {
      if (!expect_key) fail("expected '.' before a key in '" + path_text + "'");
      size_t end = path_text.find_first_of(".[]", i);
      if (end == std::string::npos) end = path_text.size();
      Step step;
      step.key = Trim(path_text.substr(i, end - i));
      if (step.key.empty()) fail("empty key in '" + path_text + "'");
      so_far += (so_far.empty() ? "" : ".") + step.key;
      step.path = so_far;
      steps.push_back(step);
      i = end;
      expect_key = false;
    }
  }
  if (expect_key) fail("empty key at the end of '" + path_text + "'");
  return steps;
}

}  // namespace

void ApplyOverride(Document& doc, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  auto fail = [&](const std::string& message) -> void {
    throw ConfigError(where, message, -1, "");
  };
  size_t eq = assignment.find('=');
  if (eq == std::string::npos) fail("expected key.path=value (no '=' found)");
  const std::string path_text = Trim(assignment.substr(0, eq));
  const std::string value_text = assignment.substr(eq + 1);
  if (path_text.empty()) fail("empty key path before '='");

  // Parse the path into steps.
  const std::vector<Step> steps = ParseKeyPath(path_text, fail);

  // Parse the value.
  YAML::Node value;
  try {
    internal::CheckUtf8Text(value_text, "");
    const YAML::Node parsed = YAML::Load(value_text);
    internal::CheckDocumentTree(parsed, path_text, "");
    value = Fresh(parsed);
  } catch (const YAML::Exception& e) {
    fail("the value is not valid YAML: " + e.msg);
  } catch (const ConfigError& e) {
    fail((e.path().empty() ? "" : e.path() + ": ") + e.message());
  }

  // Walk down, creating missing maps, then set.
  if (!doc.root.IsDefined() || doc.root.IsNull()) doc.root.reset(YAML::Node(YAML::NodeType::Map));
  YAML::Node cur;
  cur.reset(doc.root);
  std::string parent_path;
  for (size_t s = 0; s < steps.size(); ++s) {
    const Step& step = steps[s];
    const bool last = s + 1 == steps.size();
    if (step.is_index) {
      if (!cur.IsSequence()) {
        fail(parent_path + ": cannot take item [" + std::to_string(step.index) + "] of " +
             Kind(cur) + " (not a list)");
      }
      if (step.index >= cur.size()) {
        fail(step.path + ": index " + std::to_string(step.index) + " out of range (the list has " +
             std::to_string(cur.size()) + (cur.size() == 1 ? " item)" : " items)"));
      }
      if (last) {
        cur[step.index] = value;
        return;
      }
      YAML::Node next = cur[step.index];
      cur.reset(next);
    } else {
      if (cur.IsNull()) {
        cur = YAML::Node(YAML::NodeType::Map);  // rewrites the empty value in place
      } else if (!cur.IsMap()) {
        fail((parent_path.empty() ? std::string("the document") : parent_path) + ": cannot set key '" +
             step.key + "' in " + Kind(cur) + " (not a map)");
      }
      if (last) {
        cur[step.key] = value;
        return;
      }
      if (!cur[step.key].IsDefined()) cur[step.key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[step.key];
      cur.reset(next);
    }
    parent_path = step.path;
  }
}

void RemoveKey(Document& doc, const std::string& path) {
  const std::string where = "--unset " + path;
  auto fail = [&](const std::string& message) -> void {
    throw ConfigError(where, message, -1, "");
  };
  const std::string path_text = Trim(path);
  if (path_text.empty()) fail("expected a key path, e.g. game.players[1].anticipates");
  const std::vector<Step> steps = ParseKeyPath(path_text, fail);
  YAML::Node cur;
  cur.reset(doc.root);
  std::string parent_path = "the document";
  for (size_t s = 0; s < steps.size(); ++s) {
    const Step& step = steps[s];
    const bool last = s + 1 == steps.size();
    if (step.is_index) {
      if (!cur.IsSequence()) fail(parent_path + " is " + Kind(cur) + ", not a list");
      if (step.index >= cur.size())
        fail(step.path + ": index " + std::to_string(step.index) + " out of range (the list has " +
             std::to_string(cur.size()) + (cur.size() == 1 ? " item)" : " items)"));
      if (last) {
        YAML::Node kept(YAML::NodeType::Sequence);
        for (size_t k = 0; k < cur.size(); ++k)
          if (k != step.index) kept.push_back(cur[k]);
        kept.SetStyle(cur.Style());
        cur = kept;  // rewrites the list in place
        return;
      }
      YAML::Node next = cur[step.index];
      cur.reset(next);
    } else {
      if (!cur.IsMap() || !cur[step.key].IsDefined())
        fail(step.path + ": no such key to remove");
      if (last) {
        cur.remove(step.key);
        return;
      }
      YAML::Node next = cur[step.key];
      cur.reset(next);
    }
    parent_path = step.path;
  }
}

namespace {

// Whether a plain scalar with this text would read back as something other
// than a string (null, a boolean, a number).
bool ReadsAsNonString(const std::string& s) {
  return IsNullText(s) || internal::ParseBool(s) || internal::ParseInteger(s) ||
         internal::ParseNumber(s);
}

// Emits `node` as Styled() shapes it, but keeps a string a string: yaml-cpp
// drops the "!" tag of a quoted scalar, so "1" would come back as a number.
void EmitStyled(YAML::Emitter& out, const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!" && ReadsAsNonString(node.Scalar()))
        out << YAML::DoubleQuoted << node.Scalar();
      else
        out << node.Scalar();
      return;
    case YAML::NodeType::Sequence:
      out << (node.Style() == YAML::EmitterStyle::Flow ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const auto& item : node) EmitStyled(out, item);
      out << YAML::EndSeq;
      return;
    case YAML::NodeType::Map:
      out << YAML::Block << YAML::BeginMap;
      for (const auto& kv : node) {
        out << YAML::Key;
        EmitStyled(out, kv.first);
        out << YAML::Value;
        EmitStyled(out, kv.second);
      }
      out << YAML::EndMap;
      return;
    default:
      out << YAML::Null;
  }
}

}  // namespace

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;  // (a global Block format would override the node styles)
  EmitStyled(out, Styled(node));
  std::string text = out.c_str();
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text;
}

nlohmann::ordered_json ToJson(const YAML::Node& node) {
  if (!node.IsDefined()) return nullptr;
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() == "!") return s;  // quoted or block scalar: a string
      if (IsNullText(s)) return nullptr;
      if (auto b = internal::ParseBool(s)) return *b;
      if (auto i = internal::ParseInteger(s)) return *i;
      if (auto d = internal::ParseNumber(s); d && std::isfinite(*d)) return *d;
      return s;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& item : node) out.push_back(ToJson(item));
      return out;
    }
    case YAML::NodeType::Map: {
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& kv : node) {
        std::string key;
        if (kv.first.IsScalar()) {
          key = kv.first.Scalar();
        } else {
          YAML::Emitter e;
          e << YAML::Flow << kv.first;
          key = e.c_str();
        }
        out[key] = ToJson(kv.second);
      }
      return out;
    }
  }
  return nullptr;
}

namespace {

// The shortest text that reads back as `d`, with a decimal point when it is
// integral so that it reads back as a double, not an int.
std::string DoubleText(double d) {
  char buf[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  std::string text = buf;
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // n: nan, inf
  return text;
}

}  // namespace

YAML::Node FromJson(const nlohmann::ordered_json& json) {
  switch (json.type()) {
    case nlohmann::ordered_json::value_t::null:
    case nlohmann::ordered_json::value_t::discarded:
      return YAML::Node(YAML::NodeType::Null);
    case nlohmann::ordered_json::value_t::boolean:
      return YAML::Node(json.get<bool>() ? "true" : "false");
    case nlohmann::ordered_json::value_t::number_integer:
      return YAML::Node(std::to_string(json.get<long long>()));
    case nlohmann::ordered_json::value_t::number_unsigned:
      return YAML::Node(std::to_string(json.get<unsigned long long>()));
    case nlohmann::ordered_json::value_t::number_float:
      return YAML::Node(DoubleText(json.get<double>()));
    case nlohmann::ordered_json::value_t::string:
    case nlohmann::ordered_json::value_t::binary: {
      YAML::Node node(json.is_string() ? json.get<std::string>() : json.dump());
      node.SetTag("!");  // a string, whatever it looks like
      return node;
    }
    case nlohmann::ordered_json::value_t::array: {
      YAML::Node node(YAML::NodeType::Sequence);
      for (const auto& item : json) node.push_back(FromJson(item));
      return node;
    }
    case nlohmann::ordered_json::value_t::object: {
      YAML::Node node(YAML::NodeType::Map);
      for (const auto& [key, value] : json.items()) node[key] = FromJson(value);
      return node;
    }
  }
  return YAML::Node(YAML::NodeType::Null);
}

}  // namespace gig
