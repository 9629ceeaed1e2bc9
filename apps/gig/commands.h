// The subcommands of the gig program. Each returns the process exit status:
// 0 success, 2 bad input (config, arguments, output folder), 3 the run
// finished with solver failures, 1 any other error, 128 + n stopped by
// signal n (SIGINT 130, SIGTERM 143; see docs/reliability.md); `gig sweep`
// also 4: some points failed (the others ran); `gig verify` also 5: a
// player gains more than the threshold (not an equilibrium).
#pragma once

#include <string>
#include <vector>

namespace gig {
class Registry;
}

namespace gig::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSolverFailures = 3;
inline constexpr int kExitSomePointsFailed = 4;
inline constexpr int kExitNotAnEquilibrium = 5;

extern const char* const kEmbeddedCase1;

int RunCommand(const std::vector<std::string>& args);
int SweepCommand(const std::vector<std::string>& args);
int PluginsCommand(const std::vector<std::string>& args);
int ConfigCommand(const std::vector<std::string>& args);
int PlotCommand(const std::vector<std::string>& args);
int ReportCommand(const std::vector<std::string>& args);
int DesignsCommand(const std::vector<std::string>& args);
int ExploreCommand(const std::vector<std::string>& args);
int VerifyCommand(const std::vector<std::string>& args);
int GenerateCommand(const std::vector<std::string>& args);
int NewCommand(const std::vector<std::string>& args);

// What `gig plugins NAME` prints: the plugin, its parameters and an example
// section. Exit status 2 when there is no plugin of that name.
int DescribePlugin(const Registry& registry, const std::string& name);

}  // namespace gig::app
