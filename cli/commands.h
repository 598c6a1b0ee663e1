// The subcommands of the `guidefleet` front door. Each Register* function adds its commands to
// the root app; a command's callback stores its exit status in `exit_code` (0 success, 1 the
// command ran and found a problem or failed, 2 bad usage). `argv` is main's: `serve` may restart
// itself with it (cli/allocator_restart.h).
#pragma once

#include <CLI/CLI.hpp>

namespace gf::cli {

void RegisterSceneCommands(CLI::App& root, int& exit_code);
void RegisterSimCommands(CLI::App& root, int& exit_code);
void RegisterPlanCommand(CLI::App& root, int& exit_code);
void RegisterBenchCommands(CLI::App& root, int& exit_code);
void RegisterFleetCommands(CLI::App& root, int& exit_code, char** argv);
void RegisterRobotCommands(CLI::App& root, int& exit_code);
void RegisterQueueCommands(CLI::App& root, int& exit_code);
void RegisterReportCommand(CLI::App& root, int& exit_code);
void RegisterCapacityCommand(CLI::App& root, int& exit_code);
void RegisterSecurityCommands(CLI::App& root, int& exit_code);

}  // namespace gf::cli
