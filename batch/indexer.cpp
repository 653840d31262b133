#include "batch/indexer.hpp"

#include <chrono>
#include <exception>
#include <thread>

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/task_arena.h>

#include "io/load.hpp"
#include "motion/fk.hpp"

namespace mocapkf::batch {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

analysis::ClipMeta meta_of(const Job& job) {
  analysis::ClipMeta meta;
  meta.path = job.relative;
  meta.size = job.size;
  meta.mtime_ns = job.mtime_ns;
  meta.format = std::string(motion::to_string(io::format_of(job.file)));
  meta.asf_path = job.asf_relative;
  return meta;
}

}  // namespace

analysis::ClipRecord process_job(const Job& job, const analysis::AnalysisOptions& options, const std::string& key,
                                 const Annotator& annotate, const io::ReadLimits& limits) {
  analysis::ClipRecord record;
  record.meta = meta_of(job);
  record.params_key = key;
  if (annotate) annotate(record.meta);
  if (job.error) {
    const std::string& e = *job.error;
    record.error = e.rfind(job.file.string(), 0) == 0 ? job.relative + e.substr(job.file.string().size()) : e;
    return record;
  }
  try {
    // Stat again right before reading: a file changed since the scan is recorded with the
    // fingerprint of the content actually read (or fails, if it vanished).
    std::int64_t size = 0;
    std::int64_t mtime = 0;
    if (!file_fingerprint(job.file, size, mtime))
      throw std::runtime_error(job.relative + ": file vanished before it was read");
    record.meta.size = size;
    record.meta.mtime_ns = std::max(mtime, job.mtime_ns);

    io::LoadOptions load_options;
    load_options.asf = job.asf;
    load_options.limits = limits;
    const motion::Clip clip = io::load_clip(job.file, load_options);
    record.meta.frames = clip.frames();
    record.meta.fps = clip.fps();
    record.meta.joints = clip.skeleton.joint_count();
    record.meta.channels = clip.skeleton.channel_count();
    record.meta.height = motion::skeleton_height(clip.skeleton);
    record.meta.length_unit = std::string(motion::to_string(clip.skeleton.unit));
    record.analysis = analysis::analyse_clip(clip, options);
  } catch (const std::exception& e) {
    std::string message = e.what();
    // Readers name the file they were given (absolute); the index speaks in library-relative
    // paths, so the message starts with the relative one. Other failures get it in front.
    if (message.rfind(job.file.string(), 0) == 0)
      message = job.relative + message.substr(job.file.string().size());
    else if (message.rfind(job.relative, 0) != 0)
      message = job.relative + ": " + message;
    record.error = std::move(message);
    record.analysis.reset();
  } catch (...) {
    record.error = job.relative + ": failed with an exception that is not a std::exception";
    record.analysis.reset();
  }
  return record;
}

namespace {

// The input node's body: hands out the jobs in order until they run out or the cancel flag is
// set. The graph copies bodies, so the position lives in the caller's FeedState.
struct FeedState {
  std::size_t next = 0;
  bool cancelled = false;  // stopped with jobs left
};

class JobFeed {
 public:
  JobFeed(const std::vector<Job>& jobs, const std::atomic<bool>* cancel, FeedState& state)
      : jobs_(&jobs), cancel_(cancel), state_(&state) {}
  const Job* operator()(oneapi::tbb::flow_control& control) const {
    if (state_->next >= jobs_->size() || (cancel_ && cancel_->load(std::memory_order_relaxed))) {
      state_->cancelled = state_->next < jobs_->size();
      control.stop();
      return nullptr;
    }
    return &(*jobs_)[state_->next++];
  }

 private:
  const std::vector<Job>* jobs_;
  const std::atomic<bool>* cancel_;
  FeedState* state_;
};

// The unlimited node's body: one job in, one record out (process_job never throws).
class ClipProcessor {
 public:
  ClipProcessor(const IndexOptions& options, const std::string& params_key, const Annotator& annotate)
      : options_(&options), key_(&params_key), annotate_(&annotate) {}
  analysis::ClipRecord operator()(const Job* job) const {
    return process_job(*job, options_->analysis, *key_, *annotate_, options_->limits);
  }

