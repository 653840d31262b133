#pragma once
// The one mapping from what a command throws to the README's exit codes (ExitCode in
// commands.hpp). Commands return their code for what they decide themselves (a CLIP that matches
// nothing, files that failed to index) and throw for the rest; this is where a throw becomes a code.
#include <functional>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"

namespace mocapkf::cli {

// What an exception that is not an index failure means for a command. The commands that read the
// files they are given (info, extract, compare, plot, export) say an input failed; those that work
// on an index, a library folder or an output folder (index, merge, query, show, browse, synth)
// cannot proceed.
enum class OnError : int { InputFailed = kExitInputFailed, Fatal = kExitFatal };

// Makes `run` the callback of `cmd`, storing its exit code in `exit_code`. What `run` throws:
//   CLI::Error               rethrown: CLI11 prints it and main() exits with 2 (usage)
//   db::DbError              4: the index cannot be opened, read or written
//   any other std::exception `on_error`
// and the message is printed once on stderr as "mocapkf COMMAND: what".
void set_command(CLI::App* cmd, int& exit_code, OnError on_error, std::function<int()> run);

}  // namespace mocapkf::cli
