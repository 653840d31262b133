#include "batch/index_run.hpp"

#include <algorithm>
#include <utility>

#include "analysis/analyse.hpp"
#include "batch/threads.hpp"

namespace mocapkf::batch {

namespace fs = std::filesystem;

namespace {

// This run's share of the scan: the jobs and unreadable folders of its shard (all of them
// without one), and the files of the library that belong to other shards.
struct Share {
  std::vector<Job> jobs;
  std::vector<FolderError> folders;        // recorded as failures by this run
  std::unordered_set<std::string> others;  // files of the library in other shards
};

Share share_of(ScanReport& scan, const std::optional<ShardSpec>& shard) {
  Share share;
  share.folders = scan.unreadable;
  if (!shard) {
    share.jobs = scan.jobs;
    return share;
  }
  // Files not in this shard: their rows, if the shard has any (the partition moved because
  // files were added or removed), belong to another shard now. An unreadable folder is
  // recorded by one shard only, so that the merge holds it once.
  share.jobs = jobs_of_shard(scan.jobs, *shard);
  for (const Job& job : scan.jobs) share.others.insert(job.relative);
  for (const Job& job : share.jobs) share.others.erase(job.relative);
  std::erase_if(share.folders,
                [&](const FolderError& f) { return shard_of_folder(f.relative, shard->count) != shard->index; });
  return share;
}

// The jobs whose file changed (or that --force redoes); counts the rest into the report.
std::vector<Job> changed_jobs(const std::vector<Job>& jobs, const analysis::Fingerprints& known, const std::string& key,
                              bool force, IndexReport& report) {
  std::vector<Job> todo;
  for (const Job& job : jobs) {
    if (!force && known.unchanged(job.relative, job.size, job.mtime_ns, key)) {
      ++report.skipped;
      report.skipped_failed += known.find(job.relative)->failed;
      continue;
    }
    todo.push_back(job);
  }
  return todo;
}

nlohmann::json run_params(const IndexRequest& request, const std::string& key) {
  nlohmann::json params = nlohmann::json::parse(key);
  params["dir"] = fs::absolute(request.dir).lexically_normal().string();
  if (request.shard) params["shard"] = to_string(*request.shard);
  return params;
}

std::unordered_set<std::string> paths_of(const std::vector<Job>& jobs) {
  std::unordered_set<std::string> out;
  for (const Job& job : jobs) out.insert(job.relative);
  return out;
}

// --prune: rows of files that are gone go, except under a folder that was not read completely
// (its files may well exist). Without it, only rows of files now in other shards go.
void prune(const IndexRequest& request, const ScanReport& scan, const Share& share,
           const std::vector<std::string>& known_paths, IndexStore& store, IndexReport& report) {
  if (report.cancelled) return;
  if (request.prune) {
    report.pruned =
        store.prune(paths_of(share.jobs), [&scan](std::string_view path) { return scan.incomplete_under(path); });
  } else if (report.moved_to_other_shards > 0) {
    std::unordered_set<std::string> keep = paths_of(share.jobs);
    for (const FolderError& folder : share.folders) keep.insert(folder.relative);
    for (const std::string& p : known_paths)
      if (!share.others.contains(p)) keep.insert(p);
    store.prune(keep, {});
  }
}

// Without --prune: the indexed files of this share that are gone, so the run can say that their
// rows stay. Folder failures ("a/b/") and paths under a folder not read completely are not counted.
std::size_t stale_rows(const IndexRequest& request, const ScanReport& scan, const Share& share,
                       const std::vector<std::string>& known_paths) {
  if (request.prune) return 0;
  const std::unordered_set<std::string> here = paths_of(share.jobs);
  return static_cast<std::size_t>(std::count_if(known_paths.begin(), known_paths.end(), [&](const std::string& p) {
    return !p.empty() && p.back() != '/' && !here.contains(p) && !share.others.contains(p) && !scan.incomplete_under(p);
  }));
}

}  // namespace

IndexReport run_index(const IndexRequest& request, IndexStore& store, const IndexCallbacks& callbacks) {
  return run_index(request, scan_library(request.dir), store, callbacks);
}

IndexReport run_index(const IndexRequest& request, ScanReport scan, IndexStore& store,
                      const IndexCallbacks& callbacks) {
  IndexReport report;
  report.params_key = analysis::params_key(request.options.analysis);
  report.threads = resolve_threads(request.options.threads);
  const std::string& key = report.params_key;
  if (callbacks.unreadable_folder)
    for (const FolderError& folder : scan.unreadable) callbacks.unreadable_folder(folder);
  const Share share = share_of(scan, request.shard);

  const analysis::Fingerprints known = store.fingerprints();
  const std::vector<Job> todo = changed_jobs(share.jobs, known, key, request.force, report);
  const std::vector<std::string> known_paths = known.paths();
  report.moved_to_other_shards = static_cast<std::size_t>(std::count_if(
      known_paths.begin(), known_paths.end(), [&](const std::string& p) { return share.others.contains(p); }));

  store.begin_run(run_params(request, key), report.threads);
  // Folders that could not be read are failures of this run, in the failures table like files.
  store.forget_folder_failures();
  for (const FolderError& folder : share.folders) {
    analysis::ClipRecord record;
    record.meta.path = folder.relative;
    record.params_key = key;
    record.error = folder.error;
    store.write(record);
  }

  IndexOptions options = request.options;
  options.threads = report.threads;
  Summary summary = index_jobs(todo, options, key, store, callbacks.annotate, callbacks.progress, callbacks.cancel);
  report.cancelled = summary.cancelled;
  report.seen = static_cast<std::int64_t>(share.jobs.size());
  report.indexed = summary.indexed;
  report.failed = summary.failed + static_cast<std::int64_t>(share.folders.size());
  report.frames = summary.frames;
  report.seconds = summary.seconds;
  report.sink_busy_s = summary.sink_busy_s;
  report.failures = std::move(summary.failures);

  report.stale = stale_rows(request, scan, share, known_paths);
  prune(request, scan, share, known_paths, store, report);
  store.finish_run(report);
  return report;
}

}  // namespace mocapkf::batch