 private:
  const IndexOptions* options_;
  const std::string* key_;
  const Annotator* annotate_;
};

// The serial node's state: writes each record to the sink, owns the commit policy (every
// `commit_every` records or `commit_seconds`, and once at the end), counts, and reports progress
// at most every 100 ms. Only ever called on one thread at a time.
class RecordWriter {
 public:
  RecordWriter(RecordSink& sink, const IndexOptions& options, const ProgressCallback& progress, int total)
      : sink_(sink),
        options_(options),
        progress_(progress),
        start_(Clock::now()),
        last_commit_(start_),
        last_progress_(start_) {
    state_.total = total;
  }

  void write(const analysis::ClipRecord& record) {
    const Clock::time_point before = Clock::now();
    sink_.write(record);
    ++uncommitted_;
    if (uncommitted_ >= options_.commit_every ||
        std::chrono::duration<double>(before - last_commit_).count() >= options_.commit_seconds) {
      sink_.commit();
      uncommitted_ = 0;
      last_commit_ = Clock::now();
    }
    const Clock::time_point after = Clock::now();
    sink_busy_s_ += std::chrono::duration<double>(after - before).count();

    ++state_.done;
    if (record.error) {
      ++state_.failed;
      failures_.push_back(*record.error);
    } else if (record.analysis) {
      state_.frames += record.analysis->file_frames;
    }
    if (progress_ && std::chrono::duration<double>(after - last_progress_).count() >= 0.1) {
      state_.elapsed_s = seconds_since(start_);
      progress_(state_);
      last_progress_ = after;
    }
  }

  // Commits what is left and reports the final state.
  Summary finish(bool cancelled) {
    const Clock::time_point before_commit = Clock::now();
    sink_.commit();
    sink_busy_s_ += seconds_since(before_commit);
    Summary summary;
    summary.indexed = state_.done - state_.failed;
    summary.failed = state_.failed;
    summary.frames = state_.frames;
    summary.seconds = seconds_since(start_);
    summary.cancelled = cancelled;
    summary.sink_busy_s = sink_busy_s_;
    summary.failures = std::move(failures_);
    state_.elapsed_s = summary.seconds;
    if (progress_) progress_(state_);
    return summary;
  }

 private:
  RecordSink& sink_;
  const IndexOptions& options_;
  const ProgressCallback& progress_;
  Progress state_;
  Clock::time_point start_;
  Clock::time_point last_commit_;
  Clock::time_point last_progress_;
  int uncommitted_ = 0;
  double sink_busy_s_ = 0.0;
  std::vector<std::string> failures_;
};

// The wiring: feed → limiter → processor → writer → limiter's decrementer. Returns when every
// job handed out has been written.
void run_graph(JobFeed feed, ClipProcessor processor, RecordWriter& writer, std::size_t in_flight) {
  namespace flow = oneapi::tbb::flow;
  flow::graph graph;
  flow::input_node<const Job*> source(graph, feed);
  flow::limiter_node<const Job*> limiter(graph, in_flight);
  flow::function_node<const Job*, analysis::ClipRecord> process(graph, flow::unlimited, processor);
  flow::function_node<analysis::ClipRecord, flow::continue_msg> write(graph, flow::serial,
                                                                      [&writer](const analysis::ClipRecord& record) {
                                                                        writer.write(record);
                                                                        return flow::continue_msg();
                                                                      });
  flow::make_edge(source, limiter);
  flow::make_edge(limiter, process);
  flow::make_edge(process, write);
  flow::make_edge(write, limiter.decrementer());
  source.activate();
  graph.wait_for_all();
}

}  // namespace

Summary index_jobs(const std::vector<Job>& jobs, const IndexOptions& options, const std::string& key, RecordSink& sink,
                   const Annotator& annotate, const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  const int threads = resolve_threads(options.threads);
  const std::size_t in_flight =
      static_cast<std::size_t>(options.max_in_flight > 0 ? options.max_in_flight : 2 * threads);
  FeedState feed;
  RecordWriter writer(sink, options, progress, static_cast<int>(jobs.size()));
  oneapi::tbb::task_arena arena(threads);
  arena.execute(
      [&] { run_graph(JobFeed(jobs, cancel, feed), ClipProcessor(options, key, annotate), writer, in_flight); });
  return writer.finish(feed.cancelled);
}

}  // namespace mocapkf::batch
