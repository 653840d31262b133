// Placeholder until the 'query' subcommand lands; it says so instead of pretending to work.
#include <iostream>

#include "cli/commands.hpp"

namespace mocapkf::cli {

void add_query_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("query", "(not available yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "mocapkf query: not available in this build yet\n";
    exit_code = kExitFatal;
  });
}

}  // namespace mocapkf::cli
