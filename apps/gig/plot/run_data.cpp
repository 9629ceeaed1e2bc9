#include "run_data.h"

#include "gig/result_pair.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace gig::plot {

namespace {

using Json = nlohmann::ordered_json;
using Kind = RunFileError::Kind;

// Checked access to one document, naming the key path in every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw RunFileError(Kind::kMalformed, file_ + ": " + path + ": " + what);
  }

  const Json& Get(const Json& obj, const std::string& path, const char* key, Json::value_t type) const {
    if (!obj.contains(key)) Fail(Join(path, key), "missing");
    const Json& v = obj[key];
    if (!Is(v, type)) Fail(Join(path, key), std::string("expected ") + TypeName(type) + ", got " + v.type_name());
    return v;
  }
  const Json* Optional(const Json& obj, const std::string& path, const char* key, Json::value_t type) const {
    if (!obj.contains(key) || obj[key].is_null()) return nullptr;
    return &Get(obj, path, key, type);
  }
  double Number(const Json& obj, const std::string& path, const char* key) const {
    return Get(obj, path, key, Json::value_t::number_float).get<double>();
  }
  std::optional<double> OptionalNumber(const Json& obj, const std::string& path, const char* key) const {
    const Json* v = Optional(obj, path, key, Json::value_t::number_float);
    return v ? std::optional<double>(v->get<double>()) : std::nullopt;
  }
  int Int(const Json& obj, const std::string& path, const char* key) const {
    return Get(obj, path, key, Json::value_t::number_integer).get<int>();
  }
  std::string String(const Json& obj, const std::string& path, const char* key) const {
    return Get(obj, path, key, Json::value_t::string).get<std::string>();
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
    if (doc_.contains("gig_version") && doc_["gig_version"].is_string())
      run_.gig_version = doc_["gig_version"].get<std::string>();
    Model(r_.Get(doc_, "", "model", kObject));
    const Json& steps = r_.Get(doc_, "", "steps", kArray);
    if (steps.empty()) r_.Fail("steps", "no step recorded");
    for (std::size_t i = 0; i < steps.size(); ++i) Step(steps[i], Reader::Index("steps", i));
    if (const Json* events = r_.Optional(doc_, "", "events", kArray))
      for (std::size_t i = 0; i < events->size(); ++i) Event((*events)[i], Reader::Index("events", i));
    Summary(r_.Get(doc_, "", "summary", kObject));
    if (doc_.contains("config")) {
      run_.config_json = doc_["config"].dump(2);
      const Json& game = doc_["config"].value("game", Json::object());
      if (game.is_object() && game.contains("players") && game["players"].is_array())
        for (const Json& p : game["players"])
          if (p.is_object() && p.contains("name") && p["name"].is_string())
            run_.players.push_back(p["name"].get<std::string>());
    }
  }

 private:
  void Model(const Json& model) {
    const Json& robots = r_.Get(model, "model", "robots", kArray);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (!robots[i].is_string()) r_.Fail(Reader::Index("model.robots", i), "expected a robot id (string)");
      const std::string id = robots[i].get<std::string>();
      if (!index_.emplace(id, static_cast<int>(i)).second)
        r_.Fail(Reader::Index("model.robots", i), "robot " + id + " is listed twice");
      run_.robots.push_back(id);
    }
    if (run_.robots.empty()) r_.Fail("model.robots", "no robot");
    run_.robot_layer.assign(run_.robots.size(), -1);
    const Json& layers = r_.Get(model, "model", "layers", kArray);
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const std::string path = Reader::Index("model.layers", l);
      LayerInfo layer;
      layer.name = r_.String(layers[l], path, "name");
      layer.altitude = r_.Number(layers[l], path, "altitude");
      layer.robots = Robots(r_.Get(layers[l], path, "robots", kArray), path + ".robots");
      for (int r : layer.robots) run_.robot_layer[r] = static_cast<int>(l);
      run_.layers.push_back(std::move(layer));
    }
    for (std::size_t i = 0; i < run_.robots.size(); ++i)
      if (run_.robot_layer[i] < 0) r_.Fail("model.layers", "robot " + run_.robots[i] + " is in no layer");
    const Json& links = r_.Get(model, "model", "links", kArray);
    for (std::size_t k = 0; k < links.size(); ++k) {
      const std::string path = Reader::Index("model.links", k);
      LinkInfo link;
      link.robots = Pair(r_.Get(links[k], path, "robots", kArray), path + ".robots");
      const std::string kind = r_.String(links[k], path, "kind");
      if (kind != "in-layer" && kind != "cross-layer")
        r_.Fail(path + ".kind", "expected in-layer or cross-layer, got " + kind);
      link.cross_layer = kind == "cross-layer";
      link.is_protected = r_.Get(links[k], path, "protected", kBool).get<bool>();
      run_.links.push_back(link);
    }
  }

  int Robot(const Json& v, const std::string& path) const {
    if (!v.is_string()) r_.Fail(path, "expected a robot id (string)");
    auto it = index_.find(v.get<std::string>());
    if (it == index_.end()) r_.Fail(path, "no robot " + v.get<std::string>() + " in model.robots");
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
    if (!s.is_object()) r_.Fail(path, "expected an object");
    StepData step;
    step.step = r_.Int(s, path, "step");
    if (!run_.steps.empty() && step.step <= run_.steps.back().step)
      r_.Fail(path + ".step", "steps out of order (" + std::to_string(step.step) + " after " +
                                  std::to_string(run_.steps.back().step) + ")");
    step.lambda2 = r_.Number(s, path, "lambda2");
    step.lambda2_attacked = r_.OptionalNumber(s, path, "lambda2_attacked");
    step.lambda2_greedy = r_.OptionalNumber(s, path, "lambda2_greedy");
    if (const Json* w = r_.Optional(s, path, "worst_attack", kArray)) step.worst_attack = Pairs(*w, path + ".worst_attack");
    const Json& pos = r_.Get(s, path, "positions", kArray);
    if (pos.size() != run_.robots.size())
      r_.Fail(path + ".positions", "expected " + std::to_string(run_.robots.size()) + " positions (one per robot), got " +
                                       std::to_string(pos.size()));
    for (std::size_t i = 0; i < pos.size(); ++i) {
      const Json& p = pos[i];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        r_.Fail(Reader::Index(path + ".positions", i), "expected [x, y, z]");
      step.positions.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
    }
    if (const Json* w = r_.Optional(s, path, "weights", kArray)) {
      if (w->size() != run_.links.size())
        r_.Fail(path + ".weights", "expected " + std::to_string(run_.links.size()) + " weights (one per link), got " +
                                       std::to_string(w->size()));
      for (std::size_t k = 0; k < w->size(); ++k) {
        if (!(*w)[k].is_number()) r_.Fail(Reader::Index(path + ".weights", k), "expected a number");
        step.weights.push_back((*w)[k].get<double>());
      }
    }
    if (const Json* a = r_.Optional(s, path, "active_events", kArray))
      for (std::size_t i = 0; i < a->size(); ++i) {
        if (!(*a)[i].is_string()) r_.Fail(Reader::Index(path + ".active_events", i), "expected an event name");
        step.active_events.push_back((*a)[i].get<std::string>());
      }
    if (const Json* v = r_.Optional(s, path, "spoofed", kArray)) step.spoofed = Robots(*v, path + ".spoofed");
    if (const Json* v = r_.Optional(s, path, "failed", kArray)) step.failed = Robots(*v, path + ".failed");
    if (const Json* v = r_.Optional(s, path, "jammed", kArray)) step.jammed = Pairs(*v, path + ".jammed");
    run_.steps.push_back(std::move(step));
  }

  void Event(const Json& e, const std::string& path) {
    if (!e.is_object()) r_.Fail(path, "expected an object");
    EventInfo ev;
    ev.name = r_.String(e, path, "name");
    if (const Json* p = r_.Optional(e, path, "plugin", kString)) ev.plugin = p->get<std::string>();
    ev.start = r_.Int(e, path, "start");
    if (e.contains("end") && !e["end"].is_null()) ev.end = r_.Int(e, path, "end");
    if (const Json* v = r_.Optional(e, path, "robots", kArray)) ev.robots = Robots(*v, path + ".robots");
    if (const Json* v = r_.Optional(e, path, "links", kArray)) ev.links = Pairs(*v, path + ".links");
    if (const Json* res = r_.Optional(e, path, "resilience", kObject)) {
      const std::string rp = path + ".resilience";
      ev.lambda2_before = r_.OptionalNumber(*res, rp, "lambda2_before");
      ev.lambda2_min = r_.OptionalNumber(*res, rp, "lambda2_min");
      ev.deficit = r_.OptionalNumber(*res, rp, "deficit");
      if (res->contains("steps_to_recover") && !(*res)["steps_to_recover"].is_null())
        ev.steps_to_recover = r_.Int(*res, rp, "steps_to_recover");
    }
    run_.events.push_back(std::move(ev));
  }

  void Summary(const Json& s) {
    SummaryInfo& out = run_.summary;
    out.steps = r_.Int(s, "summary", "steps");
    out.converged = r_.Get(s, "summary", "converged", kBool).get<bool>();
    out.solver_failures = r_.Int(s, "summary", "solver_failures");
    if (s.contains("solves") && s["solves"].is_number_integer()) out.solves = s["solves"].get<int>();
    out.lambda2 = r_.OptionalNumber(s, "summary", "lambda2");
    out.lambda2_attacked = r_.OptionalNumber(s, "summary", "lambda2_attacked");
    out.solve_seconds = r_.OptionalNumber(s, "summary", "solve_seconds");
    out.wall_seconds = r_.OptionalNumber(s, "summary", "wall_seconds");
  }

  const Json& doc_;
  RunData& run_;
  Reader r_;
  std::map<std::string, int> index_;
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

