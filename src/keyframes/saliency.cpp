// Curve saliency (Bulut & Capin): frames where the trajectory bends, across Gaussian scales.
#include "keyframes/saliency.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "keyframes/frame_sets.hpp"
#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

namespace saliency {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

int radius_of(double sigma) { return static_cast<int>(std::ceil(3.0 * sigma)); }

// The trajectory with `pad` point-reflected rows before and after it.
RowMatrix reflect_pad(const motion::ClipPositions& p, int pad) {
  const Eigen::Index frames = p.rows(), last = frames - 1;
  RowMatrix out(frames + 2 * pad, p.cols());
  out.middleRows(pad, frames) = p;
  for (Eigen::Index k = 1; k <= pad; ++k) {
    out.row(pad - k) = 2.0 * p.row(0) - p.row(std::min(k, last));
    out.row(pad + last + k) = 2.0 * p.row(last) - p.row(std::max<Eigen::Index>(last - k, 0));
  }
  return out;
}

// Gaussian-weighted mean of every frame's neighbourhood, one tap (a whole shifted block) at a time.
void gaussian_mean(const RowMatrix& padded, int pad, Eigen::Index frames, double sigma, RowMatrix& out) {
  const int r = radius_of(sigma);
  double total = 0.0;
  for (int k = -r; k <= r; ++k) total += std::exp(-0.5 * k * k / (sigma * sigma));
  out.setZero(frames, padded.cols());
  for (int k = -r; k <= r; ++k) out += (std::exp(-0.5 * k * k / (sigma * sigma)) / total) * padded.middleRows(pad + k, frames);
}

}  // namespace

Eigen::VectorXd curve_saliency(const motion::ClipPositions& positions, const std::vector<double>& sigmas_frames) {
  const Eigen::Index frames = positions.rows();
  Eigen::VectorXd total = Eigen::VectorXd::Zero(frames);
  if (frames == 0 || positions.cols() == 0 || sigmas_frames.empty()) return total;

  std::vector<double> sigmas;
  for (double s : sigmas_frames) sigmas.push_back(std::max(s, 0.5));
  const int pad = radius_of(2.0 * *std::max_element(sigmas.begin(), sigmas.end()));
  const RowMatrix padded = reflect_pad(positions, pad);

  RowMatrix fine, coarse, cached;  // cached: the last coarse mean, reused when the next σ equals it
  double cached_sigma = -1.0;
  Eigen::VectorXd scale(frames);
  for (double sigma : sigmas) {
    if (sigma == cached_sigma) fine.swap(cached);
    else gaussian_mean(padded, pad, frames, sigma, fine);
    gaussian_mean(padded, pad, frames, 2.0 * sigma, coarse);
    scale = (fine - coarse).rowwise().norm();
    const double peak = scale.maxCoeff();
    if (peak > 0.0 && std::isfinite(peak)) total += scale / peak;
    cached.swap(coarse);
    cached_sigma = 2.0 * sigma;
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
  for (int f : order) {  // non-maximum suppression: the most salient frame of each neighbourhood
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

namespace {

class SaliencySelector final : public Selector {
 public:
  std::string_view name() const override { return "saliency"; }
  bool requires_k() const override { return true; }

  std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const override {
    const int frames = checked_frame_count(input, name());
    const int k = required_k(params, name());
    if (k >= frames) return all_frames(frames);
    const double fps = input.clip.fps();
    if (!(fps > 0.0)) throw std::invalid_argument("saliency: the clip has no valid frame time");
    if (params.saliency_sigmas_s.empty()) throw std::invalid_argument("saliency: no Gaussian scales given");
    std::vector<double> sigmas;
    for (double s : params.saliency_sigmas_s) {
      if (!(s > 0.0)) throw std::invalid_argument("saliency: Gaussian scales must be > 0 s, got " + std::to_string(s));
      sigmas.push_back(s * fps);
    }
    const Eigen::VectorXd s = saliency::curve_saliency(input.positions, sigmas);
    return saliency::pick_salient(s, k, gap_frames(params.min_gap_s, fps));
  }

  nlohmann::json parameters(const SelectorParams& params) const override {
    return {{"k", params.k ? nlohmann::json(*params.k) : nlohmann::json(nullptr)},
            {"sigmas_s", params.saliency_sigmas_s},
            {"min_gap_s", params.min_gap_s}};
  }
};

}  // namespace

std::unique_ptr<Selector> make_saliency_selector() { return std::make_unique<SaliencySelector>(); }

}  // namespace mocapkf::keyframes
