#include "run_data.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gig/file_kind.h"
#include "safe_text.h"

namespace gig::plot {

namespace {

using Json = nlohmann::ordered_json;
using Kind = RunFileError::Kind;

std::string NumberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Checked access to one document, naming the key path in every error. The
// only way the document is read: nothing reaches a figure unchecked.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw RunFileError(Kind::kMalformed, file_ + ": " + path + ": " + what);
  }

  void ExpectObject(const Json& v, const std::string& path) const {
    if (!v.is_object()) Fail(path, std::string("expected an object, got ") + v.type_name());
  }
  const Json& Get(const Json& obj, const std::string& path, const char* key, Json::value_t type) const {
    ExpectObject(obj, path.empty() ? "(document)" : path);
    if (!obj.contains(key)) Fail(Join(path, key), "missing");
    const Json& v = obj[key];
    if (!Is(v, type)) Fail(Join(path, key), std::string("expected ") + TypeName(type) + ", got " + v.type_name());
    return v;
  }
  // Absent or null: nullptr.
  const Json* Optional(const Json& obj, const std::string& path, const char* key, Json::value_t type) const {
    ExpectObject(obj, path.empty() ? "(document)" : path);
    if (!obj.contains(key) || obj[key].is_null()) return nullptr;
    return &Get(obj, path, key, type);
  }

  // A finite number within [lo, hi].
  double Number(const Json& v, const std::string& path, double lo, double hi) const {
    if (!v.is_number()) Fail(path, std::string("expected a number, got ") + v.type_name());
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi))
      Fail(path, (lo == -hi ? "expected a finite number of magnitude at most " + NumberText(hi)
                            : "expected a number from " + NumberText(lo) + " to " + NumberText(hi)) +
                     ", got " + v.dump());
    return x;
  }
  double Number(const Json& obj, const std::string& path, const char* key, double lo, double hi) const {
    return Number(Get(obj, path, key, Json::value_t::number_float), Join(path, key), lo, hi);
  }
  std::optional<double> OptionalNumber(const Json& obj, const std::string& path, const char* key, double lo,
                                       double hi) const {
    const Json* v = Optional(obj, path, key, Json::value_t::number_float);
    return v ? std::optional<double>(Number(*v, Join(path, key), lo, hi)) : std::nullopt;
  }

  // An integer within [lo, hi] (so that it fits an int and sums of a few do too).
  int Int(const Json& v, const std::string& path, int lo, int hi) const {
    if (!v.is_number_integer()) Fail(path, std::string("expected an integer, got ") + v.type_name());
    // Non-negative integers are held unsigned, possibly above INT64_MAX.
    const bool in_range = v.is_number_unsigned()
                              ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::max(hi, 0)) &&
                                    static_cast<std::int64_t>(v.get<std::uint64_t>()) >= lo
                              : v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
    if (!in_range)
      Fail(path, "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + v.dump());
    return static_cast<int>(v.get<std::int64_t>());
  }
  int Int(const Json& obj, const std::string& path, const char* key, int lo, int hi) const {
    return Int(Get(obj, path, key, Json::value_t::number_integer), Join(path, key), lo, hi);
  }
  std::optional<int> OptionalInt(const Json& obj, const std::string& path, const char* key, int lo, int hi) const {
    const Json* v = Optional(obj, path, key, Json::value_t::number_integer);
    return v ? std::optional<int>(Int(*v, Join(path, key), lo, hi)) : std::nullopt;
  }

  std::string String(const Json& v, const std::string& path) const {
    if (!v.is_string()) Fail(path, std::string("expected a string, got ") + v.type_name());
    return v.get<std::string>();
  }
  std::string String(const Json& obj, const std::string& path, const char* key) const {
    return Get(obj, path, key, Json::value_t::string).get<std::string>();
  }
  std::optional<std::string> OptionalString(const Json& obj, const std::string& path, const char* key) const {
    const Json* v = Optional(obj, path, key, Json::value_t::string);
    return v ? std::optional<std::string>(v->get<std::string>()) : std::nullopt;
  }
  bool Bool(const Json& obj, const std::string& path, const char* key) const {
    return Get(obj, path, key, Json::value_t::boolean).get<bool>();
  }

  static std::string Join(const std::string& path, const char* key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  // Numbers: any numeric type reads as a double; integers must be integral.
  static bool Is(const Json& v, Json::value_t type) {
    switch (type) {
      case Json::value_t::number_float: return v.is_number();
      case Json::value_t::number_integer: return v.is_number_integer();
      default: return v.type() == type;
    }
  }
  static const char* TypeName(Json::value_t type) {
    switch (type) {
      case Json::value_t::number_float: return "a number";
      case Json::value_t::number_integer: return "an integer";
      case Json::value_t::string: return "a string";
      case Json::value_t::array: return "a list";
      case Json::value_t::object: return "an object";
      case Json::value_t::boolean: return "true or false";
      default: return "a value";
    }
  }
  std::string file_;
};

