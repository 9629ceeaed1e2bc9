// `gig generate [NAME [--PARAM VALUE]... [--params FILE] [--seed S] [-o FILE]]`:
// a config made by a generator plugin from its parameters and a seed,
// written as YAML that starts with how it was made. Without NAME it lists
// the generators; `NAME --help` describes one.
#include <charconv>
#include <iostream>
#include <map>
#include <vector>

#include "commands.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/generator.h"
#include "gig/output_folder.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "shell_word.h"
#include "yaml_text.h"

namespace gig::app {

namespace {

const char* kUsage =
    "gig generate [NAME [--PARAM VALUE]... [--params FILE] [--seed S] [-o FILE]]\n\n"
    "Writes the config that generator NAME makes from its parameters and the seed (YAML; to\n"
    "stdout without -o). Each --PARAM VALUE sets one of the generator's parameters, VALUE read\n"
    "as YAML (a list may be given as 20,20,20 or [20, 20, 20]); --params FILE reads them from a\n"
    "YAML map first. The same parameters and seed give the same file, byte for byte.\n"
    "Without NAME: the generators found. `gig generate NAME --help`: NAME's parameters.\n\n"
    "Options:\n"
    "  --seed S        the seed, an integer 0 … 18446744073709551615 (default 1)\n"
    "  -o, --output F  write the config to F (atomically) instead of stdout\n"
    "  --params FILE   a YAML map of parameters; --PARAM VALUE overrides its keys\n"
    "  -h, --help      show this help\n";

struct Arguments {
  std::string name;
  std::map<std::string, std::string> params;  // key -> value text, as given
  std::vector<std::string> order;             // keys in the order given
  std::string params_file;
  std::string output;
  std::uint64_t seed = 1;
  bool help = false;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool IsParamKey(const std::string& key) {
  if (key.empty()) return false;
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

std::uint64_t ParseSeed(const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw UsageError("--seed: expected an integer 0 … 18446744073709551615, got '" + text + "'");
  return seed;
}

Arguments Parse(const std::vector<std::string>& args) {
  Arguments a;
  std::size_t i = 0;
  auto value_of = [&](const std::string& option) {
    if (i + 1 >= args.size()) throw UsageError(option + ": expected a value after it");
    return args[++i];
  };
  bool seed_given = false;
  for (; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      a.help = true;
    } else if (arg == "-o" || arg == "--output") {
      a.output = value_of(arg);
      if (a.output.empty()) throw UsageError("-o: expected a file name, got an empty one");
    } else if (arg == "--seed" || arg.rfind("--seed=", 0) == 0) {
      if (seed_given) throw UsageError("--seed is given twice");
      seed_given = true;
      a.seed = ParseSeed(arg == "--seed" ? value_of(arg) : arg.substr(7));
    } else if (arg == "--params") {
      a.params_file = value_of(arg);
    } else if (arg.rfind("--", 0) == 0) {
      std::string key = arg.substr(2), value;
      if (const auto eq = key.find('='); eq != std::string::npos) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
      } else {
        value = value_of(arg);
      }
      if (!IsParamKey(key))
        throw UsageError("'" + arg + "': expected --PARAM VALUE with PARAM a parameter's name");
      if (a.params.count(key)) throw UsageError("--" + key + " is given twice");
      a.params[key] = value;
      a.order.push_back(key);
    } else if (!arg.empty() && arg[0] != '-' && a.name.empty()) {
      a.name = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'");
    }
  }
  return a;
}

void ListGenerators(const Registry& registry) {
  const std::vector<PluginInfo> generators = registry.List(kind::kGenerator);
  if (generators.empty()) std::cout << "no generator plugins found\n";
  std::size_t width = 0;
  for (const auto& info : generators) width = std::max(width, info.name.size() + 2);
  for (const auto& info : generators)
    std::cout << info.name << std::string(width - info.name.size(), ' ') << info.version << "  "
              << info.summary << "\n";
}

// A list parameter given as 20,20,20 means [20,20,20].
std::string AsYaml(const ParamSpec* spec, const std::string& value) {
  const bool list = spec && (spec->type == ParamType::kNumberList || spec->type == ParamType::kList);
  if (list && (value.empty() || value.front() != '[')) return "[" + value + "]";
  return value;
}

std::string Header(const PluginInfo& info, const Json& params, std::uint64_t seed,
                   const std::vector<std::string>& notes) {
  // In the schema's order, so that the order given does not change the file.
  std::string command = "gig generate " + info.name + " --seed " + std::to_string(seed);
  if (info.schema)
    for (const ParamSpec& spec : info.schema->specs())
      if (params.contains(spec.key))
        command += " --" + spec.key + " " + ShellWord(ToYamlFlow(params[spec.key]));
  std::string out = "# Generated by gig " GIG_APP_VERSION " with generator " + info.name + " " +
                    info.version + ", seed " + std::to_string(seed) + ".\n" +
                    "# This command, with every parameter (defaults included), makes this file again:\n#   " +
                    command + "\n";
  // A note that starts "warning: " (the generator's kWarningPrefix) is a warning.
  for (const auto& note : notes) out += (note.rfind("warning: ", 0) == 0 ? "# " : "# note: ") + note + "\n";
  return out;
}

int Fail(const std::string& message) {
  std::cerr << "gig generate: error: " << message << "\n";
  return kExitBadInput;
}

// "--robots[1]: ..." for a value from the command line, FILE:LINE: ... from --params.
std::string Located(const ConfigError& e) {
  if (!e.file().empty() || e.line() > 0 || e.path().empty()) return e.what();
  return "--" + e.path() + ": " + e.message();
}

}  // namespace

int GenerateCommand(const std::vector<std::string>& args) {
  Arguments a;
  try {
    a = Parse(args);
  } catch (const UsageError& e) {
    std::cerr << "gig generate: " << e.what() << "\n\n" << kUsage;
    return kExitBadInput;
  }
  if (a.help && a.name.empty()) {
    std::cout << kUsage;
    return kExitOk;
  }
  try {
    if (!a.output.empty()) CheckOutputFile(a.output);  // before anything is generated
    Registry registry;
    registry.Discover();
    if (a.name.empty()) {
      if (!a.params.empty() || !a.output.empty() || !a.params_file.empty())
        return Fail("expected a generator NAME before its parameters (gig generate lists them)");
      ListGenerators(registry);
      return kExitOk;
    }
    const PluginInfo* info = registry.Find(a.name);
    if (!info || info->kind != kind::kGenerator) {
      std::string known;
      for (const auto& g : registry.List(kind::kGenerator)) known += (known.empty() ? "" : ", ") + g.name;
      return Fail("no generator named '" + a.name + "'" +
                  (info ? " ('" + a.name + "' is a " + info->kind + " plugin)" : "") +
                  "; generators: " + (known.empty() ? "none found" : known));
    }
    if (a.help) {
      std::cout << "gig generate " << a.name << " [--PARAM VALUE]... [--params FILE] [--seed S] [-o FILE]\n\n";
      return DescribePlugin(registry, a.name);
    }

    // The parameters as one section {plugin: NAME, ...}, validated against the schema.
    Document section = a.params_file.empty() ? Document(YAML::Node(YAML::NodeType::Map), SourceInfo{})
                                             : LoadDocumentFile(a.params_file);
    if (const YAML::Node named = section.root["plugin"];
        named && !(named.IsScalar() && named.Scalar() == a.name))
      throw ConfigError("plugin", "the parameters are for generator '" + a.name + "'; leave plugin out",
                        LineOf(named), section.source.file);
    for (const std::string& key : a.order) {
      try {
        ApplyOverride(section, key + "=" + AsYaml(info->schema ? info->schema->Find(key) : nullptr,
                                                  a.params.at(key)));
      } catch (const ConfigError& e) {  // a value that is not YAML, beyond the limits: at --key
        throw ConfigError(key, e.message());
      }
    }
    section.root["plugin"] = a.name;
    const SlotSection slot = ValidateSlot(registry, kind::kGenerator, section.root, "", section.source);
    const auto generator = CreateFromSlot<Generator>(registry, kind::kGenerator, slot, nullptr);

    std::vector<std::string> notes;
    const auto* noted = dynamic_cast<const GenerationNotes*>(generator.get());
    const Json document = noted ? noted->GenerateWithNotes(a.seed, notes) : generator->Generate(a.seed);
    Json params = ToJson(slot.normalized);
    params.erase("plugin");
    const std::string text = Header(*info, params, a.seed, notes) + ToYamlText(document);
    if (text.size() > kMaxConfigBytes)
      return Fail("the config would be " + std::to_string(text.size()) + " bytes, more than gig run reads (" +
                  std::to_string(kMaxConfigBytes) + "); generate a smaller instance");
    if (a.output.empty()) {
      std::cout << text;
    } else {
      WriteFileAtomically(a.output, text);
    }
    for (const auto& note : notes)
      std::cerr << (note.rfind("warning: ", 0) == 0 ? "gig generate: " : "gig generate: note: ") << note << "\n";
    return kExitOk;
  } catch (const ConfigError& e) {
    return Fail(Located(e));
  } catch (const PluginError& e) {
    std::cerr << "gig generate: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const Error& e) {
    // A file that cannot be written (-o) is bad input, as for gig run.
    return Fail(e.what());
  } catch (const std::exception& e) {
    std::cerr << "gig generate: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
