#include "gig/recorder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gig/action_rules.h"
#include "gig/error.h"
#include "gig/resilience.h"
#include "gig/result_pair.h"
#include "gig/resume.h"

#ifndef GIG_VERSION
#define GIG_VERSION "unknown"
#endif

namespace gig {

namespace {

std::string CsvNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// A recorded number as the table writes it ("" when absent, null or not finite).
std::string CsvNumber(const Json& obj, const std::string& key) {
  return obj.contains(key) && obj[key].is_number() ? CsvNumber(obj[key].get<double>()) : "";
}

Json OrNull(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// The resilience figures of an event on the per-step series `key`.
Json ResilienceOf(const Json& steps, const std::string& key, const EventWindow& window) {
  std::vector<double> values;
  for (const auto& s : steps) {
    if (!s.contains(key) || !s[key].is_number()) return nullptr;
    values.push_back(s[key].get<double>());
  }
  const Resilience r = MeasureResilience(values, window);
  Json j = Json::object();
  j["value_before"] = OrNull(r.before);
  j["value_min"] = OrNull(r.minimum);
  j["steps_to_recover"] = r.steps_to_recover ? Json(*r.steps_to_recover) : Json(nullptr);
  j["deficit"] = r.deficit;
  return j;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace

RunRecorder::RunRecorder(const Composition& composition) : composition_(composition) {}

void RunRecorder::OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) {
  const Game& game = *composition_.game;
  const std::string value_name = game.ValueName();
  Json s = Json::object();
  s["step"] = step;
  Json described = game.Describe(state);
  s[value_name] = described[value_name];
  if (composition_.assessor) {
    const FollowerResponse reply = composition_.assessor->BestResponse(state);
    s["follower_value"] = reply.value;
    // Typed by the game (an attack that removes robots names them apart).
    s["follower_action"] = RecordedAction(game, reply.action.get());
    if (!reply.details.is_null()) s["follower_details"] = reply.details;
  }
  if (!composition_.compared.empty()) {
    Json compared = Json::object();
    for (const auto& c : composition_.compared) {
      const FollowerResponse r = c.follower->BestResponse(state);
      compared[c.name] = Json{{"value", r.value}, {"action", RecordedAction(game, r.action.get())}};
    }
    s["compared"] = compared;
  }
  for (auto it = described.begin(); it != described.end(); ++it)
    if (it.key() != value_name) s[it.key()] = std::move(it.value());
  if (!composition_.events.empty()) {
    Json active = Json::array();
    for (const auto& e : composition_.events)
      if (e.window.Active(step)) active.push_back(e.name);
    s["active_events"] = active;
  }

  Json move_list = Json::array();
  for (const auto& m : moves) {
    Json j = Json::object();
    j["player"] = m.player;
    if (m.skipped) {
      j["skipped"] = true;
      j["reason"] = "nothing moved since its last update";
    } else {
      const Response& r = m.response;
      // No value (NaN, e.g. a player that is a game): null, as a failed solve may leave.
      j["value"] = std::isfinite(r.value) ? Json(r.value) : Json(nullptr);
      j["status"] = ToString(r.solve.status);
      j["solver_code"] = r.solve.solver_code;
      j["solver_message"] = r.solve.solver_message;
      j["iterations"] = r.solve.iterations;
      j["seconds"] = r.solve.seconds;
      j["move_size"] = r.move ? r.move->Size() : 0.0;
      j["move"] = r.move ? r.move->ToJson() : Json::object();
      j["details"] = r.details;
      if (!m.safeguard.is_null()) j["safeguard"] = m.safeguard;
      if (!IsUsable(r.solve.status)) ++solver_failures_;
    }
    move_list.push_back(std::move(j));
  }
  // Moved, not copied: a move's details may be large (every equilibrium of
  // a finite game), and each copy is as many allocations again.
  s["moves"] = std::move(move_list);
  if (static_cast<std::size_t>(step) < expected_.size()) s = Replayed(step, s);
  steps_.push_back(std::move(s));
  const Json& recorded = steps_.back();
  AddTableRow(recorded, state);
  if (on_step) on_step(recorded);
}

void RunRecorder::ExpectSteps(Json recorded) { expected_ = std::move(recorded); }

Json RunRecorder::Replayed(int step, const Json& computed) const {
  const Json& recorded = expected_[static_cast<std::size_t>(step)];
  // Compared as written (NaN is written as null), timings aside.
  if (WithoutTimings(Json::parse(computed.dump())) != WithoutTimings(recorded)) {
    std::string first = "the step";
    for (auto it = recorded.begin(); it != recorded.end(); ++it)
      if (!computed.contains(it.key()) ||
          WithoutTimings(Json::parse(computed[it.key()].dump())) != WithoutTimings(it.value())) {
        first = "'" + it.key() + "'";
        break;
      }
    throw ResumeError("cannot resume: taking step " + std::to_string(step) + " again gave another " + first +
                " than the one recorded (the plugins, solver or machine compute differently now); "
                "run the config again instead");
  }
  return recorded;  // the recorded step, with its own timings
}

Json RunRecorder::WithoutTimings(Json step) {
  if (step.is_object() && step.contains("moves") && step["moves"].is_array())
    for (auto& m : step["moves"])
      if (m.is_object()) m.erase("seconds");
  return step;
}

// The step table: fixed columns, then one group per player, then the game's.
void RunRecorder::AddTableRow(const Json& s, const State& state) {
  const Game& game = *composition_.game;
  const std::string value_name = game.ValueName();
  std::vector<std::string> header{"step", value_name, "follower_value", "follower_action", "moved"};
  std::string moved;
  for (const auto& m : s["moves"])
    if (!m.value("skipped", false)) moved += (moved.empty() ? "" : "+") + m["player"].get<std::string>();
  std::vector<std::string> row{std::to_string(s["step"].get<int>()), CsvNumber(s, value_name),
                               CsvNumber(s, "follower_value"),
                               s.contains("follower_action") ? s["follower_action"].dump() : "",
                               moved};
  if (!composition_.events.empty()) {
    header.push_back("active_events");
    std::string active;
    for (const auto& name : s["active_events"]) active += (active.empty() ? "" : "+") + name.get<std::string>();
    row.push_back(active);
  }
  for (const auto& p : composition_.players) {
    header.insert(header.end(), {p.name + ".value", p.name + ".status", p.name + ".iterations",
                                 p.name + ".seconds"});
    const Json* mine = nullptr;
    for (const auto& m : s["moves"])
      if (m["player"] == p.name && !m.value("skipped", false)) mine = &m;
    if (mine) {
      row.insert(row.end(), {CsvNumber(*mine, "value"), (*mine)["status"].get<std::string>(),
                             std::to_string((*mine)["iterations"].get<int>()), CsvNumber(*mine, "seconds")});
    } else {
      row.insert(row.end(), {"", "", "", ""});
    }
  }
  for (const auto& [name, v] : game.Columns(state)) {
    header.push_back(name);
    row.push_back(CsvNumber(v));
  }
  if (csv_header_.empty()) csv_header_ = header;
  csv_rows_.push_back(row);
}

Json RunRecorder::Result(const RunOutcome& outcome, double wall_seconds,
                         const std::string& status) const {
  const std::string value_name = composition_.game->ValueName();
  Json r = Json::object();
  r["format"] = "gig-run";
  r["format_version"] = kRunFormatVersion;
  r["gig_version"] = GIG_VERSION;
  r["status"] = status;
  r["config"] = composition_.config;
  r["plugins"] = composition_.plugins;
  r["value_name"] = value_name;
  const GameLanguage language = composition_.game->Language();
  r["language"] = Json{{"value_symbol", language.value_symbol},
                       {"value_name", language.value_name},
                       {"follower_action", language.follower_action},
                       {"follower_outcome", language.follower_outcome},
                       {"part", language.part}};
  r["model"] = composition_.game->DescribeModel();
  r["notes"] = composition_.notes;
  Json summary = Json::object();
  // The last step recorded (equal to outcome.steps, and still right for a run
  // that was aborted before its dynamics returned).
  summary["steps"] = steps_.empty() ? 0 : steps_.back()["step"].get<int>();
  summary["converged"] = outcome.converged;
  summary["solver_failures"] = solver_failures_;
  if (!steps_.empty()) {
    const Json& last = steps_.back();
    summary[value_name] = last[value_name];
    if (last.contains("follower_value")) {
      summary["follower_value"] = last["follower_value"];
      summary["follower_action"] = last["follower_action"];
    }
  }
  double solve_seconds = 0.0;
  int solves = 0;
  for (const auto& s : steps_)
    for (const auto& m : s["moves"])
      if (m.contains("seconds")) {
        solve_seconds += m["seconds"].get<double>();
        ++solves;
      }
  summary["solves"] = solves;
  // How the step safeguard decided, over the moves it guarded.
  Json guard{{"guarded", 0}, {"accepted", 0}, {"shrunk", 0}, {"rejected", 0}, {"halvings", 0}};
  for (const auto& s : steps_)
    for (const auto& m : s["moves"])
      if (m.contains("safeguard")) {
        guard["guarded"] = guard["guarded"].get<int>() + 1;
        const std::string outcome = m["safeguard"]["outcome"];
        guard[outcome] = guard[outcome].get<int>() + 1;
        guard["halvings"] = guard["halvings"].get<int>() + m["safeguard"]["halvings"].get<int>();
      }
  if (guard["guarded"].get<int>() > 0) summary["safeguard"] = guard;
  summary["solve_seconds"] = solve_seconds;
  summary["wall_seconds"] = wall_seconds;
  r["summary"] = summary;
  if (!composition_.events.empty()) {
    Json events = Json::array();
    for (const auto& e : composition_.events) {
      Json j = Json::object();
      j["name"] = e.name;
      j["plugin"] = e.plugin;
      j["start"] = e.window.start;
      j["end"] = e.window.end < 0 ? Json(nullptr) : Json(e.window.end);
      const Json targets = e.event->Targets();
      for (auto it = targets.begin(); it != targets.end(); ++it) j[it.key()] = it.value();
      j["resilience"] = ResilienceOf(steps_, value_name, e.window);
      // The same figures for the value once the assessed follower has acted.
      if (composition_.assessor)
        j["resilience_follower"] = ResilienceOf(steps_, "follower_value", e.window);
      events.push_back(j);
    }
    r["events"] = events;
  }
  r["steps"] = steps_;
  return r;
}

std::string RunRecorder::Table() const {
  std::ostringstream csv;
  for (std::size_t i = 0; i < csv_header_.size(); ++i)
    csv << (i ? "," : "") << CsvField(csv_header_[i]);
  csv << "\n";
  for (const auto& row : csv_rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) csv << (i ? "," : "") << CsvField(row[i]);
    csv << "\n";
  }
  return csv.str();
}

void RunRecorder::Write(const OutputFolder& folder, const Json& result) const {
  folder.Publish(result, Table());
}

}  // namespace gig
