// mocapkf index DIR: the main job — index a whole library in parallel into SQLite.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unordered_set>

#include "batch/index_run.hpp"
#include "batch/scan.hpp"
#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/progress.hpp"
#include "cli/text_output.hpp"
#include "db/run_lock.hpp"
#include "db/shards.hpp"
#include "db/sqlite.hpp"
#include "db/writer.hpp"
#include "labels/labels.hpp"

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

// The app's wiring of the run's index: the SQLite writer, plus a shard file's bookkeeping.
class WriterStore : public batch::IndexStore {
 public:
  WriterStore(db::IndexWriter& writer, const std::optional<db::ShardInfo>& shard) : writer_(writer), shard_(shard) {}
  void write(const analysis::ClipRecord& record) override { writer_.write(record); }
  void commit() override { writer_.commit(); }
  analysis::Fingerprints fingerprints() override { return writer_.fingerprints(); }
  void begin_run(const nlohmann::json& params, int threads) override {
    // The shard row before the run row (db/shards.hpp): a task killed between the two stays
    // re-runnable as the same shard.
    if (shard_) db::record_shard(writer_.path(), *shard_);
    run_ = writer_.begin_run(params, threads);
    if (shard_) db::begin_shard_run(writer_.path(), *shard_, run_, db::host_name());
  }
  void forget_folder_failures() override { writer_.forget_folder_failures(); }
  std::size_t prune(const std::unordered_set<std::string>& existing,
                    const std::function<bool(std::string_view)>& keep) override {
    return writer_.prune(existing, keep);
  }
  void finish_run(const batch::IndexReport& report) override {
    writer_.finish_run(db::RunCounts{report.seen, report.indexed, report.skipped, report.failed});
    if (shard_ && !report.cancelled) db::complete_shard_run(writer_.path(), run_);
  }

 private:
  db::IndexWriter& writer_;
  const std::optional<db::ShardInfo>& shard_;
  db::RunId run_ = 0;
};