constexpr auto kArray = Json::value_t::array;
constexpr auto kObject = Json::value_t::object;
constexpr auto kString = Json::value_t::string;
constexpr auto kBool = Json::value_t::boolean;

class Parser {
 public:
  Parser(const Json& doc, RunData& run) : doc_(doc), run_(run), r_(run.path) {}

  void Run() {
    run_.status = r_.String(doc_, "", "status");
    run_.gig_version = r_.OptionalString(doc_, "", "gig_version").value_or("");
    run_.value_name = Word(doc_, "", "value_name");
    const Json& language = r_.Get(doc_, "", "language", kObject);
    run_.language = {Word(language, "language", "value_symbol"), Word(language, "language", "value_name"),
                     Word(language, "language", "follower_action"), Word(language, "language", "part")};
    const Json& model = r_.Get(doc_, "", "model", kObject);
    // Only the MAS game's model has robots: the figures of robots need it.
    run_.has_robots = model.contains("robots");
    if (run_.has_robots) Model(model);
    const Json& steps = r_.Get(doc_, "", "steps", kArray);
    if (steps.empty()) r_.Fail("steps", "no step recorded");
    for (std::size_t i = 0; i < steps.size(); ++i) Step(steps[i], Reader::Index("steps", i));
    if (const Json* events = r_.Optional(doc_, "", "events", kArray))
      for (std::size_t i = 0; i < events->size(); ++i) Event((*events)[i], Reader::Index("events", i));
    Summary(r_.Get(doc_, "", "summary", kObject));
    if (const Json* config = r_.Optional(doc_, "", "config", kObject)) Config(*config);
  }

 private:
  // A word of the game's language or its value's key: a non-empty string of
  // at most kMaxRunNameBytes bytes.
  std::string Word(const Json& obj, const std::string& path, const char* key) const {
    const std::string word = r_.String(obj, path, key);
    if (word.empty() || word.size() > kMaxRunNameBytes)
      r_.Fail(Reader::Join(path, key), "expected a non-empty string of at most " + std::to_string(kMaxRunNameBytes) +
                                           " bytes, got " + std::to_string(word.size()) + " bytes");
    return word;
  }

  // Index of `name` in `names` (indexed by `index`), added when new.
  static std::size_t IndexOf(std::vector<std::string>& names, std::map<std::string, std::size_t>& index,
                             const std::string& name) {
    const auto [it, added] = index.emplace(name, names.size());
    if (added) names.push_back(name);
    return it->second;
  }

