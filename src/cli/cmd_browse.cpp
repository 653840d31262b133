// mocapkf browse --db F --out DIR: a static web site of the index (see docs/browse.md).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/index_tables.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "site/site.hpp"

namespace mocapkf::cli {

namespace {

struct BrowseOptions {
  std::string db = "mocapkf.sqlite";
  std::string out;
  std::optional<std::string> library;
  int threads = 0;
  double playback_fps = site::kDefaultPlaybackFps;
  std::optional<std::string> player_methods;  // "a,b", "all", "none"; unset: site::default_player
  std::string player_curves = "both";
  bool force = false;
  bool json = false;
};

// --player-methods as the site's PlayerOptions' methods: unset is the default player's one method
// (site::default_player), "all" every method, "none" the original only; any other name must be a
// method of the index. An error names the option, the method and the valid ones.
std::optional<std::vector<std::string>> player_methods(const BrowseOptions& o, const site::SiteModel& model,
                                                       std::string& error) {
  if (!o.player_methods) return site::default_player(model).methods;
  const std::vector<std::string> names = split_methods(*o.player_methods);
  std::string valid;
  for (const std::string& m : model.methods) valid += (valid.empty() ? "" : ", ") + m;
  valid = "the index's methods are " + (valid.empty() ? std::string("none") : valid) + "; or all, or none";
  if (names.size() == 1 && names[0] == "none") return std::vector<std::string>{};
  if (names.size() == 1 && names[0] == "all") return std::nullopt;
  if (names.empty()) error = "--player-methods: no method given (" + valid + ")";
  for (const std::string& m : names)
    if (error.empty() && std::find(model.methods.begin(), model.methods.end(), m) == model.methods.end())
      error = "--player-methods: " +
              (m == "none" || m == "all" ? m + " cannot be combined with methods"
                                         : "'" + m + "' is not a method of this index") +
              " (" + valid + ")";
  return names;
}

int run_browse(const BrowseOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  db::IndexReader reader(o.db);
  site::ModelOptions model_options;
  if (o.library) {
    if (!std::filesystem::is_directory(*o.library)) {
      std::cerr << "mocapkf browse: " << *o.library << ": no such folder\n";
      return kExitUsage;
    }
    model_options.library = std::filesystem::absolute(*o.library);
  }
  const site::SiteModel model = site::build_model(reader, o.db, model_options);
  site::WriteOptions write_options;
  std::string player_error;
  write_options.player.methods = player_methods(o, model, player_error);
  if (!player_error.empty()) {
    std::cerr << "mocapkf browse: " << printable(player_error) << '\n';
    return kExitUsage;
  }
  write_options.player.other_curves = o.player_curves == "both";
  write_options.threads = o.threads;
  write_options.playback_fps = o.playback_fps;
  write_options.force = o.force;
  site::WriteReport r;
  try {
    r = site::write_site(model, reader, o.out, write_options);
  } catch (const site::FolderRefused& e) {
    std::cerr << "mocapkf browse: " << e.what() << '\n';
    return kExitInputFailed;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int missing = 0, changed = 0;
  for (const site::ClipPage& p : model.clips) {
    if (p.source_state == site::SourceState::Missing) {
      ++missing;
      // Each by name: the page is written, but without the file it has no player.
      std::cerr << "mocapkf browse: " << printable(p.detail.clip.path) << ": source file not found"
                << (p.source.empty() ? " (the index does not record its library folder; pass --library DIR)"
                                     : " at " + printable(p.source.string()))
                << '\n';
    }
    if (p.source_state == site::SourceState::Changed) ++changed;
  }
  for (const std::string& e : r.playback_errors)
    std::cerr << "mocapkf browse: no playback for " << printable(e) << '\n';
  if (o.json) {
    std::cout << json_text(nlohmann::json{
                     {"out", o.out},
                     {"pages", r.pages},
                     {"rendered", r.rendered},
                     {"written", r.written},
                     {"unchanged", r.unchanged},
                     {"removed", r.removed},
                     {"playable", r.playable},
                     {"missing", missing},
                     {"changed", changed},
                     {"failures", model.failures.size()},
                     {"player_methods", write_options.player.methods ? nlohmann::json(*write_options.player.methods)
                                                                     : nlohmann::json(model.methods)},
                     {"player_curves", o.player_curves},
                     {"playback_fps", o.playback_fps},
                     {"bytes", r.bytes},
                     {"bytes_per_clip", r.pages ? r.bytes / static_cast<std::uintmax_t>(r.pages) : 0},
                     {"parts", r.parts},
                     {"seconds", seconds}})
              << '\n';
  } else {
    std::cerr << "wrote " << o.out << "/index.html: " << r.pages << " clip pages (" << r.written << " written, "
              << r.unchanged << " unchanged, " << r.removed << " removed), playback for " << r.playable;
    if (missing) std::cerr << "; " << missing << " source files not found";
    if (changed) std::cerr << "; " << changed << " changed since indexing (flagged)";
    std::cerr << "; " << format_number(r.bytes / 1e6, 1) << " MB in " << format_number(seconds, 2) << " s\n";
  }
  return r.playback_errors.empty() && missing == 0 ? kExitOk : kExitInputFailed;
}

}  // namespace

void add_browse_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BrowseOptions>();
  auto* cmd = app.add_subcommand("browse", "Write a static web site of the index: library page, clip pages, player");
  cmd->add_option("--db", o->db, "Index database file")->capture_default_str();
  cmd->add_option("--out,-o", o->out, "Folder to write the site into (open DIR/index.html)")->required();
  cmd->add_option("--library", o->library, "Library folder for playback (default: the one each run indexed)");
  cmd->add_option("--threads", o->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  cmd->add_option("--playback-fps", o->playback_fps,
                  "The player's frame rate at most (frames are sampled; 30 for the full player's rate)")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--player-methods", o->player_methods,
                  "The methods whose rebuilds the player carries, comma-separated (default: budget's alone when "
                  "the index holds it, else amplitude's, else the first method's; all: every method; none: the "
                  "original motion only). Only play/ shrinks: pages, strips and tables keep every method, and a "
                  "page says what its player leaves out");
  cmd->add_option("--player-curves", o->player_curves,
                  "both: each rebuild under its own curve and the other (linear/cubic switch); own: its own only")
      ->check(CLI::IsMember({"both", "own"}))
      ->capture_default_str();
  cmd->add_flag("--force", o->force,
                "Write into a folder that holds other files (never over, nor deleting, a file the site did not write)");
  cmd->add_flag("--json", o->json, "Print what was written as JSON");
  cmd->footer(
      "Exit codes: 0 ok, 1 some source files are missing or could not be read for playback (each named on stderr; "
      "the site is written all the same), or --out holds files that are not a mocapkf site (nothing is written), "
      "2 usage, 4 no usable index or the site cannot be written.");
  set_command(cmd, exit_code, OnError::Fatal, [o] { return run_browse(*o); });
}

}  // namespace mocapkf::cli
