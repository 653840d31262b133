#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "db/method_order.hpp"
#include "keyframes/methods.hpp"
#include "site/site.hpp"

namespace mocapkf::site {

std::string slug_of(const std::string& path) {
  std::string stem;
  for (char c : path) {
    const bool safe =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    stem.push_back(safe ? c : '_');
  }
  if (stem.size() > 80) stem = stem.substr(stem.size() - 80);
  std::uint32_t h = 2166136261u;  // FNV-1a of the exact path: distinct paths, distinct slugs
  for (char c : path) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  char hex[10];
  std::snprintf(hex, sizeof hex, "%08x", h);
  return stem + "-" + hex;
}

bool PlayerOptions::carries(const std::string& method) const {
  return !methods || std::find(methods->begin(), methods->end(), method) != methods->end();
}

std::vector<std::string> PlayerOptions::carried(const ClipPage& page) const {
  std::vector<std::string> out;
  for (const db::MethodStats& m : page.detail.clip.methods)
    if (carries(m.method)) out.push_back(m.method);
  return out;
}

bool PlayerOptions::full_for(const ClipPage& page) const {
  return other_curves && carried(page).size() == page.detail.clip.methods.size();
}

std::string default_player_method(const SiteModel& model) {
  for (const char* preferred : {"budget", "amplitude"})
    if (std::find(model.methods.begin(), model.methods.end(), preferred) != model.methods.end()) return preferred;
  return model.methods.empty() ? "" : model.methods.front();
}

PlayerOptions default_player(const SiteModel& model) {
  PlayerOptions player;
  const std::string method = default_player_method(model);
  player.methods = method.empty() ? std::vector<std::string>{} : std::vector<std::string>{method};
  return player;
}

namespace {

// What only a clip's page shows, left out of the model's copy (write_site reads it again).
void keep_library_parts(db::ClipDetail& d) {
  d.params_key = {};
  d.approximated_roles = {};
  for (db::MethodStats& m : d.clip.methods) {
    m.params = nullptr;
    m.frames = {};
  }
}

}  // namespace

SiteModel build_model(db::IndexReader& reader, const std::filesystem::path& db_path, const ModelOptions& options) {
  SiteModel model;
  model.db_path = db_path;
  model.summary = reader.summary();
  db::order_methods(model.summary);  // the panels', the CLI's and the table's one order
  model.failures = reader.failures();
  std::set<std::string> methods;
  const nlohmann::json no_run;
  reader.for_each_clip([&](db::ClipDetail& d) {
    ClipPage page;
    page.slug = slug_of(d.clip.path);
    const nlohmann::json* run = &no_run;
    if (d.run_id) {
      auto it = model.run_params.find(*d.run_id);
      if (it == model.run_params.end()) it = model.run_params.emplace(*d.run_id, reader.run_params(*d.run_id)).first;
      run = &it->second;
    }
    const source::Source found = source::locate(d, *run, options.library);
    page.source = found.file;
    page.asf = found.asf;
    page.source_state = found.state;
    for (const db::MethodStats& m : d.clip.methods) {
      methods.insert(m.method);
      const eval::Metrics& x = m.metrics;
      if (page.cm_per_unit == 0.0 && std::isfinite(x.pos_mean_cm) && x.pos_mean > 0)
        page.cm_per_unit = x.pos_mean_cm / x.pos_mean;
    }
    keep_library_parts(d);
    page.detail = std::move(d);
    model.clips.push_back(std::move(page));
  });
  model.methods.assign(methods.begin(), methods.end());
  // In the method table's order (methods it does not know last), as every table shows them.
  std::stable_sort(model.methods.begin(), model.methods.end(), [](const std::string& a, const std::string& b) {
    return keyframes::method_rank(a) < keyframes::method_rank(b);
  });
  return model;
}

}  // namespace mocapkf::site
