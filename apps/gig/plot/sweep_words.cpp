#include "sweep_words.h"

#include <filesystem>

#include "figure.h"
#include "gig/bounded_json.h"
#include "gig/file_kind.h"
#include "point_run.h"
#include "run_data.h"
#include "safe_text.h"
#include "sweep_figures.h"

namespace gig::plot {

namespace {

// The keys whose value names the thing itself: written without the key.
bool IsNamingKey(const std::string& key) {
  return key == "plugin" || key == "concept" || key == "name" || key == "kind" || key == "label";
}

void Flatten(const Json& v, std::string& out) {
  auto add = [&](const std::string& text) {
    if (!text.empty()) out += (out.empty() ? "" : " ") + text;
  };
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (it->is_object() || it->is_array()) {
        if (!IsNamingKey(it.key()) && !it->is_object()) add(it.key());
        Flatten(*it, out);
      } else {
        add(IsNamingKey(it.key()) ? ShortValueText(*it, 1000) : it.key() + " " + ShortValueText(*it, 1000));
      }
    }
  } else if (v.is_array()) {
    std::string items;
    for (const auto& x : v) items += (items.empty() ? "" : ", ") + ShortValueText(x, 1000);
    add(items);
  } else {
    add(ShortValueText(v, 1000));
  }
}

// At most `max_chars` code points, then "…".
std::string Cut(const std::string& text, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
    if (chars++ == max_chars) return text.substr(0, i) + "…";
  }
  return text;
}

const Json* AxisEntry(const SweepData& s, const std::string& axis) {
  if (!s.doc.contains("axes") || !s.doc["axes"].is_array()) return nullptr;
  for (const auto& a : s.doc["axes"])  // the document's own (value() would return a copy)
    if (a.is_object() && a.value("name", "") == axis) return &a;
  return nullptr;
}

// Typographic apostrophes: an ASCII one is no plain text (safe_text.h).
std::string Typographic(std::string text) {
  for (std::size_t at = text.find('\''); at != std::string::npos; at = text.find('\'', at))
    text.replace(at, 1, "’");
  return text;
}

std::string Word(const Json& obj, const char* key) {
  const Json v = obj.is_object() ? obj.value(key, Json()) : Json();
  if (!v.is_string() || v.get<std::string>().size() > kMaxRunNameBytes) return "";
  return Typographic(v.get<std::string>());
}

}  // namespace

std::string ShortValueText(const Json& value, std::size_t max_chars) {
  std::string out;
  if (value.is_string()) out = value.get<std::string>();
  else if (value.is_number()) out = Num(value.get<double>());
  else if (value.is_boolean()) out = value.get<bool>() ? "true" : "false";
  else if (value.is_null()) out = "none";
  else Flatten(value, out);
  return Cut(out, max_chars);
}

std::string AxisValueText(const SweepData& s, const std::string& axis, const Json& value) {
  if (const Json* a = AxisEntry(s, axis)) {
    const Json values = a->value("values", Json::array());
    const Json labels = a->value("labels", Json());
    Json names;
    // The compare names, one per value of the compare axis (sweep.json's sweep as run).
    const Json compare = s.doc.value("sweep", Json::object()).value("compare", Json());
    if (compare.is_object() && compare.value("axis", Json()) == axis) names = compare.value("names", Json());
    for (std::size_t i = 0; values.is_array() && i < values.size(); ++i) {
      if (values[i] != value) continue;
      if (labels.is_array() && i < labels.size() && labels[i].is_string()) return Cut(labels[i].get<std::string>(), 48);
      if (names.is_array() && names.size() == values.size() && names[i].is_string())
        return Cut(names[i].get<std::string>(), 48);
    }
  }
  return ShortValueText(value);
}

std::string GroupText(const SweepData& s, const Json& group) {
  std::string out;
  for (auto it = group.begin(); it != group.end(); ++it)
    out += (out.empty() ? "" : ", ") + it.key() + "=" + AxisValueText(s, it.key(), *it);
  return out.empty() ? "all points" : out;
}

