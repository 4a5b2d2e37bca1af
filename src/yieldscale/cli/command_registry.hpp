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
};

inline std::map<std::string, Command>& command_registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

struct RegisterCommand {
  RegisterCommand(const std::string& name, std::string summary,
                  std::function<int(const std::vector<std::string>&)> run) {
    command_registry()[name] = Command{std::move(summary), std::move(run)};
  }
};

}  // namespace ys::cli
