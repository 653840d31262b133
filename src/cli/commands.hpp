#pragma once
// The mocapkf subcommands, one source file each. Each adds itself to the app; its callback
// stores the process exit code in `exit_code`.
#include <CLI/CLI.hpp>

namespace mocapkf::cli {

// Exit codes, documented in the README.
enum ExitCode : int {
  kExitOk = 0,             // everything asked for was done
  kExitInputFailed = 1,    // some input file could not be read or analysed (named on stderr)
  kExitUsage = 2,          // bad command line
  kExitPartial = 3,        // index: completed, some files failed (recorded in the index)
  kExitFatal = 4,          // index/query: cannot proceed (DIR missing, database not writable, ...)
  kExitLocked = 5,         // index: another run holds the database (without --wait)
  kExitInterrupted = 130,  // index: stopped by SIGINT/SIGTERM; what was written is committed
};

void add_info_command(CLI::App& app, int& exit_code);
void add_extract_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_plot_command(CLI::App& app, int& exit_code);
void add_index_command(CLI::App& app, int& exit_code);
void add_query_command(CLI::App& app, int& exit_code);
void add_show_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_synth_command(CLI::App& app, int& exit_code);
void add_browse_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);

}  // namespace mocapkf::cli