std::string GroupValuesText(const SweepData& s, const Json& group) {
  std::string out;
  for (auto it = group.begin(); it != group.end(); ++it)
    out += (out.empty() ? "" : ", ") + AxisValueText(s, it.key(), *it);
  return out.empty() ? "all points" : out;
}

std::string DropCommonLead(std::vector<std::string>& texts) {
  if (texts.size() < 2) return "";
  // The common prefix, cut back to a word boundary that leaves each text a word.
  std::size_t common = texts[0].size();
  for (const auto& t : texts) {
    std::size_t i = 0;
    while (i < common && i < t.size() && t[i] == texts[0][i]) ++i;
    common = i;
  }
  std::size_t cut = texts[0].rfind(' ', common);
  if (cut == std::string::npos || cut == 0) return "";
  for (const auto& t : texts)
    if (t.size() <= cut + 1 || t[cut] != ' ') return "";
  const std::string lead = texts[0].substr(0, cut);
  for (auto& t : texts) t = t.substr(cut + 1);
  return lead;
}

SweepLanguage ReadSweepLanguage(const SweepData& s) {
  const std::filesystem::path dir = std::filesystem::path(s.path).parent_path();
  int tried = 0;
  for (const auto& row : s.doc.value("points", Json::array())) {
    if (!row.is_object() || !sweep::IsFinished(row.value("status", "")) || !row.value("id", Json()).is_string()) continue;
    const std::string id = row["id"].get<std::string>();
    if (id.empty() || id.find('/') != std::string::npos || id == "..") continue;  // a folder name only
    if (++tried > 3) break;  // points of one sweep share their game
    try {
      const std::string text = ReadRegularFile((dir / "points" / id / "run.json").string(), kMaxRunFileBytes);
      if (text.size() > kMaxRunFileBytes || FindInvalidUtf8(text) != std::string::npos) continue;
      const Json run = ParseBoundedJson(text, kMaxRunJsonDepth);
      const Json language = run.value("language", Json());
      SweepLanguage l{Word(run, "value_name"), Word(language, "value_symbol"), Word(language, "value_name"),
                      Word(language, "follower_action"), Word(language, "follower_outcome"), ""};
      if (!l.value_symbol.empty()) {
        l.follower_words = Word(s.doc, "follower_words");
        return l;
      }
    } catch (const std::exception&) {
      // unreadable, not JSON: try the next point
    }
  }
  return {};
}

std::string MetricWords(const std::string& metric, const SweepLanguage& l, bool short_form) {
  if (metric == "value") {
    if (l.value_symbol.empty()) return "the game’s value";
    if (short_form || l.value_name.empty() || l.value_name == l.value_symbol) return l.value_symbol;
    return l.value_symbol + " (" + l.value_name + ")";
  }
  if (metric == "follower_value") {
    // The assessed follower's words before the game's general ones.
    if (!l.follower_words.empty() && !l.value_symbol.empty()) return l.value_symbol + " " + l.follower_words;
    std::string outcome = l.follower_outcome;
    // "lambda2 under ...": the value's key spoken as its symbol.
    if (!l.value_key.empty() && !l.value_symbol.empty() && outcome.rfind(l.value_key + " ", 0) == 0)
      outcome = l.value_symbol + outcome.substr(l.value_key.size());
    if (!outcome.empty()) return outcome;
    if (!l.value_symbol.empty())
      return l.value_symbol + " after the assessed follower’s " + (l.follower_action.empty() ? "action" : l.follower_action);
    return "the game’s value after the assessed follower’s response";
  }
  if (metric == "steps") return "steps run";
  if (metric == "solves") return "solves";
  if (metric == "solver_failures") return "solver failures";
  if (metric == "wall_seconds") return "wall time (s)";
  if (metric == "epsilon") return "certified ε";
  return metric;
}

}  // namespace gig::plot
