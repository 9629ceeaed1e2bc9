// `gig plugins [NAME]`: what the registry finds, generated from the plugins'
// own manifests.
#include <boost/program_options.hpp>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "config_snippet.h"
#include "gig/config.h"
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

std::string TypeText(const ParamSpec& p) {
  std::string t = ToString(p.type);
  if (p.type == ParamType::kEnum) {
    t += " {";
    for (std::size_t i = 0; i < p.choices.size(); ++i) t += (i ? "|" : "") + p.choices[i];
    t += "}";
  }
  if (p.min || p.max) {
    t += " in " + std::string(p.min ? (p.min_exclusive ? "(" : "[") : "(") +
         (p.min ? std::to_string(*p.min) : "-inf") + ", " + (p.max ? std::to_string(*p.max) : "inf") +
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

int PluginsCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig plugins [NAME]\n\nLists every plugin found (kind, version, summary), or the "
      "parameters of plugin NAME and an example config section for it.\n\nOptions");
  opts.add_options()("help,h", "show this help")("name", po::value<std::string>(), "a plugin name");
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
  Registry registry;
  registry.Discover();
  for (const auto& problem : registry.problems()) std::cerr << "gig plugins: warning: " << problem << "\n";
  if (!vm.count("name")) {
    std::size_t width = 0;  // the longest name, plus two spaces
    for (const auto& info : registry.List()) width = std::max(width, info.name.size() + 2);
    for (const auto& info : registry.List())
      std::cout << std::left << std::setw(static_cast<int>(width)) << info.name << std::setw(10)
                << info.kind << std::setw(8) << info.version << info.summary << "\n";
    return kExitOk;
  }
  const std::string name = vm["name"].as<std::string>();
  const PluginInfo* info = registry.Find(name);
  if (!info) {
    std::string known;
    for (const auto& i : registry.List()) known += (known.empty() ? "" : ", ") + i.name;
    std::cerr << "gig plugins: no plugin named '" << name << "'; available: " << known << "\n";
    return kExitBadInput;
  }
  std::cout << info->name << " (" << info->kind << ", version " << info->version << ")\n"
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

}  // namespace gig::app
