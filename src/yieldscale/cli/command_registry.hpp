// Subcommands register themselves here from their own file (cli/<name>_command.cpp), so adding a
// command never touches main.cpp. Exit codes: 0 success, 1 runtime failure, 2 bad input.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ys::cli {

struct Command {
  std::string summary;  // one line for `yieldscale --help`
  std::function<int(const std::vector<std::string>&)> run;
  // A command with subcommands (campaign run|status|...) lists them: main.cpp refuses any other
  // first word (exit 2) before it looks for --help.
  std::vector<std::string> subcommands;
};

inline std::map<std::string, Command>& command_registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

struct RegisterCommand {
  RegisterCommand(const std::string& name, std::string summary,
                  std::function<int(const std::vector<std::string>&)> run,
                  std::vector<std::string> subcommands = {}) {
    command_registry()[name] = Command{std::move(summary), std::move(run), std::move(subcommands)};
  }
};

}  // namespace ys::cli
