// mocapkf index DIR: the main job — index a whole library in parallel into SQLite.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unordered_set>

#include <oneapi/tbb/info.h>

#include "batch/indexer.hpp"
#include "batch/scan.hpp"
#include "batch/shard.hpp"
#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/text_output.hpp"
#include "cli/progress.hpp"
#include "db/labels.hpp"
#include "db/run_lock.hpp"
#include "db/shards.hpp"
#include "db/sqlite.hpp"
#include "db/writer.hpp"

namespace mocapkf::cli {

namespace fs = std::filesystem;

namespace {

// The one flag a SIGINT/SIGTERM handler may touch: lock-free, set once, read by the batch.
std::atomic<bool> g_cancel_requested{false};
extern "C" void on_interrupt(int) { g_cancel_requested.store(true); }
static_assert(std::atomic<bool>::is_always_lock_free);

std::string join_methods(const std::vector<std::string>& methods) {
  std::string out;
  for (const auto& m : methods) out += (out.empty() ? "" : ",") + m;
  return out;
}

struct IndexArgs {
  std::string dir;
  std::string db = "mocapkf.sqlite";
  std::string methods = join_methods(analysis::AnalysisOptions{}.methods);
  std::optional<std::string> labels;
  std::optional<std::string> shard;  // --shard I/N | slurm/N | auto
  int threads = 0;
  int max_in_flight = 0;
  bool db_given = false;
  bool prune = false;
  bool force = false;
  bool json = false;
  bool stats = false;
  bool wait = false;
  AnalysisCli analysis;
};

class WriterSink : public batch::RecordSink {
 public:
  explicit WriterSink(db::IndexWriter& writer) : writer_(writer) {}
  void write(const analysis::ClipRecord& record) override {
    writer_.write(record);
    if (record.error) failures.push_back(*record.error);
  }
  void commit() override { writer_.commit(); }
  std::vector<std::string> failures;

