// guidefleet: the command-line front door. Parses the global options, hands over to a subcommand.
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cli/allocator_restart.h>
#include <cli/commands.h>
#include <cli/version.h>
#include <sim/mujoco_log.h>

int main(int argc, char** argv) {
  gf::cli::RestorePreloadAfterRestart();  // before anything could start a process
  CLI::App app{
      "guidefleet: one operator guiding a fleet of robots that reach through clutter.\n"
      "Every command takes --help."};
  app.set_version_flag("--version", std::string("guidefleet ") + gf::cli::kVersion);
  app.require_subcommand(1);
  app.fallthrough();
  std::string log_level = "info";
  const std::map<std::string, spdlog::level::level_enum> levels = {
      {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug},
      {"info", spdlog::level::info},   {"warn", spdlog::level::warn},
      {"error", spdlog::level::err},   {"off", spdlog::level::off}};
  app.add_option("--log-level", log_level, "Log verbosity on stderr")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->default_str("info");

  int exit_code = 0;
  gf::cli::RegisterSceneCommands(app, exit_code);
  gf::cli::RegisterSimCommands(app, exit_code);
  gf::cli::RegisterPlanCommand(app, exit_code);
  gf::cli::RegisterBenchCommands(app, exit_code);
  gf::cli::RegisterFleetCommands(app, exit_code, argv);
  gf::cli::RegisterRobotCommands(app, exit_code);
  gf::cli::RegisterQueueCommands(app, exit_code);
  gf::cli::RegisterReportCommand(app, exit_code);
  gf::cli::RegisterCapacityCommand(app, exit_code);
  gf::cli::RegisterSecurityCommands(app, exit_code);

  app.parse_complete_callback([&] {
    auto logger = spdlog::stderr_color_mt("guidefleet");
    logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    spdlog::set_default_logger(logger);
    spdlog::set_level(levels.at(log_level));
    gf::sim::InstallMujocoLogging();
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    // The main thread's top level: a command that throws stops with a reason, its databases
    // closed as the stack unwinds (an open transaction rolls back), never std::terminate.
    spdlog::critical("guidefleet stopped on an unexpected error: {}", e.what());
    return 1;
  } catch (...) {
    spdlog::critical("guidefleet stopped on an unexpected error");
    return 1;
  }
  return exit_code;
}