  void Model(const Json& model) {
    const Json& robots = r_.Get(model, "model", "robots", kArray);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string path = Reader::Index("model.robots", i);
      if (!robots[i].is_string()) r_.Fail(path, "expected a robot id (string)");
      const std::string id = robots[i].get<std::string>();
      if (!index_.emplace(id, static_cast<int>(i)).second) r_.Fail(path, "robot " + Shown(id) + " is listed twice");
      run_.robots.push_back(id);
    }
    if (run_.robots.empty()) r_.Fail("model.robots", "no robot");
    run_.robot_layer.assign(run_.robots.size(), -1);
    const Json& layers = r_.Get(model, "model", "layers", kArray);
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const std::string path = Reader::Index("model.layers", l);
      LayerInfo layer;
      layer.name = r_.String(layers[l], path, "name");
      layer.altitude = r_.Number(layers[l], path, "altitude", -kMaxRunCoordinate, kMaxRunCoordinate);
      layer.robots = Robots(r_.Get(layers[l], path, "robots", kArray), path + ".robots");
      for (int r : layer.robots) run_.robot_layer[r] = static_cast<int>(l);
      run_.layers.push_back(std::move(layer));
    }
    for (std::size_t i = 0; i < run_.robots.size(); ++i)
      if (run_.robot_layer[i] < 0) r_.Fail("model.layers", "robot " + Shown(run_.robots[i]) + " is in no layer");
    const Json& links = r_.Get(model, "model", "links", kArray);
    for (std::size_t k = 0; k < links.size(); ++k) {
      const std::string path = Reader::Index("model.links", k);
      LinkInfo link;
      link.robots = Pair(r_.Get(links[k], path, "robots", kArray), path + ".robots");
      const std::string kind = r_.String(links[k], path, "kind");
      if (kind != "in-layer" && kind != "cross-layer")
        r_.Fail(path + ".kind", "expected in-layer or cross-layer, got " + Shown(kind));
      link.cross_layer = kind == "cross-layer";
      link.is_protected = r_.Bool(links[k], path, "protected");
      run_.links.push_back(link);
    }
  }

  int Robot(const Json& v, const std::string& path) const {
    if (!v.is_string()) r_.Fail(path, "expected a robot id (string)");
    auto it = index_.find(v.get<std::string>());
    if (it == index_.end()) r_.Fail(path, "no robot " + Shown(v.get<std::string>()) + " in model.robots");
    return it->second;
  }
  std::vector<int> Robots(const Json& list, const std::string& path) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(Robot(list[i], Reader::Index(path, i)));
    return out;
  }
  LinkEnds Pair(const Json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2) r_.Fail(path, "expected a link [a, b]");
    return {Robot(v[0], path + "[0]"), Robot(v[1], path + "[1]")};
  }
  std::vector<LinkEnds> Pairs(const Json& list, const std::string& path) const {
    std::vector<LinkEnds> out;
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(Pair(list[i], Reader::Index(path, i)));
    return out;
  }

  void Step(const Json& s, const std::string& path) {
    r_.ExpectObject(s, path);
    StepData step;
    step.step = r_.Int(s, path, "step", 0, kMaxRunStep);
    if (!run_.steps.empty() && step.step <= run_.steps.back().step)
      r_.Fail(path + ".step", "steps out of order (" + std::to_string(step.step) + " after " +
                                  std::to_string(run_.steps.back().step) + ")");
    step.value = r_.Number(s, path, run_.value_name.c_str(), -kMaxRunValue, kMaxRunValue);
    step.follower_value = r_.OptionalNumber(s, path, "follower_value", -kMaxRunValue, kMaxRunValue);
    if (const Json* compared = r_.Optional(s, path, "compared", kObject))
      for (auto it = compared->begin(); it != compared->end(); ++it) {
        const std::string at = path + ".compared." + Shown(it.key(), 40);
        r_.ExpectObject(it.value(), at);
        const std::size_t k = IndexOf(run_.compared, compared_index_, it.key());
        if (auto v = r_.OptionalNumber(it.value(), at, "value", -kMaxRunValue, kMaxRunValue))
          step.compared.push_back({k, *v});
      }
    if (const Json* moves = r_.Optional(s, path, "moves", kArray))
      for (std::size_t i = 0; i < moves->size(); ++i) Move((*moves)[i], Reader::Index(path + ".moves", i), step);
    if (const Json* a = r_.Optional(s, path, "active_events", kArray))
      for (std::size_t i = 0; i < a->size(); ++i)
        step.active_events.push_back(r_.String((*a)[i], Reader::Index(path + ".active_events", i)));
    if (run_.has_robots) RobotsOfStep(s, path, step);
    run_.steps.push_back(std::move(step));
  }

  // One player's move: its value, unless it skipped.
  void Move(const Json& m, const std::string& path, StepData& step) {
    const std::string player = r_.String(m, path, "player");
    const std::size_t k = IndexOf(run_.move_players, player_index_, player);
    const Json* skipped = r_.Optional(m, path, "skipped", kBool);
    if (skipped && skipped->get<bool>()) return;
    // A failed solve may leave no value (null).
    if (auto v = r_.OptionalNumber(m, path, "value", -kMaxRunValue, kMaxRunValue))
      step.player_values.push_back({k, *v});
  }

  // The MAS game's part of a step: the follower's cut, positions, weights,
  // what the events did.
  void RobotsOfStep(const Json& s, const std::string& path, StepData& step) const {
    // A list of links, or (an attack that removes robots) {links, robots}.
    if (s.contains("follower_action") && s["follower_action"].is_object()) {
      const Json& a = s["follower_action"];
      const std::string at = path + ".follower_action";
      if (const Json* w = r_.Optional(a, at, "links", kArray)) step.follower_cut = Pairs(*w, at + ".links");
      if (const Json* v = r_.Optional(a, at, "robots", kArray)) step.follower_robots = Robots(*v, at + ".robots");
    } else if (const Json* w = r_.Optional(s, path, "follower_action", kArray)) {
      step.follower_cut = Pairs(*w, path + ".follower_action");
    }
    const Json& pos = r_.Get(s, path, "positions", kArray);
    if (pos.size() != run_.robots.size())
      r_.Fail(path + ".positions", "expected " + std::to_string(run_.robots.size()) + " positions (one per robot), got " +
                                       std::to_string(pos.size()));
    for (std::size_t i = 0; i < pos.size(); ++i) {
      const std::string at = Reader::Index(path + ".positions", i);
      if (!pos[i].is_array() || pos[i].size() != 3) r_.Fail(at, "expected [x, y, z]");
      double xyz[3];
      for (std::size_t c = 0; c < 3; ++c)
        xyz[c] = r_.Number(pos[i][c], Reader::Index(at, c), -kMaxRunCoordinate, kMaxRunCoordinate);
      step.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    if (const Json* w = r_.Optional(s, path, "weights", kArray)) {
      if (w->size() != run_.links.size())
        r_.Fail(path + ".weights", "expected " + std::to_string(run_.links.size()) + " weights (one per link), got " +
                                       std::to_string(w->size()));
      for (std::size_t k = 0; k < w->size(); ++k)
        step.weights.push_back(r_.Number((*w)[k], Reader::Index(path + ".weights", k), 0, kMaxRunValue));
    }
    if (const Json* v = r_.Optional(s, path, "spoofed", kArray)) step.spoofed = Robots(*v, path + ".spoofed");
    if (const Json* v = r_.Optional(s, path, "failed", kArray)) step.failed = Robots(*v, path + ".failed");
    if (const Json* v = r_.Optional(s, path, "jammed", kArray)) step.jammed = Pairs(*v, path + ".jammed");
  }

  void Event(const Json& e, const std::string& path) {
    r_.ExpectObject(e, path);
    EventInfo ev;
    ev.name = r_.String(e, path, "name");
    ev.plugin = r_.OptionalString(e, path, "plugin").value_or("");
    // An event may start after the last recorded step (the run ended earlier).
    ev.start = r_.Int(e, path, "start", 0, kMaxRunStep);
    if (const Json* end = r_.Optional(e, path, "end", Json::value_t::number_integer)) {
      ev.end = r_.Int(*end, path + ".end", 0, kMaxRunStep);
      if (*ev.end < ev.start)
        r_.Fail(path + ".end", "expected the last step, at least start (" + std::to_string(ev.start) + "), got " +
                                   std::to_string(*ev.end));
    }
    if (run_.has_robots) {
      if (const Json* v = r_.Optional(e, path, "robots", kArray)) ev.robots = Robots(*v, path + ".robots");
      if (const Json* v = r_.Optional(e, path, "links", kArray)) ev.links = Pairs(*v, path + ".links");
    }
    if (const Json* res = r_.Optional(e, path, "resilience", kObject)) {
      const std::string rp = path + ".resilience";
      ev.value_before = r_.OptionalNumber(*res, rp, "value_before", -kMaxRunValue, kMaxRunValue);
      ev.value_min = r_.OptionalNumber(*res, rp, "value_min", -kMaxRunValue, kMaxRunValue);
      ev.deficit = r_.OptionalNumber(*res, rp, "deficit", -kMaxRunValue, kMaxRunValue);
      ev.steps_to_recover = r_.OptionalInt(*res, rp, "steps_to_recover", 0, kMaxRunStep);
    }
    run_.events.push_back(std::move(ev));
  }

  void Summary(const Json& s) {
    SummaryInfo& out = run_.summary;
    out.steps = r_.Int(s, "summary", "steps", 0, kMaxRunStep);
    out.converged = r_.Bool(s, "summary", "converged");
    out.solver_failures = r_.Int(s, "summary", "solver_failures", 0, std::numeric_limits<int>::max());
    out.solves = r_.OptionalInt(s, "summary", "solves", 0, std::numeric_limits<int>::max()).value_or(0);
    out.value = r_.OptionalNumber(s, "summary", run_.value_name.c_str(), -kMaxRunValue, kMaxRunValue);
    out.follower_value = r_.OptionalNumber(s, "summary", "follower_value", -kMaxRunValue, kMaxRunValue);
    // Shown as text only (the MAS game's links are read in the steps).
    if (s.contains("follower_action") && !s["follower_action"].is_null())
      out.follower_action_text = Shown(s["follower_action"].dump(), 200);
    out.solve_seconds = r_.OptionalNumber(s, "summary", "solve_seconds", 0, kMaxRunValue);
    out.wall_seconds = r_.OptionalNumber(s, "summary", "wall_seconds", 0, kMaxRunValue);
  }

  // The config as run: shown whole; only the players' names and the
  // assessed follower's plugin are read.
  void Config(const Json& config) {
    run_.config_json = config.dump(2);
    if (const Json& assess = config.value("assess", Json());
        assess.is_object() && assess.value("plugin", Json()).is_string())
      run_.assessed_by = PlainText(assess["plugin"].get<std::string>(), 60);
    const Json* game = r_.Optional(config, "config", "game", kObject);
    if (!game) return;
    const Json* players = r_.Optional(*game, "config.game", "players", kArray);
    if (!players) return;
    for (std::size_t i = 0; i < players->size(); ++i) {
      const Json& player = (*players)[i];
      const std::string at = Reader::Index("config.game.players", i);
      if (auto name = r_.OptionalString(player, at, "name")) run_.players.push_back(*name);
      // Only a label: a config of another shape (an older one) leaves it "".
      if (!run_.assessed_by.empty() || !player.is_object()) continue;
      const Json& anticipates = player.value("anticipates", Json());
      if (!anticipates.is_object()) continue;
      const Json& follower = anticipates.value("follower", Json());
      if (follower.is_object() && follower.value("plugin", Json()).is_string())
        run_.assessed_by = PlainText(follower["plugin"].get<std::string>(), 60);
    }
  }

  const Json& doc_;
  RunData& run_;
  Reader r_;
  std::map<std::string, int> index_;  // robot ids
  std::map<std::string, std::size_t> compared_index_, player_index_;
};

