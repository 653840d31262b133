#pragma once
// Running the built mocapkf binary from a test: exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace mocapkf::testing {

struct CliResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out;
  std::string err;
};

// `s` single-quoted for the shell.
inline std::string shell_quoted(const std::string& s) {
  // append() throughout: GCC 12's -Wrestrict misfires on `" " + std::string` here (-O2).
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

// Runs `PREFIX MOCAPKF_BINARY ARGUMENTS` through the shell, `arguments` as written (quoted by
// the caller, redirections allowed), stdout through a pipe and stderr through a temporary file.
// `prefix`, as written too, is shell commands ("ulimit -n 64; ") or a wrapper ("timeout 120 ").
inline CliResult run_cli_line(const std::string& arguments, const std::string& prefix = "") {
  static std::atomic<int> counter{0};
  std::string name = "mocapkf_cli_";
  name.append(std::to_string(::getpid())).append("_").append(std::to_string(counter++)).append(".err");
  const std::filesystem::path err_file = std::filesystem::temp_directory_path() / name;
  std::string command = prefix;
  command.append(shell_quoted(MOCAPKF_BINARY));
  command.append(" ").append(arguments).append(" 2>").append(shell_quoted(err_file.string()));
  CliResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  r.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(err_file);
  return r;
}

// Runs `MOCAPKF_BINARY ARGS...`, every argument single-quoted.
inline CliResult run_cli(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line.append(line.empty() ? "" : " ").append(shell_quoted(a));
  return run_cli_line(line);
}

}  // namespace mocapkf::testing