 private:
  db::IndexWriter& writer_;
};

int run_index_command(IndexArgs& a) {
  finish_analysis_options(a.analysis, split_methods(a.methods));

  const std::string key = analysis::params_key(a.analysis.options);
  std::optional<batch::ShardSpec> shard;
  if (a.shard) {
    try {
      shard = batch::parse_shard_spec(*a.shard, [](std::string_view name) -> std::optional<std::string> {
        const char* value = std::getenv(std::string(name).c_str());
        return value ? std::optional<std::string>(value) : std::nullopt;
      });
    } catch (const batch::ShardSpecError& e) {
      throw CLI::ValidationError("--shard", e.what());
    }
    if (!a.db_given) throw CLI::ValidationError("--shard", "needs --db FILE: every shard writes its own file");
  }
  if (!fs::is_directory(a.dir)) {
    std::cerr << "mocapkf index: " << a.dir << ": no such folder\n";
    return kExitFatal;
  }
  std::optional<db::ShardInfo> shard_info;
  if (shard) shard_info = db::ShardInfo{shard->index, shard->count, key, MOCAPKF_VERSION};
  // Checked before the writer opens (and so creates or migrates) the file: a wrong target is left untouched.
  if (const auto problem = db::index_target_problem(a.db, db::inspect_index_file(a.db), shard_info)) {
    std::cerr << "mocapkf index: " << *problem << '\n';
    return kExitFatal;
  }
  db::Labeler labeler = db::Labeler::builtin();
  if (a.labels) labeler.load_labels_file(*a.labels);

  // One run per database: a second one would redo the same work and interleave its batches.
  db::LockHolder holder;
  std::optional<db::RunLock> lock = db::RunLock::try_acquire(a.db, holder);
  if (!lock) {
    const std::string who = holder.describe().empty() ? "" : " (" + printable(holder.describe()) + ")";
    if (!a.wait) {
      std::cerr << "mocapkf index: another index run holds " << a.db << who
                << "; not starting a second one (pass --wait to wait for it)\n";
      return kExitLocked;
    }
    std::cerr << "mocapkf index: waiting for the index run that holds " << a.db << who << '\n';
    lock.emplace(db::RunLock::acquire(a.db));
  }

  db::IndexWriter writer(a.db);
  batch::ScanReport scan = batch::scan_library(a.dir);
  for (const auto& folder : scan.unreadable) std::cerr << "mocapkf index: " << printable(folder.error) << '\n';
  // Files of the library that are not in this shard: their rows, if the shard has any (the
  // partition moved because files were added or removed), belong to another shard now. An
  // unreadable folder is recorded by one shard only, so that the merge holds it once.
  std::unordered_set<std::string> other_shards;
  std::vector<batch::FolderError> folders_to_record = scan.unreadable;
  if (shard) {
    std::vector<batch::Job> mine = batch::jobs_of_shard(scan.jobs, *shard);
    for (const auto& job : scan.jobs) other_shards.insert(job.relative);
    for (const auto& job : mine) other_shards.erase(job.relative);
    scan.jobs = std::move(mine);
    std::erase_if(folders_to_record, [&](const batch::FolderError& f) {
      return batch::shard_of_folder(f.relative, shard->count) != shard->index;
    });
  }

  const db::Fingerprints known = writer.fingerprints();
  std::vector<batch::Job> todo;
  int skipped = 0;
  int skipped_failed = 0;  // unchanged files whose recorded result is a failure: not retried
  for (const batch::Job& job : scan.jobs) {
    if (!a.force && known.unchanged(job.relative, job.size, job.mtime_ns, key)) {
      ++skipped;
      skipped_failed += known.find(job.relative)->failed;
      continue;
    }
    todo.push_back(job);
  }

  const int threads = a.threads > 0 ? a.threads : oneapi::tbb::info::default_concurrency();
  nlohmann::json run_params = nlohmann::json::parse(key);
  run_params["dir"] = fs::absolute(a.dir).lexically_normal().string();
  if (shard) run_params["shard"] = batch::to_string(*shard);
  const db::RunId run = writer.begin_run(run_params, threads);
  if (shard_info) db::begin_shard_run(a.db, *shard_info, run, db::host_name());
  // Folders that could not be read are failures of this run, in the failures table like files.
  writer.forget_folder_failures();
  for (const batch::FolderError& folder : folders_to_record) {
    analysis::ClipRecord record;
    record.meta.path = folder.relative;
    record.params_key = key;
    record.error = folder.error;
    writer.write(record);
  }

  batch::IndexOptions options;
  options.threads = threads;
  options.max_in_flight = a.max_in_flight;
  options.analysis = a.analysis.options;
  options.limits = a.analysis.limits;

  WriterSink sink(writer);
  ProgressBar bar;
  const batch::ProgressCallback progress = [&](const batch::Progress& p) {
    bar.update(p.done, p.total, p.elapsed_s, human_count(p.frames / std::max(p.elapsed_s, 1e-9)) + " frames/s",
               p.failed ? std::to_string(p.failed) + " failed" : "");
  };
  const batch::Annotator annotate = [&labeler](analysis::ClipMeta& meta) { labeler.annotate(meta); };

  g_cancel_requested = false;
  auto previous_int = std::signal(SIGINT, on_interrupt);
  auto previous_term = std::signal(SIGTERM, on_interrupt);
  batch::Summary summary;
  try {
    summary = batch::run_index(todo, options, key, sink, annotate, bar.enabled() ? progress : batch::ProgressCallback{},
                               &g_cancel_requested);
  } catch (...) {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    bar.finish();
    throw;
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  bar.finish();

  std::size_t pruned = 0;
  const std::vector<std::string> known_paths = known.paths();
  const std::size_t moved_out = static_cast<std::size_t>(
      std::count_if(known_paths.begin(), known_paths.end(), [&](const std::string& p) { return other_shards.contains(p); }));
  if (a.prune && !summary.cancelled) {
    std::unordered_set<std::string> existing;
    for (const auto& job : scan.jobs) existing.insert(job.relative);
    // Nothing under a folder that was not read completely is pruned: its files may well exist.
    pruned = writer.prune(existing, [&scan](std::string_view path) { return scan.incomplete_under(path); });
  } else if (moved_out > 0 && !summary.cancelled) {
    // Without --prune, rows of files that are gone stay; rows of files now in other shards go.
    std::unordered_set<std::string> keep;
    for (const auto& job : scan.jobs) keep.insert(job.relative);
    for (const auto& folder : folders_to_record) keep.insert(folder.relative);
    for (const std::string& p : known_paths)
      if (!other_shards.contains(p)) keep.insert(p);
    writer.prune(keep);
  }
  db::RunCounts counts;
  counts.seen = static_cast<std::int64_t>(scan.jobs.size());
  counts.indexed = summary.indexed;
  counts.skipped = skipped;
  counts.failed = summary.failed + static_cast<std::int64_t>(folders_to_record.size());
  writer.finish_run(counts);
  if (shard_info && !summary.cancelled) db::complete_shard_run(a.db, run);

  if (a.json) {
    nlohmann::json j{{"seen", counts.seen},       {"indexed", counts.indexed}, {"skipped", counts.skipped},
                     {"failed", counts.failed},   {"frames", summary.frames},  {"seconds", summary.seconds}};
    if (a.stats) {
      j["writer_busy_s"] = summary.sink_busy_s;
      j["threads"] = threads;
      j["pruned"] = pruned;
      if (shard) j["moved_to_other_shards"] = moved_out;
      j["cancelled"] = summary.cancelled;
      j["skipped_failed"] = skipped_failed;
    }
    std::cout << j.dump() << '\n';
  } else {
    std::cout << "indexed " << counts.indexed << ", skipped " << counts.skipped << " unchanged, failed " << counts.failed
              << " of " << counts.seen << " files (" << summary.frames << " frames) in " << human_duration(summary.seconds);
    if (summary.seconds > 0) std::cout << ", " << human_count(summary.frames / summary.seconds) << " frames/s";
    std::cout << " on " << threads << " thread" << (threads == 1 ? "" : "s");
    if (a.prune) std::cout << "; pruned " << pruned;
    if (shard) std::cout << "; shard " << batch::to_string(*shard);
    if (moved_out > 0) std::cout << ", " << moved_out << " moved to other shards";
    std::cout << " → " << a.db << '\n';
  }
  if (skipped_failed > 0)
    std::cerr << "  " << skipped_failed << " unchanged file" << (skipped_failed == 1 ? "" : "s")
              << " failed before and " << (skipped_failed == 1 ? "was" : "were")
              << " not retried (mocapkf query --failures --db " << a.db << "; --force retries)\n";
  constexpr std::size_t kShown = 5;
  constexpr std::size_t kWidth = 160;  // a glance; the index keeps the whole message
  for (std::size_t i = 0; i < sink.failures.size() && i < kShown; ++i) {
    const std::string& f = sink.failures[i];
    std::cerr << "  failed: " << printable(f.size() > kWidth ? f.substr(0, kWidth - 3) + "..." : f) << '\n';
  }
  if (sink.failures.size() > kShown)
    std::cerr << "... and " << sink.failures.size() - kShown << " more: mocapkf query --failures --db " << a.db << '\n';
  if (summary.cancelled) {
    std::cerr << "mocapkf index: interrupted; everything written so far is committed, re-run to continue\n";
    return kExitInterrupted;
  }
  return counts.failed > 0 ? kExitPartial : kExitOk;
}

}  // namespace

void add_index_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<IndexArgs>();
  auto* cmd = app.add_subcommand("index", "Index every .bvh and .amc under DIR into an SQLite database, in parallel");
  cmd->add_option("dir", a->dir, "Library folder (searched recursively; links to folders are not followed)")->required();
  cmd->add_option("--db", a->db, "SQLite index to create or update")->capture_default_str()->each([a](const std::string&) {
    a->db_given = true;
  });
  cmd->add_option("--threads,-j", a->threads, "Worker threads (0 = all cores)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--methods", a->methods,
                  method_help("Comma-separated key-frame methods (methods needing K use amplitude's K)"))
      ->check(method_check(true))
      ->capture_default_str();
  cmd->add_option("--labels", a->labels, "TSV: path-or-trial, description, type — overrides the bundled CMU index")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--prune", a->prune, "Delete rows of files that are no longer under DIR");
  cmd->add_option("--shard", a->shard,
                  "Index only shard I of N (I/N, 0 <= I < N <= 65536), into its own --db file; slurm/N takes I from "
                  "SLURM_ARRAY_TASK_ID, auto takes I and N from the Slurm array. Merge with 'mocapkf merge'");
  cmd->add_flag("--force", a->force, "Re-index every file, even unchanged ones");
  cmd->add_flag("--wait", a->wait, "If another index run holds the database, wait for it instead of exiting with 5");
  cmd->add_option("--max-in-flight", a->max_in_flight, "Clips loaded at once (0 = 2 × threads)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", a->json, "Print the final summary as JSON: seen, indexed, skipped, failed, frames, seconds");
  cmd->add_flag("--stats", a->stats, "With --json: also writer_busy_s, threads, pruned, cancelled");
  add_analysis_options(cmd, a->analysis);
  cmd->footer("Exit codes: 0 all indexed, 3 completed but some files failed (see 'mocapkf query --failures'), "
              "4 fatal (DIR missing, database not writable), 5 another index run holds the database (see --wait), "
              "130 interrupted (committed work is kept).");
  cmd->callback([a, &exit_code] {
    try {
      exit_code = run_index_command(*a);
    } catch (const CLI::Error&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "mocapkf index: " << e.what() << '\n';
      exit_code = kExitFatal;
    }
  });
}

}  // namespace mocapkf::cli
