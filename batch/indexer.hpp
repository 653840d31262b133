#pragma once
// The batch: a oneTBB flow graph that loads, analyses and records many clips in parallel.
//
//   input_node (JobFeed) ─▶ limiter_node ─▶ function_node, unlimited (ClipProcessor) ─▶
//   function_node, serial (RecordWriter: the one sink writer) ─▶ limiter's decrementer
//
// The limiter bounds clips in flight, so memory depends on the thread count, not the number of
// files. The sink sees records one at a time, in completion order, on one thread at a time.
// The whole index run around the graph (skip unchanged, prune, report) is batch/index_run.hpp.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/analyse.hpp"
#include "analysis/record.hpp"
#include "batch/scan.hpp"
#include "batch/threads.hpp"
#include "io/limits.hpp"

namespace mocapkf::batch {

// Where records go: the app wires the SQLite writer in (batch/ does not link db/), tests a
// vector. Called serially.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void write(const analysis::ClipRecord& record) = 0;
  virtual void commit() = 0;  // make everything written so far durable
};

struct IndexOptions {
  int threads = 0;        // 0: all cores (resolve_threads)
  int max_in_flight = 0;  // 0: 2 × threads
  analysis::AnalysisOptions analysis;
  io::ReadLimits limits;        // what one file may declare (io/limits.hpp)
  int commit_every = 256;       // commit after this many records ...
  double commit_seconds = 0.5;  // ... or this much time, whichever comes first
};

struct Progress {
  int total = 0;  // jobs handed to the graph
  int done = 0;   // records written (indexed + failed)
  int failed = 0;
  std::int64_t frames = 0;  // frames of the clips indexed so far
  double elapsed_s = 0.0;
};

struct Summary {
  int indexed = 0;
  int failed = 0;
  std::int64_t frames = 0;
  double seconds = 0.0;
  bool cancelled = false;             // stopped early by the cancel flag; what was written is committed
  double sink_busy_s = 0.0;           // time spent inside the sink (writer busy share = this / seconds)
  std::vector<std::string> failures;  // the error of every failed record, in write order
};

// Fills in the descriptive part of a clip's metadata (subject, trial, description, type).
using Annotator = std::function<void(analysis::ClipMeta&)>;
using ProgressCallback = std::function<void(const Progress&)>;

// Loads and analyses one job: never throws; failures come back as a record with `error`.
// Never crashes on a hostile file either: the readers check every size against `limits` and
// every conversion the analysis makes from file values is checked (fuzzed: tests/fuzz/).
analysis::ClipRecord process_job(const Job& job, const analysis::AnalysisOptions& options,
                                 const std::string& params_key, const Annotator& annotate,
                                 const io::ReadLimits& limits = {});

// Runs the graph over `jobs`: the records go to `sink`, committed as `options` says. `progress` (optional) is called
// from the writer thread after each record, at most every ~100 ms, and once at the end. `cancel` (optional) stops
// feeding new jobs when set; jobs in flight finish and are written.
Summary index_jobs(const std::vector<Job>& jobs, const IndexOptions& options, const std::string& params_key,
                   RecordSink& sink, const Annotator& annotate, const ProgressCallback& progress = {},
                   const std::atomic<bool>* cancel = nullptr);

}  // namespace mocapkf::batch
