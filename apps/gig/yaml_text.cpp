#include "yaml_text.h"

#include <charconv>
#include <yaml-cpp/yaml.h>

#include "gig/config.h"

namespace gig::app {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kLineWidth = 100;

bool PlainCharacters(const std::string& s) {
  if (s.empty()) return false;
  const char first = s.front();
  if (!(std::isalnum(static_cast<unsigned char>(first)) || first == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == ':' || c == '/' || c == '+'))
      return false;
  return true;
}

std::string String(const std::string& s) {
  // Plain only when gig reads it back as this very string (not a number,
  // a boolean or null).
  if (PlainCharacters(s)) {
    try {
      const Json back = ToJson(YAML::Load(s));
      if (back.is_string() && back.get<std::string>() == s) return s;
    } catch (const YAML::Exception&) {
    }
  }
  return Json(s).dump();  // a JSON string is a YAML double-quoted scalar
}

std::string Scalar(const Json& j) {
  if (j.is_string()) return String(j.get<std::string>());
  if (j.is_number_float()) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, j.get<double>());
    return std::string(buffer, result.ptr);
  }
  return j.dump();  // integers, booleans, null
}

bool IsScalar(const Json& j) { return !j.is_array() && !j.is_object(); }

bool IsFlatList(const Json& j) {
  if (!j.is_array()) return false;
  for (const Json& item : j)
    if (!IsScalar(item)) return false;
  return true;
}

std::string FlatList(const Json& j) {
  std::string out = "[";
  for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + Scalar(j[i]);
  return out + "]";
}

// A list of flat lists, e.g. positions or links: one flow list, wrapped.
bool IsListOfFlatLists(const Json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const Json& item : j)
    if (!IsFlatList(item)) return false;
  return true;
}

// `start` is the column the text starts at; continuation lines at `indent`.
std::string WrappedList(const Json& j, std::size_t start, const std::string& indent) {
  std::string out = "[";
  std::size_t column = start + 1;
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string item = FlatList(j[i]) + (i + 1 < j.size() ? "," : "]");
    if (i > 0) {
      if (column + 1 + item.size() > kLineWidth) {
        out += "\n" + indent;
        column = indent.size();
      } else {
        out += " ";
        ++column;
      }
    }
    out += item;
    column += item.size();
  }
  return out;
}

// An inline value (after "key: "), or "" when it needs lines of its own.
std::string Inline(const Json& j, std::size_t start, const std::string& indent) {
  if (IsScalar(j)) return Scalar(j);
  if (j.empty()) return j.is_array() ? "[]" : "{}";
  if (IsFlatList(j)) return FlatList(j);
  if (IsListOfFlatLists(j)) return WrappedList(j, start, indent + "    ");
  return "";
}

void Block(const Json& j, const std::string& indent, std::string& out);

void MapEntries(const Json& j, const std::string& indent, const std::string& first_prefix,
                std::string& out) {
  std::string prefix = first_prefix;
  for (const auto& [key, value] : j.items()) {
    const std::string head = prefix + String(key) + ":";
    const std::string text = Inline(value, head.size() + 1, indent);
    if (!text.empty()) {
      out += head + " " + text + "\n";
    } else {
      out += head + "\n";
      Block(value, indent + "  ", out);
    }
    prefix = indent;
  }
}

void Block(const Json& j, const std::string& indent, std::string& out) {
  if (j.is_object()) {
    MapEntries(j, indent, indent, out);
    return;
  }
  for (const Json& item : j) {  // a list that is not flat
    if (item.is_object() && !item.empty()) {
      MapEntries(item, indent + "  ", indent + "- ", out);
    } else {
      const std::string text = Inline(item, indent.size() + 2, indent + "  ");
      if (!text.empty()) {
        out += indent + "- " + text + "\n";
      } else {
        out += indent + "-\n";
        Block(item, indent + "  ", out);
      }
    }
  }
}

std::string Flow(const Json& j) {
  if (IsScalar(j)) return Scalar(j);
  std::string out = j.is_array() ? "[" : "{";
  bool first = true;
  if (j.is_array()) {
    for (const Json& item : j) {
      out += (first ? "" : ", ") + Flow(item);
      first = false;
    }
  } else {
    for (const auto& [key, value] : j.items()) {
      out += (first ? "" : ", ") + String(key) + ": " + Flow(value);
      first = false;
    }
  }
  return out + (j.is_array() ? "]" : "}");
}

}  // namespace

std::string ToYamlFlow(const Json& value) { return Flow(value); }

std::string ToYamlText(const Json& document) {
  std::string out;
  if (document.is_object() && !document.empty()) {
    Block(document, "", out);
  } else {
    const std::string text = Inline(document, 0, "");
    out = (text.empty() ? document.dump() : text) + "\n";
  }
  return out;
}

}  // namespace gig::app
