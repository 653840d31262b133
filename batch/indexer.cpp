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

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

db::ClipMeta meta_of(const Job& job) {
  db::ClipMeta meta;
  meta.path = job.relative;
  meta.size = job.size;
  meta.mtime_ns = job.mtime_ns;
  meta.format = std::string(motion::to_string(io::format_of(job.file)));
  meta.asf_path = job.asf_relative;
  return meta;
}

}  // namespace

std::string params_key(const analysis::AnalysisOptions& options) {
  const keyframes::SelectorParams& p = options.params;
  nlohmann::json key;
  key["methods"] = options.methods;
  key["k"] = p.k ? nlohmann::json(*p.k) : nlohmann::json(nullptr);
  key["budget"] = p.budget ? nlohmann::json(*p.budget) : nlohmann::json(nullptr);
  key["tau"] = p.tau;
  key["s"] = p.s;
  key["min_gap_s"] = p.min_gap_s;
  key["saliency_sigmas_s"] = p.saliency_sigmas_s;
  key["max_segment"] = p.max_segment;
  key["interp"] = std::string(eval::to_string(p.interpolation));
  key["lowess_span_fraction"] = options.curve.lowess_span_fraction;
  key["lowess_min_span"] = options.curve.lowess_min_span;
  key["keep_tpose"] = options.keep_tpose;
  return key.dump();  // nlohmann::json objects keep keys sorted: the dump is canonical
}

db::ClipRecord process_job(const Job& job, const analysis::AnalysisOptions& options,
                           const std::string& key, const Annotator& annotate, const io::ReadLimits& limits) {
  db::ClipRecord record;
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
    if (!file_fingerprint(job.file, size, mtime)) throw std::runtime_error(job.relative + ": file vanished before it was read");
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
    if (message.rfind(job.file.string(), 0) == 0) message = job.relative + message.substr(job.file.string().size());
    else if (message.rfind(job.relative, 0) != 0) message = job.relative + ": " + message;
    record.error = std::move(message);
    record.analysis.reset();
  } catch (...) {
    record.error = job.relative + ": failed with an exception that is not a std::exception";
    record.analysis.reset();
  }
  return record;
}

Summary run_index(const std::vector<Job>& jobs, const IndexOptions& options, const std::string& key,
                  RecordSink& sink, const Annotator& annotate, const ProgressCallback& progress,
                  const std::atomic<bool>* cancel) {
  namespace flow = oneapi::tbb::flow;
  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(oneapi::tbb::info::default_concurrency());
  const std::size_t in_flight =
      static_cast<std::size_t>(options.max_in_flight > 0 ? options.max_in_flight : 2 * threads);

  Summary summary;
  Progress state;
  state.total = static_cast<int>(jobs.size());
  const Clock::time_point start = Clock::now();
  Clock::time_point last_commit = start;
  Clock::time_point last_progress = start;
  int uncommitted = 0;

  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    flow::graph graph;
    std::size_t next = 0;
    flow::input_node<const Job*> source(graph, [&](oneapi::tbb::flow_control& control) -> const Job* {
      if (next >= jobs.size() || (cancel && cancel->load(std::memory_order_relaxed))) {
        if (next < jobs.size()) summary.cancelled = true;
        control.stop();
        return nullptr;
      }
      return &jobs[next++];
    });
    flow::limiter_node<const Job*> limiter(graph, in_flight);
    flow::function_node<const Job*, db::ClipRecord> worker(
        graph, flow::unlimited, [&](const Job* job) { return process_job(*job, options.analysis, key, annotate, options.limits); });
    flow::function_node<db::ClipRecord, flow::continue_msg> writer(
        graph, flow::serial, [&](const db::ClipRecord& record) {
          const Clock::time_point before = Clock::now();
          sink.write(record);
          ++uncommitted;
          if (uncommitted >= options.commit_every ||
              std::chrono::duration<double>(before - last_commit).count() >= options.commit_seconds) {
            sink.commit();
            uncommitted = 0;
            last_commit = Clock::now();
          }
          const Clock::time_point after = Clock::now();
          summary.sink_busy_s += std::chrono::duration<double>(after - before).count();

          ++state.done;
          if (record.error) {
            ++state.failed;
          } else if (record.analysis) {
            state.frames += record.analysis->file_frames;
          }
          if (progress && std::chrono::duration<double>(after - last_progress).count() >= 0.1) {
            state.elapsed_s = seconds_since(start);
            progress(state);
            last_progress = after;
          }
          return flow::continue_msg();
        });
    flow::make_edge(source, limiter);
    flow::make_edge(limiter, worker);
    flow::make_edge(worker, writer);
    flow::make_edge(writer, limiter.decrementer());
    source.activate();
    graph.wait_for_all();
  });

  const Clock::time_point before_commit = Clock::now();
  sink.commit();
  summary.sink_busy_s += seconds_since(before_commit);
  summary.indexed = state.done - state.failed;
  summary.failed = state.failed;
  summary.frames = state.frames;
  summary.seconds = seconds_since(start);
  state.elapsed_s = summary.seconds;
  if (progress) progress(state);
  return summary;
}

}  // namespace mocapkf::batch
