// Polar decomposition of the eq. 7 matrix into misalignment, scale and soft iron.
#include "magfx/ref/calibration.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <stdexcept>

namespace magfx::ref {

mat3 symmetric_sqrt(const mat3& spd) {
  Eigen::SelfAdjointEigenSolver<mat3> eig(spd);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0))
    throw std::invalid_argument("symmetric_sqrt: matrix is not positive definite");
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() *
         eig.eigenvectors().transpose();
}

calibration_decomposition decompose(const sensor_calibration& calibration) {
  const mat3& m = calibration.matrix;
  if (!m.allFinite()) throw std::invalid_argument("decompose: matrix is not finite");
  Eigen::JacobiSVD<mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const vec3 sigma = svd.singularValues();  // descending
  if (!(sigma(2) > 1e-12 * sigma(0))) throw std::invalid_argument("decompose: matrix is singular");
  calibration_decomposition d;
  d.rotation = svd.matrixU() * svd.matrixV().transpose();
  if (d.rotation.determinant() < 0)
    throw std::invalid_argument("decompose: matrix has a negative determinant (a reflection)");
  d.symmetric = svd.matrixV() * sigma.asDiagonal() * svd.matrixV().transpose();
  d.symmetric = 0.5 * (d.symmetric + d.symmetric.transpose());
  d.scale = d.symmetric.diagonal();
  d.soft_iron = d.scale.cwiseInverse().asDiagonal() * d.symmetric;
  // |MR (m - o)| = R: along the singular direction of sigma_i the semi-axis is R / sigma_i.
  for (int i = 0; i < 3; ++i) d.semi_axes(i) = calibration.field_radius / sigma(2 - i);
  return d;
}

}  // namespace magfx::ref
