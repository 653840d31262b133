// Curve saliency (Bulut & Capin): frames where the trajectory bends, across Gaussian scales.
#include "keyframes/saliency.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "features/peaks.hpp"
#include "keyframes/frame_sets.hpp"

namespace mocapkf::keyframes {

namespace saliency {

namespace {

// The trajectory is filtered four coordinates at a time, so every buffer stays small (cache
// resident, allocated once per call) and each row operation is a short vector operation.
constexpr int kStrip = 4;
// The widest Gaussian (in frames) the box widths are computed for; see box_half_widths.
constexpr double kMaxSigmaFrames = 1e8;
using Strip = Eigen::Matrix<double, Eigen::Dynamic, kStrip, Eigen::RowMajor>;
using StripRow = Eigen::Matrix<double, 1, kStrip>;

// Columns [first, first + kStrip) of the trajectory (zeros past its last column) with `pad`
// point-reflected rows before and after it.
void fill_strip(const motion::ClipPositions& p, Eigen::Index first, int pad, Strip& out) {
  const Eigen::Index frames = p.rows(), last = frames - 1;
  out.setZero(frames + 2 * pad, kStrip);
  const Eigen::Index width = std::min<Eigen::Index>(kStrip, p.cols() - first);
  auto source = [&](Eigen::Index t) { return p.row(t).segment(first, width); };
  for (Eigen::Index t = 0; t < frames; ++t) out.row(pad + t).head(width) = source(t);
  for (Eigen::Index k = 1; k <= pad; ++k) {
    out.row(pad - k).head(width) = 2.0 * source(0) - source(std::min(k, last));
    out.row(pad + last + k).head(width) = 2.0 * source(last) - source(std::max<Eigen::Index>(last - k, 0));
  }
}

// Moving average of width 2h + 1 down the rows, as a running sum (O(1) per row whatever h).
// Rows closer than h to either end of `in` are left unset; the caller pads enough for that.
void box_pass(const Strip& in, int h, Strip& out) {
  out.setZero(in.rows(), kStrip);  // rows left unset here are read (never used) by the next pass: keep them finite
  if (h == 0) {
    out = in;
    return;
  }
  const double inverse_width = 1.0 / (2 * h + 1);
  StripRow sum = in.topRows(2 * h + 1).colwise().sum();
  out.row(h) = sum * inverse_width;
  for (Eigen::Index t = h + 1; t + h < in.rows(); ++t) {
    sum += in.row(t + h) - in.row(t - h - 1);
    out.row(t) = sum * inverse_width;
  }
}

}  // namespace

std::array<int, 3> box_half_widths(double sigma) {
  // Three odd widths, wl or wl + 2, whose variances Σ (w² − 1) / 12 add up closest to σ²
  // (the usual choice for approximating a Gaussian by repeated box filters).
  // Checked before any conversion to int: wl ≈ 2σ and the pad of three widths must fit an int.
  if (!(sigma >= 0.0 && sigma <= kMaxSigmaFrames))
    throw std::invalid_argument("saliency: Gaussian scale of " + std::to_string(sigma) + " frames is outside [0, " +
                                std::to_string(kMaxSigmaFrames) + "]");
  const double variance = sigma * sigma;
  int wl = static_cast<int>(std::floor(std::sqrt(4.0 * variance + 1.0)));
  if (wl % 2 == 0) --wl;
  wl = std::max(wl, 1);
  int narrow = static_cast<int>(std::lround((12.0 * variance - 3.0 * wl * wl - 12.0 * wl - 9.0) / (-4.0 * wl - 4.0)));
  narrow = std::clamp(narrow, 0, 3);
  std::array<int, 3> half{};
  for (int i = 0; i < 3; ++i) half[static_cast<std::size_t>(i)] = i < narrow ? (wl - 1) / 2 : (wl + 1) / 2;
  return half;
}

Eigen::VectorXd curve_saliency(const motion::ClipPositions& positions, const std::vector<double>& sigmas_frames) {
  const Eigen::Index frames = positions.rows();
  Eigen::VectorXd total = Eigen::VectorXd::Zero(frames);
  if (frames == 0 || positions.cols() == 0 || sigmas_frames.empty()) return total;

  // A Gaussian far wider than the clip sees only the reflected padding: capping it at four clip
  // lengths (plus 64 frames, so no real clip's scales are ever touched) keeps the cost linear in
  // the frame count whatever the frame time made of the scales in seconds.
  const double widest = 4.0 * static_cast<double>(frames) + 64.0;
  std::vector<double> sigmas;
  for (double s : sigmas_frames) sigmas.push_back(std::clamp(std::isfinite(s) ? s : widest, 0.5, widest));
  int pad = 0;
  for (double s : sigmas) {
    const auto h = box_half_widths(2.0 * s);
    pad = std::max(pad, h[0] + h[1] + h[2]);
  }

  // Squared |G_σ − G_2σ| per scale and frame, summed strip by strip.
  Eigen::MatrixXd squared = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(sigmas.size()), frames);
  Strip padded, a, b, fine, coarse, cached;  // cached: the last coarse mean, reused when the next σ equals it
  auto gaussian_mean = [&](double sigma, Strip& out) {
    const auto h = box_half_widths(sigma);
    box_pass(padded, h[0], a);
    box_pass(a, h[1], b);
    box_pass(b, h[2], out);
  };
  for (Eigen::Index first = 0; first < positions.cols(); first += kStrip) {
    fill_strip(positions, first, pad, padded);
    double cached_sigma = -1.0;
    for (std::size_t i = 0; i < sigmas.size(); ++i) {
      const double sigma = sigmas[i];
      if (sigma == cached_sigma)
        fine.swap(cached);
      else
        gaussian_mean(sigma, fine);
      gaussian_mean(2.0 * sigma, coarse);
      squared.row(static_cast<Eigen::Index>(i)) +=
          (fine.middleRows(pad, frames) - coarse.middleRows(pad, frames)).rowwise().squaredNorm().transpose();
      cached.swap(coarse);
      cached_sigma = 2.0 * sigma;
    }
  }
  for (Eigen::Index i = 0; i < squared.rows(); ++i) {
    const Eigen::VectorXd scale = squared.row(i).transpose().cwiseSqrt();
    const double peak = scale.maxCoeff();
    if (peak > 0.0 && std::isfinite(peak)) total += scale / peak;
  }
  return total.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
}

std::vector<int> pick_salient(const Eigen::VectorXd& saliency, int k, int min_gap) {
  const auto frames = static_cast<int>(saliency.size());
  if (frames <= 2 || k >= frames) return all_frames(frames);
  std::vector<int> order(static_cast<std::size_t>(frames - 2));
  std::iota(order.begin(), order.end(), 1);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return saliency[a] > saliency[b]; });

  std::vector<char> taken(static_cast<std::size_t>(frames), 0), blocked(static_cast<std::size_t>(frames), 0);
  std::vector<int> chosen;
  chosen.reserve(static_cast<std::size_t>(k));
  auto choose = [&](int f) {
    chosen.push_back(f);
    taken[static_cast<std::size_t>(f)] = 1;
    for (int g = std::max(0, f - min_gap + 1); g <= std::min(frames - 1, f + min_gap - 1); ++g)
      blocked[static_cast<std::size_t>(g)] = 1;
  };
  choose(0);
  choose(frames - 1);
  std::vector<char> peak(static_cast<std::size_t>(frames), 0);
  for (int f : features::find_peaks(saliency)) peak[static_cast<std::size_t>(f)] = 1;
  for (int f : order) {  // non-maximum suppression: local maxima first, none within the gap
    if (chosen.size() == static_cast<std::size_t>(k)) break;
    if (peak[static_cast<std::size_t>(f)] && !blocked[static_cast<std::size_t>(f)]) choose(f);
  }
  for (int f : order) {  // then any frame the gap allows
    if (chosen.size() == static_cast<std::size_t>(k)) break;
    if (!blocked[static_cast<std::size_t>(f)]) choose(f);
  }
  for (int f : order) {  // k larger than the gap allows: fill with the most salient of the rest
    if (chosen.size() == static_cast<std::size_t>(k)) break;
    if (!taken[static_cast<std::size_t>(f)]) choose(f);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace saliency

void Saliency::Settings::validate() const {
  if (sigmas_s.empty()) throw std::invalid_argument("saliency: no Gaussian scales given");
  for (double s : sigmas_s)
    if (!(s > 0.0)) throw std::invalid_argument("saliency: Gaussian scales must be > 0 s, got " + std::to_string(s));
  if (!(min_gap_s >= 0.0))
    throw std::invalid_argument("saliency: min_gap_s must be >= 0, got " + std::to_string(min_gap_s));
}

std::vector<int> Saliency::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  const double fps = input.clip.fps();
  if (!(fps > 0.0)) throw std::invalid_argument("saliency: the clip has no valid frame time");
  std::vector<double> sigmas;
  for (double s : settings.sigmas_s) sigmas.push_back(s * fps);
  const Eigen::VectorXd s = saliency::curve_saliency(input.positions, sigmas);
  return saliency::pick_salient(s, *request.k, gap_frames(settings.min_gap_s, fps));
}

}  // namespace mocapkf::keyframes
