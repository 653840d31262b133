#pragma once
// First principal component of a feature matrix (docs/method.md, step 2).
#include <Eigen/Core>

namespace mocapkf::features {

struct PrincipalComponent {
  Eigen::VectorXd direction;        // unit eigenvector of the largest eigenvalue of D·Dᵀ
  Eigen::VectorXd projection;       // directionᵀ · D: one value per sample (column)
  double explained_variance = 0.0;  // λmax / Σλ, 0 when every eigenvalue is 0
};

// `features` is variables × samples (9 × T). Rows are centred (eq. 1) before D·Dᵀ. The sign of
// an eigenvector is arbitrary; it is fixed so the component of largest magnitude is positive
// (the first such on ties), which makes the result reproducible, not meaningful. Variation
// below 1e-12 × the largest |value| per sample counts as round-off: explained variance 0 and a
// zero projection.
PrincipalComponent first_principal_component(const Eigen::MatrixXd& features);

}  // namespace mocapkf::features
