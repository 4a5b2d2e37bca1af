// The yieldscale executable: dispatches to the registered subcommands (cli/*_command.cpp).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace {
void usage() {
  std::cout << ys::protocol::version_string() << "\nusage: yieldscale <command> [args]\n";
  for (const auto& [name, cmd] : ys::cli::command_registry())
    std::cout << "  " << name << " " << cmd.summary << "\n";
  std::cout << "  keys      the configuration reference\n  version   print the version\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage();
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "keys") {
      std::cout << ys::io::describe_keys();
      return 0;
    }
    if (cmd == "version" || cmd == "--version") {
      std::cout << ys::protocol::version_string() << "\n";
      return 0;
    }
    const auto& reg = ys::cli::command_registry();
    const auto it = reg.find(cmd);
    if (it == reg.end()) {
      std::vector<std::string> names{"keys", "version"};
      for (const auto& [n, c] : reg) names.push_back(n);
      std::cerr << "error: unknown command '" << cmd << "' (did you mean '"
                << ys::io::closest(cmd, names) << "'?)\n";
      return 2;
    }
    return it->second.run(args);
  } catch (const ys::io::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
