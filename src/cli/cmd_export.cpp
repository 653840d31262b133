// Placeholder until the 'export' subcommand lands; it says so instead of pretending to work.
#include <iostream>

#include "cli/commands.hpp"

namespace mocapkf::cli {

void add_export_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("export", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "mocapkf export: not available in this build yet\n";
    exit_code = kExitFatal;
  });
}

}  // namespace mocapkf::cli
