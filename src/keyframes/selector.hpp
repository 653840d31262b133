#pragma once
// Key-frame selectors: one interface, chosen by name.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/reconstruct.hpp"
#include "features/curve.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::keyframes {

// Every selector parameter, with its default; each selector reads the ones it needs.
// What 'nearopt' minimises: eq. 2 (the paper's error) or a joint-position proxy.
enum class NearoptCost : std::uint8_t { Paper, Position };

struct SelectorParams {
  std::optional<int> k;          // exactly this many key frames (required by the baselines)
  // amplitude (the paper's method); tau and s are in units of the curve's standard deviation
  double tau = 0.5;              // an amplitude ≤ tau between neighbours inserts nothing
  double s = 1.0;                // one inserted frame per s of amplitude above that
  double min_gap_s = 0.05;       // merge: frames closer than this (seconds) collapse
  // saliency (Bulut & Capin)
  std::vector<double> saliency_sigmas_s{0.025, 0.05, 0.1, 0.2};  // Gaussian scales, seconds
  // chord (ours): uniform keys, then local moves until no key moves or this many sweeps
  int chord_max_sweeps = 50;
  // optimal
  int max_segment = 0;           // longest segment the DP considers, frames; 0 = automatic
  // nearopt (ours): eq. 2, or channel errors weighted by the joint-position error they cause
  NearoptCost nearopt_cost = NearoptCost::Paper;
  // budget: max joint-position error allowed; cm when the unit is known, else % of height
  std::optional<double> budget;
  eval::Interpolation interpolation = eval::Interpolation::Linear;
};

struct SelectionInput {
  const motion::Clip& clip;                 // the analysed frames (inserted T-pose left out)
  const motion::ClipPositions& positions;   // forward kinematics of `clip`
  const features::FeatureCurve& curve;      // compute_curve of `clip`
  double height = 0.0;                      // skeleton height, file units
};

class Selector {
 public:
  virtual ~Selector() = default;
  virtual std::string_view name() const = 0;
  // True for methods that cannot choose their own K (uniform, saliency, quaternion, chord, optimal).
  virtual bool requires_k() const = 0;
  // Sorted, unique frame indices in [0, T); first 0 and last T − 1 always included.
  // Throws std::invalid_argument for unusable parameters (e.g. a missing K).
  virtual std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const = 0;
  // The parameters that determined the result, as stored in the index.
  virtual nlohmann::json parameters(const SelectorParams& params) const = 0;
};

// "amplitude", "uniform", "saliency", "quaternion", "chord", "optimal", "nearopt", "budget", "budget-exact".
// Throws std::invalid_argument naming the known methods for any other name.
std::unique_ptr<Selector> make_selector(std::string_view name);
const std::vector<std::string>& selector_names();

// Factories, one per selector source file.
std::unique_ptr<Selector> make_amplitude_selector();
std::unique_ptr<Selector> make_uniform_selector();
std::unique_ptr<Selector> make_saliency_selector();
std::unique_ptr<Selector> make_quaternion_selector();
std::unique_ptr<Selector> make_chord_selector();
std::unique_ptr<Selector> make_optimal_selector();
std::unique_ptr<Selector> make_nearopt_selector();
std::unique_ptr<Selector> make_budget_selector();
std::unique_ptr<Selector> make_budget_exact_selector();

}  // namespace mocapkf::keyframes
