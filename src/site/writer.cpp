#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include "db/sqlite.hpp"
#include "eval/metrics_json.hpp"
#include "io/text_file.hpp"
#include "site/pages.hpp"
#include "site/playback.hpp"
#include "site/site.hpp"
#include "text/json_text.hpp"

namespace mocapkf::embedded {
std::string_view site_css();
std::string_view library_js();
std::string_view clip_js();
}  // namespace mocapkf::embedded

namespace mocapkf::site {

namespace fs = std::filesystem;

namespace {

// Bumped when what the pages or the playback data hold changes, so a re-run rewrites every
// page (the build's version and the embedded CSS/JS are part of every page's key too).
constexpr std::string_view kLayoutVersion = "5";
// A folder that has it is a site of ours: written before any page (so an interrupted first run
// still marks the folder as ours) and again, complete, at the end.
constexpr const char* kStateFile = "site-state.json";

// FNV-1a, 64 bit, over the bytes of what a page is made from: a re-run compares these keys
// with the state file and renders nothing for a clip whose inputs are the same.
class InputHash {
 public:
  InputHash& add(std::string_view s) {
    add_bytes(s.data(), s.size());
    return add_int(static_cast<std::int64_t>(s.size()));
  }
  InputHash& add_int(std::int64_t v) { return add_bytes(&v, sizeof v); }
  InputHash& add_double(double v) { return add_int(std::bit_cast<std::int64_t>(v)); }
  InputHash& add_opt(const std::optional<double>& v) { return v ? add_int(1).add_double(*v) : add_int(0); }
  template <class T>
  InputHash& add_vector(const std::vector<T>& v) {
    add_bytes(v.data(), v.size() * sizeof(T));
    return add_int(static_cast<std::int64_t>(v.size()));
  }
  std::string hex() const {
    char out[20];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h_));
    return out;
  }

 private:
  InputHash& add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    return *this;
  }
  std::uint64_t h_ = 1469598103934665603ull;
};

// Everything a clip page and its thumbnail show, except the playback outcome (added by the
// caller): the index rows of the clip, its assets, its source state and the site's method list.
std::string page_inputs_key(const ClipPage& page, const SiteModel& model, std::string_view build) {
  InputHash h;
  h.add(build).add(model.db_path.string()).add_int(static_cast<std::int64_t>(model.methods.size()));
  for (const std::string& m : model.methods) h.add(m);
  const db::ClipDetail& d = page.detail;
  const db::ClipRow& c = d.clip;
  h.add(page.slug).add(c.path).add(c.format).add(c.trial).add(c.description).add(c.motion_type).add_int(c.frames);
  h.add_double(c.fps).add_int(d.size).add_int(d.mtime_ns).add(d.asf_path).add(d.subject).add_int(d.joints);
  h.add_int(d.channels).add_double(d.height).add(d.length_unit).add_int(d.clip.first_frame).add_int(d.analysed_frames);
  h.add_int(d.clip.blend_frames.value_or(-1));
  h.add_double(d.explained_variance).add(d.params_key).add(d.indexed_at).add_int(d.run_id.value_or(-1));
  for (const std::string& r : d.approximated_roles) h.add(r);
  h.add(text::json_text(page.run_params)).add(to_string(page.source_state)).add_double(page.cm_per_unit);
  for (const db::MethodStats& m : c.methods) {
    const eval::Metrics& x = m.metrics;
    h.add(m.method)
        .add_int(x.k)
        .add_double(x.ratio_pct)
        .add_opt(eval::known(x.paper_error))
        .add_opt(eval::known(x.paper_rmse));
    for (const double v : {x.pos_mean, x.pos_max, x.pos_mean_pct, x.pos_max_pct, x.pos_mean_cm, x.pos_max_cm, x.pos_p99,
                           x.pos_p99_pct, x.pos_p99_cm})
      h.add_opt(eval::known(v));
    h.add_int(x.frames_within_1cm.value_or(-1)).add(text::json_text(m.params)).add_vector(m.frames);
  }
  if (const analysis::ClipAssets* a = page.assets) {
    h.add_int(1).add_vector(a->parents).add_vector(a->pose_frames).add_vector(a->poses).add_vector(a->curve_frames);
    h.add_vector(a->curve).add_vector(a->candidates);
  } else {
    h.add_int(0);
  }
  return h.hex();
}

std::string hash_hex(std::string_view a, std::string_view b = {}) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  for (std::string_view s : {a, std::string_view("\x1f"), b})
    for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

