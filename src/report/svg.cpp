#include "report/svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "motion/fk.hpp"

namespace mocapkf::report {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// "Nice" tick step (1, 2 or 5 × 10^n) giving about `count` ticks over `span`.
double nice_step(double span, int count) {
  if (!(span > 0)) return 1.0;
  const double raw = span / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / magnitude;
  return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * magnitude;
}

// Fixed-point text of v (to_chars: a browse site formats millions of these; a stream per
// number took most of its time).
std::string num(double v, int precision = 1) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, precision);
  return ec == std::errc() ? std::string(buffer, end) : std::string("0");
}

// Integer tenths as the shortest decimal text ("12.3", "12", "-0.5").
void append_tenths(std::string& out, long tenths) {
  if (tenths < 0) out.push_back('-'), tenths = -tenths;
  char buffer[24];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, tenths / 10);
  out.append(buffer, end);
  if (tenths % 10 != 0) out.push_back('.'), out.push_back(static_cast<char>('0' + tenths % 10));
}

// A plot panel: maps frame index and value to pixels.
struct Panel {
  double left, top, width, height;
  double x0, x1, y0, y1;
  double x(double frame) const { return left + (frame - x0) / (x1 - x0) * width; }
  double y(double value) const { return top + height - (value - y0) / (y1 - y0) * height; }
};

void polyline(std::ostringstream& svg, const Panel& p, const std::vector<int>& frames,
              const std::vector<double>& values, const std::string& style) {
  svg << "<polyline fill=\"none\" " << style << " points=\"";
  for (std::size_t t = 0; t < values.size() && t < frames.size(); ++t)
    svg << num(p.x(frames[t])) << ',' << num(p.y(values[t])) << ' ';
  svg << "\"/>\n";
}

void polyline(std::ostringstream& svg, const Panel& p, const Eigen::VectorXd& values, const std::string& style) {
  svg << "<polyline fill=\"none\" " << style << " points=\"";
  for (Eigen::Index t = 0; t < values.size(); ++t)
    svg << num(p.x(static_cast<double>(t))) << ',' << num(p.y(values[t])) << ' ';
  svg << "\"/>\n";
}

// The curve's value at frame f, linear between samples.
double value_at(const std::vector<int>& frames, const std::vector<double>& values, int f) {
  if (frames.empty()) return 0.0;
  const auto it = std::lower_bound(frames.begin(), frames.end(), f);
  if (it == frames.begin()) return values.front();
  if (it == frames.end()) return values.back();
  const std::size_t i = static_cast<std::size_t>(it - frames.begin());
  if (*it == f) return values[i];
  const double w = static_cast<double>(f - frames[i - 1]) / (frames[i] - frames[i - 1]);
  return values[i - 1] * (1 - w) + values[i] * w;
}

std::string svg_open(double width, double height, bool standalone, const std::string& css_class) {
  std::ostringstream svg;
  if (standalone) svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width, 0) << "\" height=\"" << num(height, 0)
      << "\" viewBox=\"0 0 " << num(width, 0) << ' ' << num(height, 0) << "\"";
  if (!css_class.empty()) svg << " class=\"" << css_class << "\"";
  svg << " font-family=\"system-ui, -apple-system, 'Segoe UI', sans-serif\">\n";
  if (standalone) svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return svg.str();
}

