// Shared helpers of the model tests: random poses and a slow, independent
// matrix exponential used as the reference for the closed forms.
#pragma once

#include <Eigen/Core>
#include <random>

#include "mppi_vs/model/pose.hpp"

namespace mppi_vs::test {

/// exp(A) by scaling and squaring of the Taylor series (reference only).
template <int N>
inline Eigen::Matrix<double, N, N> matrix_exp(const Eigen::Matrix<double, N, N>& A) {
  int squarings = 0;
  double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm > 0.1) {
    norm *= 0.5;
    ++squarings;
  }
  const Eigen::Matrix<double, N, N> B = A / std::pow(2.0, squarings);
  Eigen::Matrix<double, N, N> term = Eigen::Matrix<double, N, N>::Identity(), sum = term;
  for (int k = 1; k < 30; ++k) {
    term = term * B / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

/// A camera pose looking at the object (points in front, roughly centred).
inline Pose<double> random_camera_pose(std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3<double> tu(0.4 * u(gen), 0.4 * u(gen), 2.5 * u(gen));
  const Vec3<double> t(0.2 * u(gen), 0.2 * u(gen), -0.9 + 0.3 * u(gen));
  return pose_from_translation_thetau(t, tu);
}

inline Vec6<double> random_twist(std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec6<double> v;
  for (int i = 0; i < 6; ++i) v(i) = u(gen);
  return v;
}

}  // namespace mppi_vs::test