void write_file(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

bool same_content(const fs::path& path, std::string_view text) {
  std::error_code ec;
  if (fs::file_size(path, ec) != text.size() || ec) return false;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str() == text;
}

void write_if_changed(const fs::path& path, std::string_view text) {
  if (!same_content(path, text)) write_file(path, text);
}

// What the playback data depends on: the source file's identity, the sampling (the option and
// the step it gives the clip) and, for a player lighter than the full one, which of the clip's
// rebuilds it carries.
std::string playback_key(const ClipPage& page, const WriteOptions& options) {
  std::ostringstream k;
  k << kLayoutVersion << '|' << page.source.string() << '|' << page.detail.size << '|' << page.detail.mtime_ns << '|'
    << page.detail.indexed_at << '|' << options.playback_fps << "|step "
    << playback_step(page.detail.clip.fps, options.playback_fps);
  if (!options.player.full_for(page)) {
    k << "|player";
    for (const std::string& m : options.player.carried(page)) k << '|' << m;
    k << (options.player.other_curves ? "|both" : "|own");
  }
  return hash_hex(k.str());
}

nlohmann::json read_state(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json::object();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.value("layout", "") == kLayoutVersion ? j : nlohmann::json::object();
}

// The bytes of every clip's files on disk, by folder (clips, play, thumbs): files of other
// names there are not the site's.
std::map<std::string, std::uintmax_t> page_bytes(const SiteModel& model, const fs::path& out) {
  std::map<std::string, std::uintmax_t> parts{{"clips", 0}, {"play", 0}, {"thumbs", 0}};
  for (const ClipPage& page : model.clips)
    for (auto& [folder, ext] : {std::pair{"clips", ".html"}, std::pair{"play", ".js"}, std::pair{"thumbs", ".svg"}}) {
      std::error_code ec;
      const std::uintmax_t n = fs::file_size(out / folder / (page.slug + ext), ec);
      if (!ec) parts[folder] += n;
    }
  return parts;
}

struct PageResult {
  std::string inputs;     // page_inputs_key + the playback outcome
  std::string page_hash;  // of html + thumbnail
  std::string play_hash;  // playback_key when play/<slug>.js is current, else empty
  bool rendered = false;
  bool written = false;
  std::string error;
};

// What the last run recorded for each page (site-state.json), looked up by slug.
class PreviousState {
 public:
  explicit PreviousState(const nlohmann::json& state) : pages_(state.value("pages", nlohmann::json::object())) {}
  std::string entry(const std::string& slug, const char* field) const {
    const auto it = pages_.find(slug);
    return it != pages_.end() && it->is_object() ? it->value(field, "") : "";
  }
  const nlohmann::json& pages() const { return pages_; }

 private:
  nlohmann::json pages_;
};

void write_assets(const fs::path& out) {
  for (const char* sub : {"", "assets", "data", "clips", "thumbs", "play"}) {
    std::error_code ec;
    fs::create_directories(out / sub, ec);
    if (ec) throw std::runtime_error((out / sub).string() + ": cannot create folder: " + ec.message());
  }
  write_if_changed(out / "assets" / "site.css", embedded::site_css());
  write_if_changed(out / "assets" / "library.js", embedded::library_js());
  write_if_changed(out / "assets" / "clip.js", embedded::clip_js());
}

// What every page is built with: the layout, the version and the embedded CSS/JS.
std::string build_key() {
  return hash_hex(std::string(kLayoutVersion) + "|" + MOCAPKF_VERSION + "|" + std::string(embedded::site_css()) +
                      std::string(embedded::library_js()),
                  embedded::clip_js());
}

// One clip's page, thumbnail and playback data, each written only when its inputs changed.
PageResult write_page(const ClipPage& page, const SiteModel& model, const fs::path& out, const WriteOptions& options,
                      const PreviousState& previous, const std::string& build) {
  PageResult r;
  const fs::path html_path = out / "clips" / (page.slug + ".html");
  const fs::path thumb_path = out / "thumbs" / (page.slug + ".svg");
  const fs::path play_path = out / "play" / (page.slug + ".js");
  std::error_code ec;
  bool playable = false;
  std::string note;
  std::optional<report::Camera> camera_cache;  // from every stored pose: only when something is drawn
  auto camera = [&] { return camera_cache ? *camera_cache : *(camera_cache = clip_camera(page)); };
  if (page.source_state == SourceState::Available) {
    const std::string key = playback_key(page, options);
    if (previous.entry(page.slug, "play") == key && fs::exists(play_path, ec)) {
      playable = true;
    } else {
      try {
        write_file(play_path, playback_js(page, options.playback_fps, camera(), options.player));
        playable = true;
      } catch (const std::exception& e) {
        r.error = page.detail.clip.path + ": " + e.what();
        note = std::string("the source file could not be read (") + e.what() + ")";
      }
    }
    if (playable) r.play_hash = key;
  } else if (page.source_state == SourceState::Missing) {
    note = page.source.empty() ? "the index records no library folder (use --library DIR)"
                               : "the source file " + page.source.string() + " is not there (use --library DIR)";
  } else {
    note = "the source file changed since it was indexed";
  }
  if (!playable) fs::remove(play_path, ec);
  // Decided from the inputs: the same index rows, assets, source state and playback as last
  // time, and the files still there, means the same page, so nothing is rendered.
  r.inputs = hash_hex(page_inputs_key(page, model, build), playable ? r.play_hash : "no playback: " + note);
  if (previous.entry(page.slug, "inputs") == r.inputs && fs::exists(html_path, ec) && fs::exists(thumb_path, ec)) {
    r.page_hash = previous.entry(page.slug, "page");
    return r;
  }
  r.rendered = true;
  const std::string html = clip_page_html(page, model, playable, note, options.player);
  const std::string thumb = thumbnail_svg(page, model);
  r.page_hash = hash_hex(html, thumb);
  if (previous.entry(page.slug, "page") == r.page_hash && fs::exists(html_path, ec) && fs::exists(thumb_path, ec))
    return r;
  write_file(html_path, html);
  write_file(thumb_path, thumb);
  r.written = true;
  return r;
}

// write_page for every clip, on `threads` workers; the first write failure is thrown after all
// ran. The clips' whole details and assets are read a batch of clips at a time by one serial
// stage (the reader is single-threaded) while the other workers render the batches read before,
// and each batch is dropped once its pages are written: at most a few batches are in memory,
// whatever the library's size.
std::vector<PageResult> write_pages(const SiteModel& model, db::IndexReader& reader, const fs::path& out,
                                    const WriteOptions& options, const PreviousState& previous) {
  const std::string build = build_key();
  std::vector<PageResult> results(model.clips.size());
  const int threads = options.threads > 0 ? options.threads : oneapi::tbb::this_task_arena::max_concurrency();
  const std::size_t batch = static_cast<std::size_t>(std::max(1, options.batch));
  struct Batch {
    std::size_t begin = 0, end = 0;       // model.clips[begin, end)
    std::vector<db::ClipDetail> details;  // in the order of the clips
    std::map<std::int64_t, analysis::ClipAssets> assets;
  };
  std::size_t next = 0;
  std::mutex failure_mutex;
  std::string first_failure;
  auto read = [&](oneapi::tbb::flow_control& control) -> std::shared_ptr<Batch> {
    if (next >= model.clips.size()) {
      control.stop();
      return nullptr;
    }
    auto b = std::make_shared<Batch>();
    b->begin = next;
    b->end = next = std::min(model.clips.size(), next + batch);
    std::vector<std::int64_t> ids;
    for (std::size_t i = b->begin; i < b->end; ++i) {
      const ClipPage& page = model.clips[i];
      ids.push_back(page.detail.clip.id);
      // The source files whose playback will be made: the kernel reads them while the workers
      // render the batches before (a first run from a cold cache waited for the disk).
      if (page.source_state == SourceState::Available &&
          previous.entry(page.slug, "play") != playback_key(page, options)) {
        io::prefetch_file(page.source);
        if (!page.asf.empty()) io::prefetch_file(page.asf);
      }
    }
    b->details = reader.clips_of(ids);
    b->assets = reader.assets_of(ids);
    if (b->details.size() != ids.size())
      throw db::DbError(model.db_path.string() + ": clips left the index while the site was written");
    return b;
  };
  auto render = [&](const std::shared_ptr<Batch>& b) {
    for (std::size_t i = b->begin; i < b->end; ++i) {
      ClipPage page = model.clips[i];
      page.detail = std::move(b->details[i - b->begin]);
      if (page.detail.run_id)
        if (const auto run = model.run_params.find(*page.detail.run_id); run != model.run_params.end())
          page.run_params = run->second;
      const auto a = b->assets.find(page.detail.clip.id);
      page.assets = a == b->assets.end() ? nullptr : &a->second;
      try {
        results[i] = write_page(page, model, out, options, previous, build);
      } catch (const std::exception& e) {  // a write failure: reported after the loop
        std::lock_guard lock(failure_mutex);
        if (first_failure.empty()) first_failure = e.what();
      }
    }
  };
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    oneapi::tbb::parallel_pipeline(
        static_cast<std::size_t>(2 * threads),
        oneapi::tbb::make_filter<void, std::shared_ptr<Batch>>(oneapi::tbb::filter_mode::serial_in_order, read) &
            oneapi::tbb::make_filter<std::shared_ptr<Batch>, void>(oneapi::tbb::filter_mode::parallel, render));
  });
  if (!first_failure.empty()) throw std::runtime_error(first_failure);
  return results;
}

