#include "report/table3.hpp"

#include <algorithm>
#include <limits>

#include "keyframes/methods.hpp"

namespace mocapkf::report {

namespace {

bool has_methods(const analysis::ClipAnalysis& clip, const std::vector<std::string>& methods) {
  if (clip.methods.size() != methods.size()) return false;
  for (std::size_t i = 0; i < methods.size(); ++i)
    if (clip.methods[i].method != methods[i]) return false;
  return true;
}

}  // namespace

bool is_bound(std::string_view method) { return keyframes::find_method(method).role == keyframes::Role::Bound; }

ClipBest best_of_contenders(const std::vector<analysis::MethodResult>& methods) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  ClipBest best{inf, inf, inf};
  for (const analysis::MethodResult& m : methods) {
    if (is_bound(m.method)) continue;
    best.paper_error = std::min(best.paper_error, m.metrics.paper_error);
    best.pos_max_pct = std::min(best.pos_max_pct, m.metrics.pos_max_pct);
    best.pos_mean_pct = std::min(best.pos_mean_pct, m.metrics.pos_mean_pct);
  }
  return best;
}

CompareSummary summarise_methods(const std::vector<const analysis::ClipAnalysis*>& clips,
                                 const std::vector<std::string>& methods) {
  CompareSummary out;
  const std::size_t n = methods.size();
  for (const std::string& m : methods) out.methods.push_back(MethodTotals{.method = m, .bound = is_bound(m)});
  const std::size_t uniform = static_cast<std::size_t>(
      std::find(methods.begin(), methods.end(), keyframes::Uniform::info.id) - methods.begin());
  out.has_uniform = uniform < n;
  for (const analysis::ClipAnalysis* clip : clips) {
    if (!has_methods(*clip, methods)) continue;
    ++out.clips;
    const ClipBest best = best_of_contenders(clip->methods);
    for (std::size_t i = 0; i < n; ++i) {
      const eval::Metrics& e = clip->methods[i].metrics;
      MethodTotals& t = out.methods[i];
      t.mean_paper_error += e.paper_error;
      t.mean_pos_mean_pct += e.pos_mean_pct;
      t.mean_pos_max_pct += e.pos_max_pct;
      t.best_paper_error += !t.bound && e.paper_error == best.paper_error;
      t.best_pos_mean += !t.bound && e.pos_mean_pct == best.pos_mean_pct;
      if (out.has_uniform) {
        const eval::Metrics& u = clip->methods[uniform].metrics;
        t.le_uniform_paper += e.paper_error <= u.paper_error;
        t.le_uniform_mean += e.pos_mean_pct <= u.pos_mean_pct;
        t.le_uniform_max += e.pos_max_pct <= u.pos_max_pct;
      }
    }
  }
  if (out.clips > 0)
    for (MethodTotals& t : out.methods) {
      t.mean_paper_error /= out.clips;
      t.mean_pos_mean_pct /= out.clips;
      t.mean_pos_max_pct /= out.clips;
    }
  return out;
}

LibraryFigures library_figures(const std::vector<const analysis::ClipAnalysis*>& clips,
                               const std::vector<std::string>& methods) {
  LibraryFigures out;
  for (const std::string& m : methods) out.methods.push_back(LibraryTotals{.method = m});
  for (const analysis::ClipAnalysis* clip : clips) {
    if (!has_methods(*clip, methods) || methods.empty()) continue;
    if (!clip->methods.front().metrics.frames_within_1cm) {  // the unit is the clip's: no method has it
      ++out.unknown_unit;
      continue;
    }
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const eval::Metrics& e = clip->methods[i].metrics;
      LibraryTotals& t = out.methods[i];
      ++t.clips;
      t.frames += e.frames;
      t.keys += e.k;
      t.within_1cm += *e.frames_within_1cm;
      t.max_cm = std::max(t.max_cm, e.pos_max_cm);
      t.worst_p99_cm = std::max(t.worst_p99_cm, e.pos_p99_cm);
      t.p99_frames_cm += e.pos_p99_cm * e.frames;
    }
  }
  return out;
}

}  // namespace mocapkf::report
