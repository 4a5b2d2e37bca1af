// The yieldscale executable: dispatches to the registered subcommands (cli/*_command.cpp).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "yieldscale/cli/command_registry.hpp"
#include "yieldscale/cli/help_text.hpp"
#include "yieldscale/io/key_table.hpp"
#include "yieldscale/io/suggest.hpp"
#include "yieldscale/protocol/trial.hpp"

namespace {
void usage() {
  std::cout << ys::protocol::version_string() << "\nusage: yieldscale <command> [args]\n";
  for (const auto& [name, cmd] : ys::cli::command_registry())
    std::cout << "  " << name << " " << cmd.summary << "\n";
  std::cout << "  keys      the configuration reference\n  version   print the version\n"
               "  help [command]  this list, or one command's help (also: <command> --help)\n";
}

bool wants_help(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

// keys and version take no arguments.
void no_arguments(const std::string& cmd, const std::vector<std::string>& args) {
  if (!args.empty())
    throw ys::io::ConfigError("command line: '" + cmd + "' takes no arguments (got '" + args[0] +
                              "')");
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    usage();
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  try {
    if (cmd == "help") {
      if (args.empty()) {
        usage();
        return 0;
      }
      if (args[0] == "--help" || args[0] == "-h") {
        std::cout << ys::cli::usage_text(*ys::cli::find_command_help("help"));
        return 0;
      }
      if (args[0] == "--man" && args.size() == 1) {
        std::cout << ys::cli::man_page();
        return 0;
      }
      const ys::cli::CommandHelp* h = ys::cli::find_command_help(args[0]);
      if (!h || args.size() > 1) {
        std::vector<std::string> names;
        for (const auto& c : ys::cli::command_help()) names.push_back(c.name);
        throw ys::io::ConfigError(args.size() > 1
                                      ? "command line: 'help' takes one command name"
                                      : "help: unknown command '" + args[0] + "' (did you mean '" +
                                            ys::io::closest(args[0], names) + "'?)");
      }
      std::cout << ys::cli::usage_text(*h);
      return 0;
    }
    // An unknown subcommand is an error whatever follows it (`campaign nosuch --help` too).
    if (const auto c = ys::cli::command_registry().find(cmd);
        c != ys::cli::command_registry().end() && !c->second.subcommands.empty() && !args.empty() &&
        args[0].rfind('-', 0) != 0 && args[0] != "help") {
      const auto& subs = c->second.subcommands;
      if (std::find(subs.begin(), subs.end(), args[0]) == subs.end())
        throw ys::io::ConfigError("unknown " + cmd + " command '" + args[0] + "' (did you mean '" +
                                  ys::io::closest(args[0], subs) + "'?)");
    }
    if (wants_help(args)) {
      if (const ys::cli::CommandHelp* h = ys::cli::find_command_help(cmd)) {
        std::cout << ys::cli::usage_text(*h);
        if (cmd == "trial") std::cout << "\nkeys:\n" << ys::io::describe_keys();
        return 0;
      }
    }
    if (cmd == "keys") {
      no_arguments(cmd, args);
      std::cout << ys::io::describe_keys();
      return 0;
    }
    if (cmd == "version" || cmd == "--version") {
      no_arguments(cmd, args);
      std::cout << ys::protocol::version_string() << "\n";
      return 0;
    }
    const auto& reg = ys::cli::command_registry();
    const auto it = reg.find(cmd);
    if (it == reg.end()) {
      std::vector<std::string> names{"keys", "version", "help"};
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