void axes(std::ostringstream& svg, const Panel& p, double frame_time, bool x_labels, bool y_labels, int first_frame) {
  svg << "<rect x=\"" << num(p.left) << "\" y=\"" << num(p.top) << "\" width=\"" << num(p.width) << "\" height=\""
      << num(p.height) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double xs = nice_step(p.x1 - p.x0, 10);
  for (double f = std::ceil(p.x0 / xs) * xs; f <= p.x1 + 1e-9; f += xs) {
    svg << "<line x1=\"" << num(p.x(f)) << "\" y1=\"" << num(p.top + p.height) << "\" x2=\"" << num(p.x(f))
        << "\" y2=\"" << num(p.top + p.height + 4) << "\" stroke=\"#444\"/>\n";
    if (x_labels)
      svg << "<text x=\"" << num(p.x(f)) << "\" y=\"" << num(p.top + p.height + 16)
          << "\" text-anchor=\"middle\" font-size=\"11\">" << static_cast<long>(std::lround(f)) + first_frame
          << "</text>\n";
  }
  if (x_labels && frame_time > 0)
    svg << "<text x=\"" << num(p.left + p.width / 2) << "\" y=\"" << num(p.top + p.height + 32)
        << "\" text-anchor=\"middle\" font-size=\"12\">" << (first_frame > 0 ? "file frame (" : "frame (")
        << num(1.0 / frame_time, 0) << " fps; " << num((p.x1 - p.x0) * frame_time, 2) << " s)</text>\n";
  const double ys = nice_step(p.y1 - p.y0, 5);
  for (double v = std::ceil(p.y0 / ys) * ys; v <= p.y1 + 1e-12; v += ys) {
    svg << "<line x1=\"" << num(p.left - 4) << "\" y1=\"" << num(p.y(v)) << "\" x2=\"" << num(p.left) << "\" y2=\""
        << num(p.y(v)) << "\" stroke=\"#444\"/>\n";
    if (y_labels)
      svg << "<text x=\"" << num(p.left - 7) << "\" y=\"" << num(p.y(v) + 4)
          << "\" text-anchor=\"end\" font-size=\"11\">" << num(v, ys < 0.1 ? 2 : 1) << "</text>\n";
  }
}

void asterisk(std::ostringstream& svg, double x, double y, double r, const std::string& colour) {
  svg << "<path d=\"";
  for (int i = 0; i < 3; ++i) {
    const double a = i * 3.14159265358979 / 3 + 3.14159265358979 / 2;
    svg << "M" << num(x - r * std::cos(a)) << ',' << num(y - r * std::sin(a)) << 'L' << num(x + r * std::cos(a)) << ','
        << num(y + r * std::sin(a));
  }
  svg << "\" stroke=\"" << colour << "\" stroke-width=\"1.8\"/>\n";
}

std::pair<double, double> padded_range(const std::vector<double>& a, const std::vector<double>& b) {
  double lo = a.empty() ? 0.0 : *std::min_element(a.begin(), a.end());
  double hi = a.empty() ? 1.0 : *std::max_element(a.begin(), a.end());
  if (!b.empty())
    lo = std::min(lo, *std::min_element(b.begin(), b.end())), hi = std::max(hi, *std::max_element(b.begin(), b.end()));
  if (!(hi > lo)) lo -= 1, hi += 1;
  const double pad = 0.06 * (hi - lo);
  return {lo - pad, hi + pad};
}

const char* const kDistanceNames[9] = {"d1 left leg bend", "d2 right leg bend", "d3 feet apart",
                                       "d4 left arm bend", "d5 right arm bend", "d6 bending down",
                                       "d7 head nod",      "d8 left arm swing", "d9 right arm swing"};

}  // namespace

