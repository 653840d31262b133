// The feature curve: roles → nine distances → first principal component → Lowess → extrema.
#include "features/curve.hpp"

#include "features/distances.hpp"
#include "features/lowess.hpp"
#include "features/pca.hpp"
#include "features/peaks.hpp"
#include "features/roles.hpp"

namespace mocapkf::features {

FeatureCurve compute_curve(const motion::Skeleton& skeleton, const motion::ClipPositions& positions, double height,
                           const CurveOptions& options) {
  FeatureCurve curve;
  const RoleBinding binding = bind_roles(skeleton);
  curve.approximated_roles = binding.approximated;
  curve.distances = joint_distances(positions, binding, height);

  PrincipalComponent pc = first_principal_component(curve.distances);
  curve.direction = std::move(pc.direction);
  curve.projected = std::move(pc.projection);
  curve.explained_variance = pc.explained_variance;

  const int frames = static_cast<int>(positions.rows());
  lowess(curve.projected, lowess_span(frames, options.lowess_span_fraction, options.lowess_min_span), curve.smoothed);
  curve.candidates = extrema_candidates(curve.smoothed);
  return curve;
}

}  // namespace mocapkf::features