bool OnlySpace(const std::string& text, std::size_t from) {
  for (std::size_t i = from; i < text.size(); ++i)
    if (!std::isspace(static_cast<unsigned char>(text[i]))) return false;
  return true;
}

}  // namespace

int RunData::FindLink(LinkEnds ends) const {
  for (std::size_t k = 0; k < links.size(); ++k) {
    const LinkEnds& l = links[k].robots;
    if ((l.first == ends.first && l.second == ends.second) || (l.first == ends.second && l.second == ends.first))
      return static_cast<int>(k);
  }
  return -1;
}

namespace {

// Line (from 1) of byte `at` in `text`.
std::size_t LineOf(const std::string& text, std::size_t at) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + std::min(at, text.size()), '\n'));
}

Json ParseJson(const std::string& text, const std::string& name) {
  // A multi-byte character cut at the very end is a truncated file, said below.
  if (const std::size_t bad = FindInvalidUtf8(text); bad != std::string::npos && bad + 4 <= text.size())
    throw RunFileError(Kind::kNotJson, name + ": not a gig run result: not valid UTF-8 at line " +
                                           std::to_string(LineOf(text, bad)) + ", byte " + std::to_string(bad));
  try {
    return ParseBoundedJson(text, kMaxRunJsonDepth);
  } catch (const JsonTooDeep&) {
    throw RunFileError(Kind::kNotJson, name + ": not a gig run result: nested deeper than " +
                                           std::to_string(kMaxRunJsonDepth) + " levels");
  } catch (const Json::parse_error& e) {
    // The parser reached the end of the text: what is there reads as the
    // beginning of a JSON document that was cut short.
    if (e.byte >= text.size() || OnlySpace(text, e.byte > 0 ? e.byte - 1 : 0))
      throw RunFileError(Kind::kTruncated, name + ": truncated: the JSON ends early (after " +
                                               std::to_string(text.size()) + " bytes)");
    throw RunFileError(Kind::kNotJson, name + ": not a gig run result: not valid JSON (" + Shown(e.what(), 200) + ")");
  } catch (const Json::out_of_range& e) {
    // nlohmann: "number overflow parsing '1e999'".
    const std::string what = e.what();
    const std::size_t quote = what.find('\'');
    const std::string number = quote == std::string::npos ? "" : what.substr(quote + 1, what.rfind('\'') - quote - 1);
    throw RunFileError(Kind::kNotJson, name + ": not a gig run result: a number too large for a double (" +
                                           Shown(number, 40) + ")");
  }
}

}  // namespace

