// mocapkf: key frames for motion-capture libraries. A thin shell over the core, batch and db
// libraries: parse the command line, run one subcommand, map its outcome to an exit code.
#include <exception>
#include <iostream>

#include "analysis/heap.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace mocapkf::cli;
  mocapkf::analysis::keep_clip_buffers_in_heap();
  CLI::App app{"mocapkf: extract, measure and index key frames of motion-capture clips (BVH, ASF/AMC)"};
  app.set_version_flag("--version", std::string("mocapkf ") + MOCAPKF_VERSION);
  app.require_subcommand(1, 1);
  app.footer(
      "Run 'mocapkf SUBCOMMAND --help' for a subcommand's options. Exit codes: 0 ok, 1 an input failed, "
      "2 usage, 3 index completed with failures, 4 fatal, 5 another index run holds the database, 130 interrupted. "
      "Each subcommand's --help lists the codes it returns.");

  int exit_code = kExitOk;
  add_info_command(app, exit_code);
  add_extract_command(app, exit_code);
  add_compare_command(app, exit_code);
  add_plot_command(app, exit_code);
  add_index_command(app, exit_code);
  add_query_command(app, exit_code);
  add_show_command(app, exit_code);
  add_export_command(app, exit_code);
  add_synth_command(app, exit_code);
  add_browse_command(app, exit_code);
  add_merge_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "mocapkf: " << e.what() << '\n';
    return kExitFatal;
  }
  return exit_code;
}
