// The yieldscale executable: dispatches to one file per subcommand.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "yieldscale/cli/commands.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace {
void usage() {
  std::cout << ys::protocol::version_string() << "\n"
            << "usage: yieldscale <command> [args]\n"
               "  trial [config.toml] [--key value ...]   one trial, JSON result on stdout\n"
               "  keys                                    the configuration reference\n"
               "  version                                 print the version\n";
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
    if (cmd == "trial") return ys::cli::trial_command(args);
    if (cmd == "keys") {
      std::cout << ys::io::describe_keys();
      return 0;
    }
    if (cmd == "version" || cmd == "--version") {
      std::cout << ys::protocol::version_string() << "\n";
      return 0;
    }
    std::cerr << "error: unknown command '" << cmd << "' (commands: trial, keys, version)\n";
    return 2;
  } catch (const ys::io::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
