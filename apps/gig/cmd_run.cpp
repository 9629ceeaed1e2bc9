// `gig run [FILE] [-o DIR] [--set key=value]... [--quiet]`
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "commands.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/registry.h"
#include "gig/runner.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

// The game's value (λ₂ for the MAS game, the price for a market): the recorder
// writes every step as {step, <value name>: ..., ...}.
std::string ValueName(const Json& step) {
  for (auto it = step.begin(); it != step.end(); ++it)
    if (it.key() != "step") return it.key();
  return "value";
}

void PrintSummary(const Json& result, const std::string& dir) {
  const Json& s = result["summary"];
  const std::string value =
      result["steps"].empty() ? "lambda2" : ValueName(result["steps"].front());
  auto num = [&](const std::string& key) {
    return s.contains(key) && s[key].is_number() ? std::to_string(s[key].get<double>()) : "-";
  };
  std::cout << "steps: " << s["steps"].get<int>()
            << (s["converged"].get<bool>() ? " (converged)" : " (step limit)") << "\n"
            << "final " << value << ": " << num(value) << "\n"
            << "final " << value << " under the worst anticipated attack: "
            << num(value + "_attacked");
  if (s.contains("worst_attack")) std::cout << "  cut " << s["worst_attack"].dump();
  std::cout << "\n"
            << "solves: " << s["solves"].get<int>() << " in " << num("solve_seconds") << " s"
            << ", solver failures: " << s["solver_failures"].get<int>() << "\n"
            << "time: " << num("wall_seconds") << " s\n";
  if (!dir.empty()) std::cout << "results: " << dir << "/run.json, " << dir << "/steps.csv\n";
}

}  // namespace

int RunCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig run [FILE] [options]\n\nRuns the composed game in FILE (YAML); without FILE, the "
      "paper's case 1 (embedded).\nWrites DIR/run.json and DIR/steps.csv.\n\nOptions");
  std::string output;
  std::vector<std::string> overrides;
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(&output)->default_value("out"),
      "folder for run.json and steps.csv")(
      "set", po::value<std::vector<std::string>>(&overrides)->composing(),
      "override a config value: --set game.players[0].max_move=0.1 (repeatable)")(
      "quiet,q", "print nothing but errors and the final summary")(
      "config", po::value<std::string>(), "the config file (also the first positional argument)");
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
  const bool quiet = vm.count("quiet") > 0;
  const bool tty = isatty(STDOUT_FILENO) && !quiet;

  try {
    Document doc = vm.count("config") ? LoadDocumentFile(vm["config"].as<std::string>())
                                      : LoadDocumentString(kEmbeddedCase1, "<embedded case1>");
    for (const auto& o : overrides) ApplyOverride(doc, o);
    Registry registry;
    registry.Discover();
    RunOptions options;
    options.output_dir = output;
    options.on_step = [tty](const Json& step) {
      for (const auto& m : step["moves"]) {
        if (!m.contains("status")) continue;
        const std::string status = m["status"];
        if (status == "optimal" || status == "reduced-accuracy") continue;
        std::fprintf(stderr, "%sgig run: warning: step %d: %s's solve failed (%s, code %d: %s); it stays\n",
                     tty ? "\n" : "", step["step"].get<int>(), m["player"].get<std::string>().c_str(),
                     status.c_str(), m["solver_code"].get<int>(),
                     m["solver_message"].get<std::string>().c_str());
      }
      if (!tty) return;
      const std::string value = ValueName(step);
      std::printf("\rstep %d  %s %.4f  attacked %.4f   ", step["step"].get<int>(), value.c_str(),
                  step[value].get<double>(),
                  step.contains(value + "_attacked") ? step[value + "_attacked"].get<double>() : 0.0);
      std::fflush(stdout);
    };
    RunReport report = RunDocument(registry, doc, options);
    if (tty) std::printf("\r%60s\r", "");
    PrintSummary(report.result, output);
    if (report.outcome.solver_failures > 0) {
      std::cerr << "gig run: warning: " << report.outcome.solver_failures
                << " updates had solver failures (those players stayed); see run.json\n";
      return kExitSolverFailures;
    }
    return kExitOk;
  } catch (const ConfigError& e) {
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
    std::cerr << "gig run: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gig run: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
