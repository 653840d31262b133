#pragma once
// The site's pages and data files as strings (site/ internal; write_site puts them on disk).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "report/svg.hpp"
#include "site/site.hpp"

namespace mocapkf::site {

// The stored poses of a clip at a method's key frames (file frame labels), in skeleton heights.
std::vector<report::Pose> method_poses(const ClipPage& page, const std::vector<int>& keyframes);
// The one camera of a clip: from every stored pose.
report::Camera clip_camera(const ClipPage& page);

// clips/<slug>.html. `playable`: playback data was written to play/<slug>.js, carrying what
// `player` says (the player's menus offer that and the page says what it leaves out).
std::string clip_page_html(const ClipPage& page, const SiteModel& model, bool playable, const std::string& play_note,
                           const PlayerOptions& player = {});
// thumbs/<slug>.svg: a few of the paper's (or the first) method's key poses, small.
std::string thumbnail_svg(const ClipPage& page, const SiteModel& model);
// data/library.js: every clip row, the summary and the failures, as `window.MKF_LIBRARY = {...}`.
std::string library_data_js(const SiteModel& model);
// data/bytes.js: the site's bytes by part (WriteReport::parts), as `window.MKF_BYTES = {...}`, for
// the library page's footer. A file of its own, so library.js depends on the index alone.
std::string site_bytes_js(const std::map<std::string, std::uintmax_t>& parts);
// index.html
std::string library_page_html(const SiteModel& model);

// "&", "<", ">", '"' escaped for HTML text and attributes.
std::string html_escape(const std::string& text);

}  // namespace mocapkf::site
