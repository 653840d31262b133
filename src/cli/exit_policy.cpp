#include "cli/exit_policy.hpp"

#include <exception>
#include <iostream>
#include <string>

#include "db/sqlite.hpp"

namespace mocapkf::cli {

void set_command(CLI::App* cmd, int& exit_code, OnError on_error, std::function<int()> run) {
  const std::string name = cmd->get_name();
  cmd->callback([name, &exit_code, on_error, run = std::move(run)] {
    try {
      exit_code = run();
    } catch (const CLI::Error&) {
      throw;
    } catch (const db::DbError& e) {
      std::cerr << "mocapkf " << name << ": " << e.what() << '\n';
      exit_code = kExitFatal;
    } catch (const std::exception& e) {
      std::cerr << "mocapkf " << name << ": " << e.what() << '\n';
      exit_code = static_cast<int>(on_error);
    }
  });
}

}  // namespace mocapkf::cli
