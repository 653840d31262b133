// Placeholder until the 'plot' subcommand lands; it says so instead of pretending to work.
#include <iostream>

#include "cli/commands.hpp"

namespace mocapkf::cli {

void add_plot_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plot", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "mocapkf plot: not available in this build yet\n";
    exit_code = kExitFatal;
  });
}

}  // namespace mocapkf::cli
