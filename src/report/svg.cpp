#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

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

std::string num(double v, int precision = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// A plot panel: maps frame index and value to pixels.
struct Panel {
  double left, top, width, height;
  double x0, x1, y0, y1;
  double x(double frame) const { return left + (frame - x0) / (x1 - x0) * width; }
  double y(double value) const { return top + height - (value - y0) / (y1 - y0) * height; }
};

void polyline(std::ostringstream& svg, const Panel& p, const Eigen::VectorXd& values, const std::string& style) {
  svg << "<polyline fill=\"none\" " << style << " points=\"";
  for (Eigen::Index t = 0; t < values.size(); ++t) svg << num(p.x(static_cast<double>(t))) << ',' << num(p.y(values[t])) << ' ';
  svg << "\"/>\n";
}

void axes(std::ostringstream& svg, const Panel& p, double frame_time, bool x_labels, bool y_labels) {
  svg << "<rect x=\"" << num(p.left) << "\" y=\"" << num(p.top) << "\" width=\"" << num(p.width) << "\" height=\""
      << num(p.height) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const double xs = nice_step(p.x1 - p.x0, 10);
  for (double f = std::ceil(p.x0 / xs) * xs; f <= p.x1 + 1e-9; f += xs) {
    svg << "<line x1=\"" << num(p.x(f)) << "\" y1=\"" << num(p.top + p.height) << "\" x2=\"" << num(p.x(f)) << "\" y2=\""
        << num(p.top + p.height + 4) << "\" stroke=\"#444\"/>\n";
    if (x_labels)
      svg << "<text x=\"" << num(p.x(f)) << "\" y=\"" << num(p.top + p.height + 16)
          << "\" text-anchor=\"middle\" font-size=\"11\">" << static_cast<long>(std::lround(f)) << "</text>\n";
  }
  if (x_labels && frame_time > 0)
    svg << "<text x=\"" << num(p.left + p.width / 2) << "\" y=\"" << num(p.top + p.height + 32)
        << "\" text-anchor=\"middle\" font-size=\"12\">frame (" << num(1.0 / frame_time, 0) << " fps; "
        << num((p.x1 - p.x0) * frame_time, 2) << " s)</text>\n";
  const double ys = nice_step(p.y1 - p.y0, 5);
  for (double v = std::ceil(p.y0 / ys) * ys; v <= p.y1 + 1e-12; v += ys) {
    svg << "<line x1=\"" << num(p.left - 4) << "\" y1=\"" << num(p.y(v)) << "\" x2=\"" << num(p.left) << "\" y2=\""
        << num(p.y(v)) << "\" stroke=\"#444\"/>\n";
    if (y_labels)
      svg << "<text x=\"" << num(p.left - 7) << "\" y=\"" << num(p.y(v) + 4) << "\" text-anchor=\"end\" font-size=\"11\">"
          << num(v, ys < 0.1 ? 2 : 1) << "</text>\n";
  }
}

void asterisk(std::ostringstream& svg, double x, double y, double r) {
  svg << "<path d=\"";
  for (int i = 0; i < 3; ++i) {
    const double a = i * 3.14159265358979 / 3 + 3.14159265358979 / 2;
    svg << "M" << num(x - r * std::cos(a)) << ',' << num(y - r * std::sin(a)) << 'L' << num(x + r * std::cos(a)) << ','
        << num(y + r * std::sin(a));
  }
  svg << "\" stroke=\"#d62728\" stroke-width=\"1.6\"/>\n";
}

std::pair<double, double> padded_range(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double lo = a.minCoeff(), hi = a.maxCoeff();
  if (b.size()) lo = std::min(lo, b.minCoeff()), hi = std::max(hi, b.maxCoeff());
  if (!(hi > lo)) lo -= 1, hi += 1;
  const double pad = 0.06 * (hi - lo);
  return {lo - pad, hi + pad};
}

const char* const kDistanceNames[9] = {"d1 left leg bend", "d2 right leg bend", "d3 feet apart",
                                       "d4 left arm bend", "d5 right arm bend", "d6 bending down",
                                       "d7 head nod", "d8 left arm swing", "d9 right arm swing"};

}  // namespace

