#include "features/pca.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace mocapkf::features {

PrincipalComponent first_principal_component(const Eigen::MatrixXd& features) {
  PrincipalComponent pc;
  const Eigen::Index variables = features.rows();
  pc.direction = Eigen::VectorXd::Zero(variables);
  pc.projection = Eigen::VectorXd::Zero(features.cols());
  if (variables == 0 || features.cols() == 0) return pc;

  const Eigen::MatrixXd centred = features.colwise() - features.rowwise().mean();
  const Eigen::MatrixXd covariance = centred * centred.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  // Eigenvalues come sorted ascending; round-off can leave tiny negatives on a singular matrix.
  const Eigen::VectorXd eigenvalues = solver.eigenvalues().cwiseMax(0.0);
  pc.direction = solver.eigenvectors().col(variables - 1);

  Eigen::Index largest = 0;
  for (Eigen::Index i = 1; i < variables; ++i)
    if (std::abs(pc.direction[i]) > std::abs(pc.direction[largest]) * (1.0 + 1e-12)) largest = i;
  if (pc.direction[largest] < 0) pc.direction = -pc.direction;

  // Variation below 1e-12 of the data's magnitude per sample is round-off (e.g. distances of a
  // rigidly moving body recomputed each frame), not motion: report no variance and a flat curve
  // rather than a component of noise.
  const double total = eigenvalues.sum();
  const double resolution = 1e-12 * std::max(1.0, features.cwiseAbs().maxCoeff());
  if (!(total > static_cast<double>(features.cols()) * resolution * resolution)) return pc;
  pc.explained_variance = eigenvalues[variables - 1] / total;
  pc.projection = centred.transpose() * pc.direction;
  return pc;
}

}  // namespace mocapkf::features
