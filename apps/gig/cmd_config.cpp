// `gig config [FILE] [--set key=value]... [--unset key]...`: the config as a
// run would use it, every default filled in, without running anything.
#include <boost/program_options.hpp>
#include <iostream>

#include "command_failure.h"
#include "commands.h"
#include "config_argument.h"
#include "gig/config.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/registry.h"

namespace po = boost::program_options;

namespace gig::app {

int ConfigCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig config [FILE] [options]\n\nChecks the config in FILE (without FILE, the paper's case 1, "
      "embedded) as gig run would,\nand prints it with every default filled in (YAML). Runs "
      "nothing.\n\nOptions");
  std::vector<std::string> overrides, unsets;
  opts.add_options()("help,h", "show this help")(
      "set", po::value<std::vector<std::string>>(&overrides)->composing(),
      "override a config value: --set game.players[0].max_move=0.1 (repeatable)")(
      "unset", po::value<std::vector<std::string>>(&unsets)->composing(),
      "remove a key or list item first, so its default applies: --unset solver (repeatable)")(
      "config", po::value<std::string>(), "the config file (also the first positional argument)");
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig config: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  try {
    Registry registry;
    registry.Discover();
    Document doc = LoadConfigArgument(vm, unsets, overrides);
    const Composition composition = Compose(registry, doc);
    std::cout << "# the config as run: " << (doc.source.file.empty() ? "<embedded case1>" : doc.source.file)
              << ", every default filled in\n"
              << EmitYaml(FromJson(composition.config));
    for (const auto& note : composition.notes) std::cerr << "gig config: note: " << note << "\n";
    return kExitOk;
  } catch (...) {
    return ExitForCurrentException("gig config");
  }
}

}  // namespace gig::app