std::string feature_curve_svg(const analysis::ClipAnalysis& a, std::size_t method, double frame_time,
                              const CurvePlotOptions& options) {
  const features::FeatureCurve& c = a.curve;
  if (c.smoothed.size() < 2) throw std::invalid_argument("feature_curve_svg needs an analysis made with keep_curve");
  if (method >= a.methods.size()) throw std::invalid_argument("feature_curve_svg: no such method");
  const analysis::MethodResult& m = a.methods[method];
  const double last = static_cast<double>(c.smoothed.size() - 1);

  const double width = options.width;
  const double main_h = 300;
  const double strip_h = 54;
  const int strips = options.with_distances && c.distances.rows() == 9 ? 9 : 0;
  const double height = 70 + main_h + 50 + strips * (strip_h + 8) + 20;

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width, 0) << "\" height=\"" << num(height, 0)
      << "\" viewBox=\"0 0 " << num(width, 0) << ' ' << num(height, 0) << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" << xml_escape(options.title)
      << "</text>\n"
      << "<text x=\"" << num(width / 2) << "\" y=\"44\" text-anchor=\"middle\" font-size=\"12\" fill=\"#555\">"
      << xml_escape(m.method) << ": " << m.metrics.k << " key frames of " << a.frames << " (" << num(m.metrics.ratio_pct, 2)
      << " %), " << c.candidates.size() << " candidates; PC1 explains " << num(100 * a.explained_variance, 1)
      << " %</text>\n";

  Panel p{70, 60, width - 100, main_h, 0, std::max(1.0, last), 0, 1};
  std::tie(p.y0, p.y1) = padded_range(c.smoothed, c.projected);
  axes(svg, p, frame_time, true, true);
  svg << "<text x=\"18\" y=\"" << num(p.top + p.height / 2) << "\" font-size=\"12\" transform=\"rotate(-90 18 "
      << num(p.top + p.height / 2) << ")\" text-anchor=\"middle\">feature curve c(t)</text>\n";
  if (c.projected.size() == c.smoothed.size()) polyline(svg, p, c.projected, "stroke=\"#bbb\" stroke-width=\"1\"");
  polyline(svg, p, c.smoothed, "stroke=\"#1f77b4\" stroke-width=\"1.8\"");
  for (int f : c.candidates)
    svg << "<circle cx=\"" << num(p.x(f)) << "\" cy=\"" << num(p.y(c.smoothed[f])) << "\" r=\"5\" fill=\"none\" stroke=\"#1f3fb4\" stroke-width=\"1.4\"/>\n";
  for (int f : m.keyframes) asterisk(svg, p.x(f), p.y(c.smoothed[f]), 6);

  // Legend, top right inside the panel.
  const double lx = p.left + p.width - 190, ly = p.top + 12;
  svg << "<rect x=\"" << num(lx - 8) << "\" y=\"" << num(ly - 4) << "\" width=\"190\" height=\"74\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n"
      << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly + 8) << "\" x2=\"" << num(lx + 22) << "\" y2=\"" << num(ly + 8)
      << "\" stroke=\"#1f77b4\" stroke-width=\"1.8\"/><text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 12)
      << "\" font-size=\"12\">Lowess-smoothed curve</text>\n"
      << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly + 24) << "\" x2=\"" << num(lx + 22) << "\" y2=\"" << num(ly + 24)
      << "\" stroke=\"#bbb\"/><text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 28) << "\" font-size=\"12\">PCA curve</text>\n"
      << "<circle cx=\"" << num(lx + 11) << "\" cy=\"" << num(ly + 40) << "\" r=\"5\" fill=\"none\" stroke=\"#1f3fb4\"/><text x=\""
      << num(lx + 30) << "\" y=\"" << num(ly + 44) << "\" font-size=\"12\">candidates (extrema)</text>\n";
  asterisk(svg, lx + 11, ly + 56, 6);
  svg << "<text x=\"" << num(lx + 30) << "\" y=\"" << num(ly + 60) << "\" font-size=\"12\">key frames</text>\n";

  for (int i = 0; i < strips; ++i) {
    Panel s{70, 60 + main_h + 50 + i * (strip_h + 8), width - 100, strip_h, 0, std::max(1.0, last), 0, 1};
    const Eigen::VectorXd row = c.distances.row(i).transpose();
    std::tie(s.y0, s.y1) = padded_range(row, Eigen::VectorXd());
    axes(svg, s, frame_time, i == strips - 1, false);
    polyline(svg, s, row, "stroke=\"#2ca02c\" stroke-width=\"1.2\"");
    for (int f : m.keyframes)
      svg << "<line x1=\"" << num(s.x(f)) << "\" y1=\"" << num(s.top) << "\" x2=\"" << num(s.x(f)) << "\" y2=\""
          << num(s.top + s.height) << "\" stroke=\"#d62728\" stroke-opacity=\"0.25\"/>\n";
    svg << "<text x=\"" << num(s.left + 6) << "\" y=\"" << num(s.top + 14) << "\" font-size=\"11\" fill=\"#333\">"
        << kDistanceNames[i] << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string key_poses_svg(const motion::Clip& clip, const std::vector<int>& keyframes, const std::string& title,
                          int max_poses) {
  std::vector<int> shown = keyframes;
  if (static_cast<int>(shown.size()) > max_poses && max_poses > 1) {  // evenly thin out a long list
    std::vector<int> thinned;
    for (int i = 0; i < max_poses; ++i)
      thinned.push_back(shown[static_cast<std::size_t>(std::lround(i * (shown.size() - 1.0) / (max_poses - 1.0)))]);
    shown = thinned;
  }
  const motion::Skeleton& sk = clip.skeleton;
  motion::ForwardKinematics fk(sk);
  std::vector<motion::FramePositions> poses;
  double height = motion::skeleton_height(sk);
  if (!(height > 0)) height = 1;
  for (int f : shown) {
    motion::FramePositions p(3, static_cast<Eigen::Index>(sk.joints.size()));
    fk.frame(clip.values.row(f).data(), p);
    poses.push_back(p);
  }
  // Every pose drawn at the same scale, centred on its own root, feet on a common floor line.
  const double cell = 120, scale = cell * 0.8 / (1.25 * height);
  const int cols = std::min<int>(8, std::max<int>(1, static_cast<int>(poses.size())));
  const int rows = static_cast<int>((poses.size() + cols - 1) / cols);
  const double width = cols * cell + 20, full_h = 50 + rows * (cell + 30) + 10;
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width, 0)
      << "\" height=\"" << num(full_h, 0) << "\" viewBox=\"0 0 " << num(width, 0) << ' ' << num(full_h, 0)
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\""
      << num(width / 2) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(title) << "</text>\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& p = poses[i];
    const double ox = 10 + static_cast<double>(i % cols) * cell + cell / 2;
    const double oy = 50 + static_cast<double>(i / cols) * (cell + 30) + cell;  // floor line
    const double floor = p.row(1).minCoeff();
    const double cx = p(0, 0);
    auto X = [&](int j) { return ox + (p(0, j) - cx) * scale; };
    auto Y = [&](int j) { return oy - (p(1, j) - floor) * scale; };
    svg << "<g stroke=\"#333\" stroke-width=\"2\" stroke-linecap=\"round\">";
    for (std::size_t j = 0; j < sk.joints.size(); ++j) {
      const int parent = sk.joints[j].parent;
      if (parent < 0) continue;
      svg << "<line x1=\"" << num(X(parent)) << "\" y1=\"" << num(Y(parent)) << "\" x2=\"" << num(X(static_cast<int>(j)))
          << "\" y2=\"" << num(Y(static_cast<int>(j))) << "\"/>";
    }
    svg << "</g>\n<line x1=\"" << num(ox - cell / 2 + 8) << "\" y1=\"" << num(oy) << "\" x2=\"" << num(ox + cell / 2 - 8)
        << "\" y2=\"" << num(oy) << "\" stroke=\"#bbb\"/>\n<text x=\"" << num(ox) << "\" y=\"" << num(oy + 18)
        << "\" text-anchor=\"middle\" font-size=\"11\">frame " << shown[i] << " · " << num(shown[i] * clip.frame_time, 2)
        << " s</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace mocapkf::report
