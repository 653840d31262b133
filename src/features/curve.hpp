#pragma once
// The paper's feature curve: nine joint distances → PCA first component → Lowess → extrema.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "meta/member_count.hpp"
#include "meta/option_field.hpp"
#include "motion/fk.hpp"
#include "motion/skeleton.hpp"

namespace mocapkf::features {

struct CurveOptions {
  double lowess_span_fraction = 0.05;  // Lowess span as a share of the clip's frames ...
  int lowess_min_span = 5;             // ... but never fewer frames than this

  // Every member with its name in the params key (analysis::params_key goes through it); a member
  // missing here does not compile.
  template <class S, class F>
  static constexpr void fields(S& s, F&& f) {
    f(meta::OptionField{"lowess_span_fraction", s.lowess_span_fraction, "Lowess span as a share of the clip"});
    f(meta::OptionField{"lowess_min_span", s.lowess_min_span, "Lowess span at least, frames"});
  }
};
static_assert(meta::lists_every_member<CurveOptions>(), "CurveOptions::fields must list every member");

struct FeatureCurve {
  Eigen::MatrixXd distances;                    // 9 × T, d1..d9 divided by the skeleton height
  Eigen::VectorXd projected;                    // c(t): centred distances projected on the first PC
  Eigen::VectorXd smoothed;                     // Lowess of `projected`; what the selectors use
  Eigen::VectorXd direction;                    // the 9-vector of the first principal component
  double explained_variance = 0.0;              // first eigenvalue / sum of eigenvalues, in [0, 1]
  std::vector<int> candidates;                  // sorted, unique: 0, extrema of `smoothed`, T − 1
  std::vector<std::string> approximated_roles;  // roles bound to a stand-in joint (see roles)
};

// `positions` is forward_kinematics of the clip being analysed; `height` its skeleton height.
FeatureCurve compute_curve(const motion::Skeleton& skeleton, const motion::ClipPositions& positions, double height,
                           const CurveOptions& options = {});

}  // namespace mocapkf::features