RunData ParseRun(const std::string& text, const std::string& name) {
  if (OnlySpace(text, 0))
    throw RunFileError(Kind::kTruncated, name + ": the file is empty (truncated?); expected a gig run result");
  const Json doc = ParseJson(text, name);
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "gig-run")
    throw RunFileError(Kind::kNotGigResult,
                       name + ": not a gig run result: expected a JSON object with \"format\": \"gig-run\"" +
                           (doc.is_object() && doc.contains("format") ? ", got \"format\": " + Shown(doc["format"].dump())
                                                                       : std::string()));
  if (!doc.contains("format_version") || !IsReadableRunFormat(doc["format_version"])) {
    const std::string version = !doc.contains("gig_version") ? "an unknown version"
                                : doc["gig_version"].is_string() ? doc["gig_version"].get<std::string>()
                                                                 : doc["gig_version"].dump();
    const std::string format = doc.contains("format_version") ? doc["format_version"].dump() : "none";
    // Version 2 held the same results under the MAS game's names: say where the mapping is.
    const std::string why = format == "2"
                                ? "; version 3 renamed version 2's keys (lambda2_attacked, worst_attack, alpha, ...: "
                                  "the mapping is in docs/config.md, \"run.json versions\"); re-run the config "
                                  "with this gig"
                                : " (re-run the config with this gig; see docs/config.md, \"run.json versions\")";
    throw RunFileError(Kind::kOtherVersion, name + ": a result of another gig version: written by gig " +
                                                Shown(version) + " with format_version " + Shown(format) +
                                                "; this gig reads format_version " +
                                                std::to_string(kOldestRunFormatVersion) + " to " +
                                                std::to_string(kRunFormatVersion) + why);
  }
  RunData run;
  run.path = name;
  Parser(doc, run).Run();
  return run;
}

std::string AssessedAction(const RunData& run) {
  return run.assessed_by.empty() ? "the follower’s " + run.language.follower_action
                                 : "the " + run.language.follower_action + " of " + run.assessed_by;
}

RunData LoadRun(const std::string& path) {
  // A regular file only (a FIFO would block, a device never ends), read at
  // most one byte past the limit.
  std::string text;
  try {
    text = ReadRegularFile(path, kMaxRunFileBytes);
  } catch (const InputFileError& e) {
    throw RunFileError(Kind::kUnreadable, path + ": cannot read the file: " + e.reason());
  }
  if (text.size() > kMaxRunFileBytes)
    throw RunFileError(Kind::kUnreadable, path + ": larger than " + std::to_string(kMaxRunFileBytes >> 20) +
                                              " MiB, the most a run.json may hold");
  if (const auto problem = ResultPairProblem(path, text)) throw RunFileError(Kind::kMalformed, *problem);
  return ParseRun(text, path);
}

}  // namespace gig::plot