// The new state and the report's page counts, from every page's result.
nlohmann::json tally(const SiteModel& model, const std::vector<PageResult>& results, WriteReport& report) {
  nlohmann::json state{{"layout", kLayoutVersion}, {"pages", nlohmann::json::object()}};
  for (std::size_t i = 0; i < model.clips.size(); ++i) {
    const PageResult& r = results[i];
    state["pages"][model.clips[i].slug] = {{"inputs", r.inputs}, {"page", r.page_hash}, {"play", r.play_hash}};
    ++report.pages;
    if (r.rendered) ++report.rendered;
    if (r.written)
      ++report.written;
    else
      ++report.unchanged;
    if (!r.play_hash.empty()) ++report.playable;
    if (!r.error.empty()) report.playback_errors.push_back(r.error);
  }
  return state;
}

// Pages of clips that left the index (only files the last run recorded as its own).
int remove_departed(const fs::path& out, const PreviousState& previous, const nlohmann::json& state) {
  int removed = 0;
  for (const auto& [slug, entry] : previous.pages().items()) {
    if (state["pages"].contains(slug)) continue;
    std::error_code ec;
    fs::remove(out / "clips" / (slug + ".html"), ec);
    fs::remove(out / "thumbs" / (slug + ".svg"), ec);
    fs::remove(out / "play" / (slug + ".js"), ec);
    ++removed;
  }
  return removed;
}

}  // namespace