std::string feature_curve_svg(const CurveData& c, const std::vector<KeyMarks>& marks, double frame_time,
                              const CurvePlotOptions& options) {
  if (c.smoothed.size() < 2 || c.frames.size() != c.smoothed.size())
    throw std::invalid_argument("feature_curve_svg needs at least two curve samples, one per frame given");
  const double last = std::max(1.0, static_cast<double>(c.frames.back()));
  const double width = options.width;
  const double main_h = 300;
  const double strip_h = 54;
  const int strips = options.with_distances && c.distances.rows() == 9 ? 9 : 0;
  const int rows = marks.size() > 1 ? static_cast<int>(marks.size()) : 0;
  const double row_h = 16;
  const double rows_top = 60 + main_h + 44;
  const double height = rows_top + (rows ? rows * row_h + 14 : 0) + strips * (strip_h + 8) + 20;

  std::ostringstream svg;
  svg << svg_open(width, height, options.standalone, "curve");
  const std::string primary = marks.empty() ? "" : marks.front().method;
  const std::size_t k = marks.empty() ? 0 : marks.front().frames.size();
  if (!options.title.empty())
    svg << "<text x=\"" << num(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
        << xml_escape(options.title) << "</text>\n";
  svg << "<text x=\"" << num(width / 2) << "\" y=\"44\" text-anchor=\"middle\" font-size=\"12\" fill=\"#555\">";
  if (!primary.empty())
    svg << xml_escape(primary) << ": " << k << " key frames of " << c.analysed_frames << " ("
        << num(c.analysed_frames > 0 ? 100.0 * static_cast<double>(k) / c.analysed_frames : 0.0, 2) << " %), ";
  svg << c.candidates.size() << " candidates; PC1 explains " << num(100 * c.explained_variance, 1) << " %</text>\n";

  Panel p{70, 60, width - 100, main_h, 0, last, 0, 1};
  std::tie(p.y0, p.y1) = padded_range(c.smoothed, c.projected);
  axes(svg, p, frame_time, true, true, options.first_frame);
  svg << "<text x=\"18\" y=\"" << num(p.top + p.height / 2) << "\" font-size=\"12\" transform=\"rotate(-90 18 "
      << num(p.top + p.height / 2) << ")\" text-anchor=\"middle\">feature curve c(t)</text>\n";
  if (c.projected.size() == c.smoothed.size())
    polyline(svg, p, c.frames, c.projected, "stroke=\"#bbb\" stroke-width=\"1\"");
  polyline(svg, p, c.frames, c.smoothed, "stroke=\"#1f77b4\" stroke-width=\"1.8\"");
  for (int f : c.candidates)
    svg << "<circle class=\"candidate\" cx=\"" << num(p.x(f)) << "\" cy=\""
        << num(p.y(value_at(c.frames, c.smoothed, f)))
        << "\" r=\"5\" fill=\"none\" stroke=\"#1f3fb4\" stroke-width=\"1.4\"/>\n";
  const std::string key_colour = primary.empty() ? "#d62728" : method_colour(primary);
  if (!marks.empty())
    for (int f : marks.front().frames) asterisk(svg, p.x(f), p.y(value_at(c.frames, c.smoothed, f)), 6, key_colour);

  // Legend, top right inside the panel.
  const double lx = p.left + p.width - 190, ly = p.top + 12;
  svg << "<rect x=\"" << num(lx - 8) << "\" y=\"" << num(ly - 4)
      << "\" width=\"190\" height=\"74\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n"
      << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly + 8) << "\" x2=\"" << num(lx + 22) << "\" y2=\""
      << num(ly + 8) << "\" stroke=\"#1f77b4\" stroke-width=\"1.8\"/><text x=\"" << num(lx + 30) << "\" y=\""
      << num(ly + 12) << "\" font-size=\"12\">Lowess-smoothed curve</text>\n";
  if (c.projected.size() == c.smoothed.size())
    svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly + 24) << "\" x2=\"" << num(lx + 22) << "\" y2=\""
        << num(ly + 24) << "\" stroke=\"#bbb\"/><text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 28)
        << "\" font-size=\"12\">PCA curve</text>\n";
  svg << "<circle cx=\"" << num(lx + 11) << "\" cy=\"" << num(ly + 40)
      << "\" r=\"5\" fill=\"none\" stroke=\"#1f3fb4\"/><text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 44)
      << "\" font-size=\"12\">candidates (extrema)</text>\n";
  asterisk(svg, lx + 11, ly + 56, 6, key_colour);
  svg << "<text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 60) << "\" font-size=\"12\">key frames"
      << (primary.empty() ? "" : " (" + xml_escape(primary) + ")") << "</text>\n";

  // One tick row per method: where each method put its key frames, on the same time axis.
  for (int r = 0; r < rows; ++r) {
    const KeyMarks& m = marks[static_cast<std::size_t>(r)];
    const double y = rows_top + r * row_h;
    const std::string colour = method_colour(m.method);
    svg << "<text x=\"" << num(p.left - 7) << "\" y=\"" << num(y + 11)
        << "\" text-anchor=\"end\" font-size=\"11\" fill=\"" << colour << "\">" << xml_escape(m.method)
        << "</text>\n<line x1=\"" << num(p.left) << "\" y1=\"" << num(y + 7) << "\" x2=\"" << num(p.left + p.width)
        << "\" y2=\"" << num(y + 7) << "\" stroke=\"#eee\"/>\n<path class=\"ticks\" d=\"";
    for (int f : m.frames) svg << 'M' << num(p.x(f)) << ',' << num(y + 1) << "v12";
    svg << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
  }

  const double strips_top = rows_top + (rows ? rows * row_h + 14 : 0);
  for (int i = 0; i < strips; ++i) {
    Panel s{70, strips_top + i * (strip_h + 8), width - 100, strip_h, 0, last, 0, 1};
    const Eigen::VectorXd row = c.distances.row(i).transpose();
    const std::vector<double> values(row.data(), row.data() + row.size());
    std::tie(s.y0, s.y1) = padded_range(values, {});
    axes(svg, s, frame_time, i == strips - 1, false, options.first_frame);
    polyline(svg, s, row, "stroke=\"#2ca02c\" stroke-width=\"1.2\"");
    if (!marks.empty())
      for (int f : marks.front().frames)
        svg << "<line x1=\"" << num(s.x(f)) << "\" y1=\"" << num(s.top) << "\" x2=\"" << num(s.x(f)) << "\" y2=\""
            << num(s.top + s.height) << "\" stroke=\"" << key_colour << "\" stroke-opacity=\"0.25\"/>\n";
    svg << "<text x=\"" << num(s.left + 6) << "\" y=\"" << num(s.top + 14) << "\" font-size=\"11\" fill=\"#333\">"
        << kDistanceNames[i] << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string feature_curve_svg(const analysis::ClipAnalysis& a, std::size_t method, double frame_time,
                              const CurvePlotOptions& options) {
  const features::FeatureCurve& fc = a.curve;
  if (fc.smoothed.size() < 2) throw std::invalid_argument("feature_curve_svg needs an analysis made with keep_curve");
  if (method >= a.methods.size()) throw std::invalid_argument("feature_curve_svg: no such method");
  CurveData c;
  for (Eigen::Index t = 0; t < fc.smoothed.size(); ++t) {
    c.frames.push_back(static_cast<int>(t));
    c.smoothed.push_back(fc.smoothed[t]);
    if (fc.projected.size() == fc.smoothed.size()) c.projected.push_back(fc.projected[t]);
  }
  c.candidates = fc.candidates;
  c.distances = fc.distances;
  c.analysed_frames = a.frames;
  c.explained_variance = a.explained_variance;
  return feature_curve_svg(c, {KeyMarks{a.methods[method].method, a.methods[method].keyframes}}, frame_time, options);
}

Camera side_camera(const std::vector<Pose>& poses) {
  // 2 × 2 covariance of horizontal positions: of the roots across poses, or (root standing
  // still) of every joint around its pose's root.
  auto spread = [&](bool roots) {
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int n = 0;
    for (const Pose& p : poses) {
      const std::size_t joints = p.xyz.size() / 3;
      for (std::size_t j = 0; j < (roots ? std::min<std::size_t>(1, joints) : joints); ++j) {
        const Eigen::Vector2d v(p.xyz[3 * j] - (roots ? 0.0 : p.xyz[0]), p.xyz[3 * j + 2] - (roots ? 0.0 : p.xyz[2]));
        mean += v, cov += v * v.transpose(), ++n;
      }
    }
    if (n == 0) return Eigen::Matrix2d(Eigen::Matrix2d::Zero());
    mean /= n;
    return Eigen::Matrix2d(cov / n - mean * mean.transpose());
  };
  Eigen::Matrix2d cov = spread(true);
  if (cov.trace() < 0.15 * 0.15) cov = spread(false);  // the root moved less than ~0.15 heights
  if (!(cov.trace() > 1e-12)) return Camera{};
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d axis = eig.eigenvectors().col(1);  // largest eigenvalue last
  // Fix the sign so the clip runs left to right (from the first pose's root to the last's).
  if (poses.size() > 1) {
    const double dx = poses.back().xyz[0] - poses.front().xyz[0], dz = poses.back().xyz[2] - poses.front().xyz[2];
    if (axis[0] * dx + axis[1] * dz < 0) axis = -axis;
  } else if (axis[0] < 0) {
    axis = -axis;
  }
  return Camera{axis[0], axis[1]};
}

namespace {

// A figure's bones as path data: one "l" (relative line) per bone, walking down the skeleton so
// that a chain of bones is one run of "l"s and only a branch starts with "M". Coordinates are
// rounded to 0.1 px first and the steps taken between rounded points, so nothing accumulates.
template <class FX, class FY>
std::string figure_path(const std::vector<int>& parents, const std::vector<std::vector<std::size_t>>& children,
                        const FX& X, const FY& Y) {
  std::string d;
  const std::size_t joints = parents.size();
  std::vector<long> tx(joints), ty(joints);
  for (std::size_t j = 0; j < joints; ++j) tx[j] = std::lround(X(j) * 10), ty[j] = std::lround(Y(j) * 10);
  auto move_to = [&](std::size_t j) {
    d.push_back('M'), append_tenths(d, tx[j]), d.push_back(','), append_tenths(d, ty[j]);
  };
  // Depth first; `pen_at_j`: the last point drawn is j, so its first bone needs no "M".
  auto draw = [&](auto&& self, std::size_t j, bool pen_at_j) -> void {
    for (std::size_t c : children[j]) {
      if (!pen_at_j) move_to(j);
      d.push_back('l'), append_tenths(d, tx[c] - tx[j]), d.push_back(','), append_tenths(d, ty[c] - ty[j]);
      self(self, c, true);
      pen_at_j = false;
    }
  };
  for (std::size_t j = 0; j < joints; ++j)
    if (parents[j] < 0) draw(draw, j, false);
  return d;
}

}  // namespace

std::string key_poses_svg(const std::vector<int>& parents, const std::vector<Pose>& poses, const Camera& camera,
                          const PoseStripOptions& o) {
  const std::size_t joints = parents.size();
  std::vector<std::vector<std::size_t>> children(joints);
  for (std::size_t j = 0; j < joints; ++j)
    if (parents[j] >= 0 && static_cast<std::size_t>(parents[j]) < joints)
      children[static_cast<std::size_t>(parents[j])].push_back(j);
  double floor = 0.0, top = 1.0;
  bool first = true;
  for (const Pose& p : poses)
    for (std::size_t j = 0; j < joints && 3 * j + 1 < p.xyz.size(); ++j) {
      const double y = p.xyz[3 * j + 1];
      if (first) floor = top = y, first = false;
      floor = std::min(floor, y), top = std::max(top, y);
    }
  // One scale for the clip: its tallest extent above the common floor fills 85% of a cell.
  const double cell = o.cell;
  const double scale = cell * 0.85 / std::max(1.0, top - floor);
  const int cols = std::min<int>(std::max(1, o.columns), std::max<int>(1, static_cast<int>(poses.size())));
  const int rows = std::max(1, static_cast<int>((poses.size() + cols - 1) / cols));
  const double title_h = o.title.empty() ? 0 : 34, label_h = o.labels ? 30 : 4, margin = o.labels ? 10 : 2;
  const double width = cols * cell + 2 * margin, full_h = title_h + rows * (cell + label_h) + margin;
  std::ostringstream svg;
  svg << svg_open(width, full_h, o.standalone, "poses");
  if (!o.title.empty())
    svg << "<text x=\"" << num(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
        << xml_escape(o.title) << "</text>\n";
  const double stroke = std::max(1.0, cell / 60);
  // The figures' style once for the strip (hundreds of figures for a long clip's budget keys):
  // the bones take the group's stroke, the labels turn it off.
  svg << "<g stroke=\"" << o.colour << "\" stroke-width=\"" << num(stroke)
      << "\" stroke-linecap=\"round\" fill=\"none\"";
  if (o.labels) svg << " font-size=\"11\" text-anchor=\"middle\"><style>.poses g text{fill:#444;stroke:none}</style";
  svg << ">\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    if (p.xyz.size() < 3 * joints) continue;
    const double ox = margin + static_cast<double>(i % static_cast<std::size_t>(cols)) * cell + cell / 2;
    const double oy = title_h + static_cast<double>(i / static_cast<std::size_t>(cols)) * (cell + label_h) + cell;
    const double cx = camera.ax * p.xyz[0] + camera.az * p.xyz[2];
    auto X = [&](std::size_t j) { return ox + (camera.ax * p.xyz[3 * j] + camera.az * p.xyz[3 * j + 2] - cx) * scale; };
    auto Y = [&](std::size_t j) { return oy - (p.xyz[3 * j + 1] - floor) * scale; };
    svg << "<g class=\"pose\" data-frame=\"" << p.frame << "\"><line x1=\"" << num(ox - cell / 2 + 6, 0) << "\" y1=\""
        << num(oy, 0) << "\" x2=\"" << num(ox + cell / 2 - 6, 0) << "\" y2=\"" << num(oy, 0)
        << "\" stroke=\"#ccc\" stroke-width=\"1\"/><path d=\"" << figure_path(parents, children, X, Y) << "\"/>";
    if (o.labels)
      svg << "<text x=\"" << num(ox, 0) << "\" y=\"" << num(oy + 17, 0) << "\">" << p.frame << " · "
          << num(p.seconds, 2) << " s</text>";
    svg << "</g>\n";
  }
  svg << "</g>\n";
  svg << "</svg>\n";
  return svg.str();
}

std::vector<int> parents_of(const motion::Skeleton& skeleton) {
  std::vector<int> out;
  for (const motion::Joint& j : skeleton.joints) out.push_back(j.parent);
  return out;
}

std::vector<Pose> clip_poses(const motion::Clip& clip, const std::vector<int>& frames) {
  const motion::Skeleton& sk = clip.skeleton;
  motion::ForwardKinematics fk(sk);
  double height = motion::skeleton_height(sk);
  if (!(height > 0)) height = 1;
  std::vector<Pose> out;
  motion::FramePositions p(3, static_cast<Eigen::Index>(sk.joints.size()));
  for (int f : frames) {
    fk.frame(clip.values.row(f).data(), p);
    Pose pose{f, f * clip.frame_time, {}};
    for (Eigen::Index j = 0; j < p.cols(); ++j)
      for (int a = 0; a < 3; ++a) pose.xyz.push_back(p(a, j) / height);
    out.push_back(std::move(pose));
  }
  return out;
}

std::string method_colour(const std::string& method) {
  // Fixed colours for the known methods (the paper's red, the baselines in muted tones, ours in
  // blue/green/orange); anything else gets one from a spare palette by name.
  static const std::vector<std::pair<std::string, std::string>> known{
      {"amplitude", "#d62728"}, {"uniform", "#7f7f7f"}, {"saliency", "#9467bd"}, {"quaternion", "#8c564b"},
      {"chord", "#1f77b4"},     {"optimal", "#2ca02c"}, {"budget", "#ff7f0e"}};
  for (const auto& [name, colour] : known)
    if (name == method) return colour;
  static const char* const spare[] = {"#17becf", "#bcbd22", "#e377c2", "#393b79", "#637939", "#8c6d31"};
  std::size_t h = 0;
  for (char ch : method) h = h * 31 + static_cast<unsigned char>(ch);
  return spare[h % 6];
}

}  // namespace mocapkf::report
