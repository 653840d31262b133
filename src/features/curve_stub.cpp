// Placeholder until src/features lands.
#include <stdexcept>

#include "features/curve.hpp"

namespace mocapkf::features {
FeatureCurve compute_curve(const motion::Skeleton&, const motion::ClipPositions&, double, const CurveOptions&) {
  throw std::logic_error("features::compute_curve is not implemented yet");
}
}  // namespace mocapkf::features
