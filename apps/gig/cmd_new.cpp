// `gig new KIND NAME [DIR]`: a new plugin project from a template (built
// against the installed gig, with its conformance test and a config that
// runs it). See docs/plugin_guide.md, "Starting from a template".
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "command_failure.h"
#include "commands.h"
#include "gig/registry.h"
#include "project_template.h"
#include "project_writer.h"
#include "shell_word.h"

namespace gig::app {

namespace {

namespace fs = std::filesystem;

std::string Usage() {
  std::string kinds;
  for (const std::string& kind : TemplateKinds()) kinds += (kinds.empty() ? "" : "|") + kind;
  return "gig new " + kinds + " NAME [DIR]\n\n"
         "Writes a new plugin project into the folder DIR (default: ./NAME), which must not exist\n"
         "or be empty: gig new never overwrites a file. The project builds the plugin NAME against\n"
         "the installed gig (find_package(gig), gig_add_plugin), tests it with gig's conformance\n"
         "kits and has a config.yaml that runs it; its README says how. A game project has two\n"
         "plugins: the game NAME and its player NAME-player.\n\n"
         "NAME: lowercase letters, digits, '-' and '_', starting with a letter, at most " +
         std::to_string(kMaxProjectNameLength) +
         " characters,\nno C++ keyword; no plugin of that name may exist already.\n\n"
         "Options:\n"
         "  -h, --help  show this help\n";
}

int BadInput(const std::string& message) {
  std::cerr << "gig new: error: " << message << "\n";
  return kExitBadInput;
}

// The prefix of this gig when it is installed (its CMake package beside it).
std::string InstalledPrefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path prefix = exe.parent_path().parent_path();
  for (const char* libdir : {"lib", "lib64"})
    if (fs::exists(prefix / libdir / "cmake/gig/gigConfig.cmake", ec)) return prefix.string();
  return "";
}

void PrintNextSteps(const std::string& kind, const std::string& name, const std::string& folder,
                    std::size_t files) {
  const std::string dir = ShellWord(folder);
  const std::string prefix = InstalledPrefix();
  const std::string gig = prefix.empty() ? "gig" : ShellWord(prefix + "/bin/gig");
  std::cout << "gig new: wrote the " << kind << " project " << name << " in " << folder << " ("
            << files << " files)\n\nNext:\n"
            << "  cmake -S " << dir << " -B " << dir << "/build -DCMAKE_PREFIX_PATH="
            << (prefix.empty() ? "<the prefix gig is installed in>" : ShellWord(prefix)) << "\n"
            << "  cmake --build " << dir << "/build\n"
            << "  ctest --test-dir " << dir << "/build --output-on-failure\n"
            << "  GIG_PLUGIN_PATH=" << ShellWord(fs::absolute(folder).string()) << "/build/lib/gig/plugins "
            << gig << " run " << dir << "/config.yaml -o " << dir << "/out\n"
            << "Write your logic where the source says YOUR LOGIC.\n";
}

}  // namespace

int NewCommand(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  for (const std::string& arg : args) {
    if (arg == "-h" || arg == "--help") {
      std::cout << Usage();
      return kExitOk;
    }
    if (!arg.empty() && arg[0] == '-' && arg != "-") {
      std::cerr << "gig new: unknown option '" << arg << "'\n\n" << Usage();
      return kExitBadInput;
    }
    positional.push_back(arg);
  }
  if (positional.size() < 2 || positional.size() > 3) {
    std::cerr << "gig new: expected KIND NAME [DIR]\n\n" << Usage();
    return kExitBadInput;
  }
  const std::string& kind = positional[0];
  const std::string& name = positional[1];
  const std::vector<std::string> kinds = TemplateKinds();
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    std::string known;
    for (const std::string& k : kinds) known += (known.empty() ? "" : ", ") + k;
    return BadInput("no template of kind '" + kind + "'; kinds: " + known);
  }
  if (const std::string problem = ProjectNameProblem(name); !problem.empty())
    return BadInput("NAME '" + name + "': " + problem);
  const std::string folder = positional.size() == 3 ? positional[2] : name;
  try {
    // A name gig already knows would be ambiguous: refused before writing.
    Registry registry;
    registry.Discover();
    for (const std::string& plugin : PluginNames(kind, name))
      for (const PluginInfo& info : registry.List())
        if (info.name == plugin)
          return BadInput("a plugin named '" + plugin + "' exists already (" + info.library_path +
                      "): choose another NAME");
    const std::vector<ProjectFile> files = RenderProject(kind, name);
    WriteProjectFolder(folder, files);
    PrintNextSteps(kind, name, folder, files.size());
    return kExitOk;
  } catch (...) {
    return ExitForCurrentException("gig new");
  }
}

}  // namespace gig::app
