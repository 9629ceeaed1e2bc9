// `gig plugins [NAME] [--check]`: what the registry finds. The listing comes
// from the plugin index files and loads no library; NAME loads the library
// of that plugin (and of the plugins its example config shows) to describe
// it from its manifest; --check loads every library (and the solver
// engines beside them) and reports each one that fails or disagrees with
// its index.
#include <boost/program_options.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "config_snippet.h"
#include "gig/config.h"
#include "gig/deferred_solver.h"
#include "gig/error.h"
#include "gig/registry.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

std::string DefaultText(const ParamSpec& p) {
  if (p.required) return "(required)";
  if (!p.default_value) return "-";
  std::string text = EmitYaml(*p.default_value);
  for (auto& ch : text)
    if (ch == '\n') ch = ' ';
  return text;
}

// A bound as a user would write it: 1 for an integer, 0.5 or 1e-06 for a
// number (the shortest text that reads back as the same double).
std::string BoundText(const ParamSpec& p, double bound) {
  if (p.type == ParamType::kInt && std::abs(bound) < 1e15 && bound == std::floor(bound))
    return std::to_string(static_cast<long long>(bound));
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, bound);
    if (std::strtod(buf, nullptr) == bound) break;
  }
  return buf;
}

std::string TypeText(const ParamSpec& p) {
  std::string t = ToString(p.type);
  if (p.type == ParamType::kEnum) {
    t += " {";
    for (std::size_t i = 0; i < p.choices.size(); ++i) t += (i ? "|" : "") + p.choices[i];
    t += "}";
  }
  if (p.min || p.max) {
    t += " in " + std::string(p.min ? (p.min_exclusive ? "(" : "[") : "(") +
         (p.min ? BoundText(p, *p.min) : "-inf") + ", " + (p.max ? BoundText(p, *p.max) : "inf") +
         (p.max ? "]" : ")");
  }
  return t;
}

void PrintSchema(const Schema& schema, const std::string& indent) {
  for (const auto& p : schema.specs()) {
    std::cout << indent << p.key << "  " << TypeText(p) << "  default: " << DefaultText(p) << "\n"
              << indent << "    " << p.doc << "\n";
    if (p.element && (p.type == ParamType::kObject || p.type == ParamType::kList))
      PrintSchema(*p.element, indent + "    ");
  }
}

}  // namespace

namespace {

// Loads every library found; one line per problem. Exit 0 when there is none.
int CheckAll(Registry& registry) {
  std::vector<std::string> problems = registry.problems();
  const std::vector<std::string> failures = registry.LoadAll();
  problems.insert(problems.end(), failures.begin(), failures.end());
  // The solver plugins' engines (their numeric libraries) are opened only at
  // a first solve; the check opens them now.
  const std::vector<std::string> engines = SolverEngineProblems(registry.LoadedLibraries());
  problems.insert(problems.end(), engines.begin(), engines.end());
  for (const auto& problem : problems) std::cerr << "gig plugins: " << problem << "\n";
  const std::size_t loaded = registry.LoadedLibraries().size();
  std::cout << loaded << " plugin " << (loaded == 1 ? "library" : "libraries") << " loaded and "
            << "matching their indexes, " << problems.size() << " "
            << (problems.size() == 1 ? "problem" : "problems") << "\n";
  return problems.empty() ? kExitOk : kExitError;
}

// "[conic, default] " for a solver of a family, "" otherwise.
std::string FamilyTag(const PluginInfo& info) {
  if (info.family.empty()) return "";
  return "[" + info.family + (info.family_default ? ", default" : "") + "] ";
}

void PrintListing(const Registry& registry) {
  std::size_t width = 0;  // the longest name, plus two spaces
  for (const auto& info : registry.List()) width = std::max(width, info.name.size() + 2);
  for (const auto& info : registry.List())
    std::cout << std::left << std::setw(static_cast<int>(width)) << info.name << std::setw(10)
              << info.kind << std::setw(8) << info.version << FamilyTag(info) << info.summary
              << "\n";
}

}  // namespace

int DescribePlugin(const Registry& registry, const std::string& name) {
  const PluginInfo* info = registry.Find(name);
  if (!info) {
    std::string known;
    for (const auto& i : registry.List()) known += (known.empty() ? "" : ", ") + i.name;
    std::cerr << "gig plugins: no plugin named '" << name << "'; available: " << known
              << "\n(plugins are found in the build tree, the install prefix and the folders of "
                 "GIG_PLUGIN_PATH, a colon-separated list; set it to the folder of an out-of-tree plugin)\n";
    return kExitBadInput;
  }
  std::cout << info->name << " (" << info->kind
            << (info->family.empty() ? "" : ", " + info->family + " family" +
                                                 (info->family_default ? ", its default" : ""))
            << ", version " << info->version << ")\n"
            << "  " << info->summary << "\n  library: " << info->library_path << "\n\nParameters:\n";
  if (info->schema && !info->schema->specs().empty())
    PrintSchema(*info->schema, "  ");
  else
    std::cout << "  (none)\n";
  std::cout << "\nExample (every key at its default, generated from the schema):\n\n";
  std::istringstream snippet(ConfigSnippet(registry, *info));
  for (std::string line; std::getline(snippet, line);) std::cout << "    " << line << "\n";
  return kExitOk;
}

int PluginsCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig plugins [NAME] [--check]\n\nLists every plugin found (kind, version, summary) from "
      "the plugin index files, loading no library; or loads the library of plugin NAME and shows "
      "its parameters and an example config section for it.\n\nOptions");
  opts.add_options()("help,h", "show this help")(
      "check", "load every plugin library found and report each that fails to load or disagrees "
               "with its index (exit 1 if any)")("name", po::value<std::string>(), "a plugin name");
  po::positional_options_description pos;
  pos.add("name", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig plugins: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (vm.count("check") && vm.count("name")) {
    std::cerr << "gig plugins: --check takes no plugin name\n";
    return kExitBadInput;
  }
  Registry registry;
  registry.Discover();
  if (vm.count("check")) return CheckAll(registry);
  for (const auto& problem : registry.problems()) std::cerr << "gig plugins: warning: " << problem << "\n";
  if (!vm.count("name")) {
    PrintListing(registry);
    return kExitOk;
  }
  try {
    return DescribePlugin(registry, vm["name"].as<std::string>());
  } catch (const PluginError& e) {
    std::cerr << "gig plugins: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace gig::app
