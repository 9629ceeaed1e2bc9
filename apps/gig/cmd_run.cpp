// `gig run [FILE] [-o DIR] [--set key=value]... [--quiet] [--log-level L]`
// `gig run --resume DIR [--set game.schedule.max_steps=N]`
#include <boost/program_options.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <unistd.h>

#include "certificate_table.h"
#include "commands.h"
#include "memory_option.h"
#include "config_argument.h"
#include "gig/engine.h"
#include "progress.h"
#include "stop_signals.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/registry.h"
#include "gig/output_folder.h"
#include "gig/resume.h"
#include "gig/runner.h"
#include "gig/stopping.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

// One line per realised event: what it hit and its resilience figures.
void PrintEvents(const Json& events, const std::string& value, const std::string& outcome) {
  auto num = [](const Json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? std::to_string(j[key].get<double>()) : "-";
  };
  for (const auto& e : events) {
    std::cout << "event " << e["name"].get<std::string>() << " (" << e["plugin"].get<std::string>()
              << ", steps " << e["start"].get<int>() << "–"
              << (e["end"].is_null() ? std::string("end") : std::to_string(e["end"].get<int>()));
    for (const char* key : {"robots", "links"})
      if (e.contains(key) && !e[key].empty()) std::cout << ", " << key << " " << e[key].dump();
    std::cout << ")\n";
    for (const char* key : {"resilience", "resilience_follower"}) {
      if (!e.contains(key) || !e[key].is_object()) continue;
      const Json& r = e[key];
      std::cout << "  " << (std::string(key) == "resilience" ? value : outcome)
                << ": before " << num(r, "value_before") << ", min " << num(r, "value_min")
                << ", back within 5 % after "
                << (r["steps_to_recover"].is_null() ? std::string("never")
                                                    : std::to_string(r["steps_to_recover"].get<int>()) +
                                                          " steps")
                << ", deficit " << num(r, "deficit") << "\n";
    }
  }
}

// What the summary says about the moves, from one pass over the steps:
// whether anybody moved, and per player its solves and degenerate ones.
struct MovesSeen {
  bool moved = false;
  struct Player {
    int solves = 0, degenerate = 0;
    std::string reason;  // details.degenerate of its last degenerate solve
  };
  std::map<std::string, Player> players;
};

// The array at `key` of `object`, by reference (Json::value would copy it,
// and the steps hold every move's details); an empty one if there is none.
const Json& ArrayAt(const Json& object, const char* key) {
  static const Json kNone = Json::array();
  const auto found = object.find(key);
  return found != object.end() && found->is_array() ? *found : kNone;
}

MovesSeen SeeMoves(const Json& result) {
  MovesSeen seen;
  for (const Json& step : ArrayAt(result, "steps"))
    for (const Json& m : ArrayAt(step, "moves")) {
      if (!m.is_object()) continue;
      seen.moved = seen.moved || (m.contains("move_size") && m["move_size"].is_number() &&
                                  m["move_size"].get<double>() > 0);
      if (m.value("skipped", false) || !m.contains("status")) continue;
      MovesSeen::Player& player = seen.players[m.value("player", "")];
      ++player.solves;
      const auto details = m.find("details");
      if (details == m.end() || !details->is_object()) continue;
      const auto degenerate = details->find("degenerate");
      if (degenerate != details->end() && degenerate->is_string()) {
        ++player.degenerate;
        player.reason = degenerate->get<std::string>();
      }
    }
  return seen;
}

// A player whose every solve says its value was degenerate (details.
// degenerate: e.g. the anticipated attacker disconnects the network whatever
// it does) made moves that mean nothing: say so, with the player's reason.
void PrintDegenerate(const MovesSeen& seen) {
  for (const auto& [name, player] : seen.players)
    if (player.solves > 0 && player.degenerate == player.solves)
      std::cerr << "gig run: warning: player '" << name << "': at every one of its "
                << player.solves << " solves " << player.reason
                << "; its moves are the solver's arbitrary choice among equally bad ones\n";
}