// SIGINT and SIGTERM set the cancel flag while it lives; the previous handlers come back after.
class InterruptScope {
 public:
  InterruptScope() {
    g_cancel_requested = false;
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  const std::atomic<bool>* flag() const { return &g_cancel_requested; }

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

std::optional<batch::ShardSpec> parse_shard(const IndexArgs& a) {
  if (!a.shard) return std::nullopt;
  std::optional<batch::ShardSpec> shard;
  try {
    shard = batch::parse_shard_spec(*a.shard, [](std::string_view name) -> std::optional<std::string> {
      const char* value = std::getenv(std::string(name).c_str());
      return value ? std::optional<std::string>(value) : std::nullopt;
    });
  } catch (const batch::ShardSpecError& e) {
    throw CLI::ValidationError("--shard", e.what());
  }
  if (!a.db_given) throw CLI::ValidationError("--shard", "needs --db FILE: every shard writes its own file");
  return shard;
}

void print_report(const IndexArgs& a, const batch::IndexRequest& request, const batch::IndexReport& r) {
  if (a.json) {
    nlohmann::json j{{"seen", r.seen},     {"indexed", r.indexed}, {"skipped", r.skipped},
                     {"failed", r.failed}, {"frames", r.frames},   {"seconds", r.seconds}};
    if (a.stats) {
      j["writer_busy_s"] = r.sink_busy_s;
      j["threads"] = r.threads;
      j["pruned"] = r.pruned;
      if (request.shard) j["moved_to_other_shards"] = r.moved_to_other_shards;
      j["cancelled"] = r.cancelled;
      j["skipped_failed"] = r.skipped_failed;
      j["stale"] = r.stale;
    }
    std::cout << json_text(j) << '\n';
  } else {
    std::cout << "indexed " << r.indexed << ", skipped " << r.skipped << " unchanged, failed " << r.failed << " of "
              << r.seen << " files (" << r.frames << " frames) in " << human_duration(r.seconds);
    if (r.seconds > 0) std::cout << ", " << human_count(static_cast<double>(r.frames) / r.seconds) << " frames/s";
    std::cout << " on " << r.threads << " thread" << (r.threads == 1 ? "" : "s");
    if (a.prune) std::cout << "; pruned " << r.pruned;
    if (request.shard) std::cout << "; shard " << batch::to_string(*request.shard);
    if (r.moved_to_other_shards > 0) std::cout << ", " << r.moved_to_other_shards << " moved to other shards";
    std::cout << " → " << a.db << '\n';
  }
  if (r.skipped_failed > 0)
    std::cerr << "  " << r.skipped_failed << " recorded failure" << (r.skipped_failed == 1 ? "" : "s")
              << " remain: unchanged file" << (r.skipped_failed == 1 ? "" : "s") << " that failed before, not retried"
              << " (see mocapkf query --failures --db " << shell_quote(a.db) << "; --force retries them)\n";
  if (r.stale > 0)
    std::cerr << "  " << r.stale << " indexed file" << (r.stale == 1 ? " is" : "s are")
              << " no longer under the folder; their rows stay until a run with --prune\n";
  constexpr std::size_t kShown = 5;
  constexpr std::size_t kWidth = 160;  // a glance; the index keeps the whole message
  for (std::size_t i = 0; i < r.failures.size() && i < kShown; ++i) {
    const std::string& f = r.failures[i];
    std::cerr << "  failed: " << printable(f.size() > kWidth ? f.substr(0, kWidth - 3) + "..." : f) << '\n';
  }
  if (r.failures.size() > kShown)
    std::cerr << "... and " << r.failures.size() - kShown << " more: mocapkf query --failures --db "
              << shell_quote(a.db) << '\n';
}

// Parses and checks what batch::run_index cannot (the database file and its lock), wires the
// store, labels, progress bar and Ctrl-C, runs, and prints.
int run_index_command(IndexArgs& a) {
  finish_analysis_options(a.analysis, split_methods(a.methods));

  batch::IndexRequest request;
  request.dir = a.dir;
  request.shard = parse_shard(a);
  request.force = a.force;
  request.prune = a.prune;
  request.options.threads = a.threads;
  request.options.max_in_flight = a.max_in_flight;
  request.options.analysis = a.analysis.options;
  request.options.limits = a.analysis.limits;

  if (!fs::is_directory(a.dir)) {
    if (fs::exists(a.dir))
      std::cerr << "mocapkf index: " << a.dir << " is a file, not a library folder; for one clip run 'mocapkf extract "
                << a.dir << "'\n";
    else
      std::cerr << "mocapkf index: " << a.dir << ": no such folder\n";
    return kExitFatal;
  }
  std::optional<db::ShardInfo> shard_info;
  if (request.shard)
    shard_info = db::ShardInfo{request.shard->index, request.shard->count,
                               analysis::params_key(request.options.analysis), MOCAPKF_VERSION};
  // Checked before the writer opens (and so creates or migrates) the file: a wrong target is left untouched.
  if (const auto problem = db::index_target_problem(a.db, db::inspect_index_file(a.db), shard_info)) {
    std::cerr << "mocapkf index: " << *problem << '\n';
    return kExitFatal;
  }
  labels::Labeler labeler = labels::Labeler::builtin();
  if (a.labels) labeler.load_labels_file(*a.labels);
  // Scanned before the index file is created: a folder without one motion file is almost always
  // a wrong path, and leaves no empty index behind.
  batch::ScanReport scan = batch::scan_library(a.dir);
  if (scan.jobs.empty() && scan.unreadable.empty()) {
    std::cerr << "mocapkf index: " << a.dir << ": no .bvh or .amc file under this folder";
    if (scan.ignored > 0) std::cerr << " (" << scan.ignored << " other file" << (scan.ignored == 1 ? "" : "s") << ")";
    std::cerr << "; is it the library folder?\n";
    return kExitFatal;
  }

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
    scan = batch::scan_library(a.dir);  // the run we waited for may have taken its time
  }

  db::IndexWriter writer(a.db);
  WriterStore store(writer, shard_info);
  ProgressBar bar;
  batch::IndexCallbacks callbacks;
  callbacks.annotate = [&labeler](analysis::ClipMeta& meta) { labeler.annotate(meta); };
  if (bar.enabled())
    callbacks.progress = [&bar](const batch::Progress& p) {
      bar.update(p.done, p.total, p.elapsed_s,
                 human_count(static_cast<double>(p.frames) / std::max(p.elapsed_s, 1e-9)) + " frames/s",
                 p.failed ? std::to_string(p.failed) + " failed" : "");
    };
  callbacks.unreadable_folder = [](const batch::FolderError& folder) {
    std::cerr << "mocapkf index: " << printable(folder.error) << '\n';
  };
  batch::IndexReport report;
  {
    const InterruptScope interrupts;
    callbacks.cancel = interrupts.flag();
    try {
      report = batch::run_index(request, std::move(scan), store, callbacks);
    } catch (...) {
      bar.finish();
      throw;
    }
    bar.finish();
  }

  print_report(a, request, report);
  if (report.cancelled) {
    std::cerr << "mocapkf index: interrupted; everything written so far is committed, re-run to continue\n";
    return kExitInterrupted;
  }
  // Failures recorded by an earlier run and not retried are still failures of the index.
  return report.failed > 0 || report.skipped_failed > 0 ? kExitPartial : kExitOk;
}

}  // namespace

void add_index_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<IndexArgs>();
  auto* cmd = app.add_subcommand("index", "Index every .bvh and .amc under DIR into an SQLite database, in parallel");
  cmd->add_option("dir", a->dir, "Library folder (searched recursively; links to folders are not followed)")
      ->required();
  cmd->add_option("--db", a->db, "SQLite index to create or update")
      ->capture_default_str()
      ->each([a](const std::string&) { a->db_given = true; });
  cmd->add_option("--threads,-j", a->threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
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
  cmd->add_option("--max-in-flight", a->max_in_flight, "Clips loaded at once (0 = 2 × threads)")
      ->check(CLI::Range(0, 1 << 20));
  cmd->add_flag("--json", a->json, "Print the final summary as JSON: seen, indexed, skipped, failed, frames, seconds");
  cmd->add_flag("--stats", a->stats, "With --json: also writer_busy_s, threads, pruned, cancelled");
  add_analysis_options(cmd, a->analysis);
  cmd->footer(
      "Exit codes: 0 all indexed, 3 completed but some files failed, in this run or unchanged since an earlier one "
      "(see 'mocapkf query --failures'), 4 fatal (DIR missing or without motion files, database not writable), 5 "
      "another index run holds the database (see --wait), "
      "130 interrupted (committed work is kept).");
  set_command(cmd, exit_code, OnError::Fatal, [a] { return run_index_command(*a); });
}

}  // namespace mocapkf::cli
