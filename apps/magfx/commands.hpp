// The magfx subcommands: each takes its own argv (argv[0] is the subcommand name)
// and returns the process exit code.
#pragma once

#include <span>
#include <string_view>

namespace magfx::app {

using command_fn = int (*)(int argc, char** argv);

struct command {
  std::string_view name;
  std::string_view summary;
  command_fn run;
};

// Every subcommand, defined in main.cpp next to the dispatcher.
std::span<const command> all_commands();

}  // namespace magfx::app
