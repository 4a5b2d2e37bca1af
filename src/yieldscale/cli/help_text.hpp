// The help of every subcommand, in one table: `yieldscale <command> --help`, `yieldscale help
// <command>` and the man page (`yieldscale help --man`, committed as docs/yieldscale.1) are all
// printed from it, so they cannot disagree.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ys::cli {

struct CommandHelp {
  std::string name;
  std::vector<std::string> synopsis;                         // lines after "yieldscale "
  std::string description;                                   // a paragraph
  std::vector<std::pair<std::string, std::string>> options;  // option, what it does
};

// Every command `yieldscale` accepts (the registered subcommands plus keys, version, help).
const std::vector<CommandHelp>& command_help();
// The entry of one command, or nullptr.
const CommandHelp* find_command_help(const std::string& name);
// What `yieldscale <name> --help` prints.
std::string usage_text(const CommandHelp& h);
// The man page (roff, section 1): every command, then the configuration keys.
std::string man_page();

}  // namespace ys::cli