RunData ParseRun(const std::string& text, const std::string& name) {
  if (OnlySpace(text, 0))
    throw RunFileError(Kind::kTruncated, name + ": the file is empty (truncated?); expected a gig run result");
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // The parser reached the end of the text: what is there reads as the
    // beginning of a JSON document that was cut short.
    if (e.byte >= text.size() || OnlySpace(text, e.byte > 0 ? e.byte - 1 : 0))
      throw RunFileError(Kind::kTruncated, name + ": truncated: the JSON ends early (after " +
                                               std::to_string(text.size()) + " bytes)");
    throw RunFileError(Kind::kNotJson, name + ": not a gig run result: not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "gig-run")
    throw RunFileError(Kind::kNotGigResult,
                       name + ": not a gig run result: expected a JSON object with \"format\": \"gig-run\"" +
                           (doc.is_object() && doc.contains("format") ? ", got \"format\": " + doc["format"].dump()
                                                                       : std::string()));
  if (!doc.contains("format_version") || doc["format_version"] != kRunFormatVersion) {
    const std::string version = !doc.contains("gig_version") ? "an unknown version"
                                : doc["gig_version"].is_string() ? doc["gig_version"].get<std::string>()
                                                                 : doc["gig_version"].dump();
    const std::string format = doc.contains("format_version") ? doc["format_version"].dump() : "none";
    throw RunFileError(Kind::kOtherVersion,
                       name + ": a result of another gig version: written by gig " + version + " with format_version " +
                           format + "; this gig reads format_version " + std::to_string(kRunFormatVersion) +
                           " (re-run the config with this gig)");
  }
  RunData run;
  run.path = name;
  Parser(doc, run).Run();
  return run;
}

RunData LoadRun(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunFileError(Kind::kUnreadable, path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw RunFileError(Kind::kUnreadable, path + ": cannot read the file");
  if (const auto problem = ResultPairProblem(path, text.str())) throw RunFileError(Kind::kMalformed, *problem);
  return ParseRun(text.str(), path);
}

}  // namespace gig::plot