std::string folder_refusal(const SiteModel& model, const fs::path& out, bool force) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return "";
  if (!fs::is_directory(out, ec)) return out.string() + " is not a folder";
  if (fs::is_empty(out, ec) || fs::exists(out / kStateFile, ec)) return "";
  if (!force)
    return out.string() + " holds files that are not a mocapkf site (it has no " + kStateFile +
           "); choose another folder, or pass --force to write the site beside them";
  std::vector<fs::path> ours = {out / "index.html", out / "data" / "library.js", out / "data" / "bytes.js"};
  for (const char* asset : {"site.css", "library.js", "clip.js"}) ours.push_back(out / "assets" / asset);
  for (const ClipPage& page : model.clips) {
    ours.push_back(out / "clips" / (page.slug + ".html"));
    ours.push_back(out / "thumbs" / (page.slug + ".svg"));
    ours.push_back(out / "play" / (page.slug + ".js"));
  }
  std::size_t taken = 0;
  const fs::path* first = nullptr;
  for (const fs::path& p : ours)
    if (fs::exists(fs::symlink_status(p, ec))) {
      ++taken;
      if (!first) first = &p;
    }
  if (!first) return "";
  return out.string() + " is not a mocapkf site and already holds " + first->string() +
         (taken > 1 ? " (and " + std::to_string(taken - 1) + " more of the site's file names)" : "") +
         ", which the site would replace; choose another folder";
}

WriteReport write_site(const SiteModel& model, db::IndexReader& reader, const fs::path& out,
                       const WriteOptions& options) {
  if (const std::string refusal = folder_refusal(model, out, options.force); !refusal.empty())
    throw FolderRefused(refusal);
  write_assets(out);
  const fs::path state_file = out / kStateFile;
  const PreviousState previous(read_state(state_file));
  std::error_code ec;
  if (!fs::exists(state_file, ec))
    write_file(state_file,
               text::json_text(nlohmann::json{{"layout", kLayoutVersion}, {"pages", nlohmann::json::object()}}));
  const std::vector<PageResult> results = write_pages(model, reader, out, options, previous);
  WriteReport report;
  const nlohmann::json state = tally(model, results, report);
  report.removed = remove_departed(out, previous, state);
  const std::string state_text = text::json_text(state);
  const std::string index_html = library_page_html(model);
  report.parts = page_bytes(model, out);
  report.parts["assets"] = embedded::site_css().size() + embedded::library_js().size() + embedded::clip_js().size();
  report.parts["index.html"] = index_html.size();
  report.parts["site-state.json"] = state_text.size();
  const std::string data = library_data_js(model);
  // bytes.js counts itself in "data": rendered until the size it states is its own and
  // library.js's (the digits settle in a step or two).
  report.parts["data"] = data.size();
  std::string bytes = site_bytes_js(report.parts);
  for (int i = 0; i < 4 && data.size() + bytes.size() != report.parts["data"]; ++i) {
    report.parts["data"] = data.size() + bytes.size();
    bytes = site_bytes_js(report.parts);
  }
  write_if_changed(out / "data" / "library.js", data);
  write_if_changed(out / "data" / "bytes.js", bytes);
  write_if_changed(out / "index.html", index_html);
  write_file(state_file, state_text);
  for (const auto& [part, bytes] : report.parts) report.bytes += bytes;
  return report;
}

}  // namespace mocapkf::site