// `follower_words`: the assessed follower's own (RunReport), said instead
// of the game's general words ("under the worst anticipated attack").
void PrintSummary(const Json& result, const std::string& dir, const std::string& follower_words) {
  const Json& s = result["summary"];
  const std::string value = result.value("value_name", "value");
  const Json language = result.value("language", Json::object());
  const std::string outcome =
      !follower_words.empty()
          ? value + " " + follower_words
          : language.value("follower_outcome", value + " after the follower's response");
  const std::string action = language.value("follower_action", "action");
  auto num = [&](const std::string& key) {
    return s.contains(key) && s[key].is_number() ? std::to_string(s[key].get<double>()) : "-";
  };
  const std::string status = result.value("status", "");
  // A run in which nobody ever moved "converges" at once; say what happened
  // instead (a player that cannot move says why in its note above).
  const MovesSeen seen = SeeMoves(result);
  const bool moved = seen.moved;
  std::cout << "steps: " << s["steps"].get<int>()
            << (status == "interrupted" ? " (interrupted)"
                : !s["converged"].get<bool>() ? " (step limit)"
                : moved                       ? " (converged)"
                                              : " (no player moved from the start: not a sign of "
                                                "an equilibrium; see the notes above)")
            << "\n"
            << "final " << value << ": " << num(value) << "\n";
  // Only when a follower was assessed (a player anticipates one, or `assess`).
  if (s.contains("follower_value")) {
    std::cout << "final " << outcome << ": " << num("follower_value");
    // A follower of its own words may have no action of its value (an
    // expectation over failure patterns): nothing to show then.
    const bool no_action = !follower_words.empty() && s.contains("follower_action") &&
                           s["follower_action"].empty();
    if (s.contains("follower_action") && !no_action)
      std::cout << "  " << action << " " << s["follower_action"].dump();
    std::cout << "\n";
  }
  std::cout << "solves: " << s["solves"].get<int>() << " in " << num("solve_seconds") << " s"
            << ", solver failures: " << s["solver_failures"].get<int>() << "\n"
            << "time: " << num("wall_seconds") << " s\n";
  if (result.contains("events")) PrintEvents(result["events"], value, outcome);
  if (s.contains("safeguard")) {
    const Json& g = s["safeguard"];
    std::cout << "safeguard: " << g["guarded"].get<int>() << " moves checked, "
              << g["shrunk"].get<int>() << " shrunk, " << g["rejected"].get<int>()
              << " refused (the player stayed)\n";
  }
  PrintDegenerate(seen);
  if (!dir.empty()) std::cout << "results: " << dir << "/run.json, " << dir << "/steps.csv\n";
}

}  // namespace

int RunCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig run [FILE] [options]\n\nRuns the composed game in FILE (YAML); without FILE, the "
      "paper's case 1 (embedded).\nWrites DIR/run.json and DIR/steps.csv. On SIGINT or SIGTERM it "
      "stops after the solve under way\nand writes the steps so far (status interrupted); a second "
      "signal stops it at once.\n\nOptions");
  std::string output;
  std::string resume;
  std::vector<std::string> overrides;
  std::vector<std::string> unsets;
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(&output)->default_value("out"),
      "folder for run.json and steps.csv (locked while the run writes there)")(
      "resume", po::value<std::string>(&resume),
      "continue the interrupted or step-limited run in DIR (its config as run; only "
      "--set game.schedule.max_steps=N may be given, to raise the limit)")(
      "set", po::value<std::vector<std::string>>(&overrides)->composing(),
      "override a config value: --set game.players[0].max_move=0.1 (repeatable)")(
      "unset", po::value<std::vector<std::string>>(&unsets)->composing(),
      "remove a key or list item before the --set overrides, so its default applies: --unset "
      "assess, --unset game.players[1] (repeatable)")(
      "quiet,q", "no progress display; print nothing but errors and the final summary")(
      "log-level", po::value<std::string>(),
      "messages on stderr: error, warning (solver failures; the default), info (every update), debug "
      "(every step)")(
      "config", po::value<std::string>(), "the config file (also the first positional argument)");
  AddMaxMemoryOption(opts);
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig run: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (!ApplyMaxMemoryOption(vm, "gig run")) return kExitBadInput;
  const bool quiet = vm.count("quiet") > 0;
  // The progress line only on a terminal: piped or redirected output gets the summary alone.
  const bool tty = isatty(STDOUT_FILENO) && !quiet;
  LogLevel level = quiet ? LogLevel::kError : LogLevel::kWarning;
  if (vm.count("log-level") && !ParseLogLevel(vm["log-level"].as<std::string>(), level)) {
    std::cerr << "gig run: --log-level: expected error, warning, info or debug, got '"
              << vm["log-level"].as<std::string>() << "'\n";
    return kExitBadInput;
  }

  const bool resuming = vm.count("resume") > 0;
  if (resuming) {
    if (!unsets.empty()) {
      std::cerr << "gig run: --resume keeps the run's config as run; --unset cannot be given\n";
      return kExitBadInput;
    }
    if (vm.count("config")) {
      std::cerr << "gig run: --resume continues the run recorded in DIR with its own config; give "
                   "no FILE\n";
      return kExitBadInput;
    }
    if (!vm["output"].defaulted() && output != resume) {
      std::cerr << "gig run: --resume writes into the run's own folder " << resume << "; give no -o\n";
      return kExitBadInput;
    }
    output = resume;
  }
  if (output.empty()) {
    std::cerr << "gig run: error: -o: expected a folder name, got an empty one\n";
    return kExitBadInput;
  }

  Progress progress(tty, 0, level);
  try {
    // Reads the plugin indexes only: Compose loads the libraries of the
    // plugins the config names (every slot, nested ones included) and no other.
    Registry registry;
    registry.Discover();
    if (level >= LogLevel::kWarning)
      for (const auto& problem : registry.problems())
        std::cerr << "gig run: warning: " << problem << "\n";
    RunOptions options;
    options.output_dir = output;
    options.on_step = [&progress](const Json& step) { progress.OnStep(step); };
    options.on_step_limit = [&progress](int limit) { progress.set_max_steps(limit); };
    options.on_language = [&progress](const GameLanguage& l) {
      progress.set_value_symbol(l.value_symbol);
    };
    options.stop = &StopRequest();
    CatchStopSignals();
    RunReport report;
    if (resuming) {
      report = ResumeRun(registry, overrides, options);
    } else {
      Document doc = LoadConfigArgument(vm, unsets, overrides);
      report = RunDocument(registry, doc, options);
    }
    progress.Finish();
    if (level >= LogLevel::kInfo)
      for (const auto& library : registry.LoadedLibraries())
        std::cerr << "gig run: loaded plugin library " << library << "\n";
    PrintSummary(report.result, output, report.follower_words);
    if (report.result.contains("certificate")) PrintCertificate(report.result["certificate"], std::cout);
    if (report.stopped_by != 0) {
      std::cerr << "gig run: stopped by " << SignalName(report.stopped_by) << "; the steps so far are in "
                << output << "/run.json (status interrupted); continue with gig run --resume "
                << output << "\n";
      return 128 + report.stopped_by;
    }
    if (report.outcome.solver_failures > 0) {
      std::cerr << "gig run: warning: " << report.outcome.solver_failures
                << " updates had solver failures (those players stayed); see run.json\n";
      return kExitSolverFailures;
    }
    return kExitOk;
  } catch (const ConfigError& e) {
    progress.Finish();
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    progress.Finish();
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ResumeError& e) {
    progress.Finish();
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
    progress.Finish();
    std::cerr << "gig run: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    progress.Finish();
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
