// Fixed-size Moore-Penrose pseudo-inverse by one-sided Jacobi (Hestenes) SVD.
// No heap, a bounded number of sweeps, only + - * / sqrt: the same bits on
// every target.
#pragma once

#include "mppi_vs/model/math.hpp"
#include "mppi_vs/model/types.hpp"

namespace mppi_vs {

/// Result of pseudo_inverse(): the rank kept and whether the sweeps converged.
struct PinvInfo {
  int rank = 0;
  bool converged = false;
};

/// Pseudo-inverse of the R x C matrix A (R >= C). Singular values below
/// rel_tol * sigma_max are treated as zero (as ViSP's pseudoInverse does).
template <class T, int R, int C>
inline PinvInfo pseudo_inverse(const Mat<T, R, C>& A, Mat<T, C, R>& A_pinv, T rel_tol = T(1e-6)) {
  static_assert(R >= C, "pseudo_inverse: rows must be >= columns");
  constexpr int kMaxSweeps = 40;
  const T eps = std::numeric_limits<T>::epsilon();
  Mat<T, R, C> U = A;  // columns become sigma_j u_j
  Mat<T, C, C> V = Mat<T, C, C>::Identity();
  PinvInfo info;
  for (int sweep = 0; sweep < kMaxSweeps && !info.converged; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < C - 1; ++p) {
      for (int q = p + 1; q < C; ++q) {
        const T alpha = U.col(p).squaredNorm();
        const T beta = U.col(q).squaredNorm();
        const T gamma = U.col(p).dot(U.col(q));
        if (dmath::abs(gamma) <= eps * dmath::sqrt(alpha * beta) || gamma == T(0)) continue;
        rotated = true;
        const T zeta = (beta - alpha) / (T(2) * gamma);
        const T t = (zeta >= T(0) ? T(1) : T(-1)) / (dmath::abs(zeta) + dmath::sqrt(T(1) + zeta * zeta));
        const T c = T(1) / dmath::sqrt(T(1) + t * t);
        const T s = c * t;
        for (int i = 0; i < R; ++i) {
          const T up = U(i, p), uq = U(i, q);
          U(i, p) = c * up - s * uq;
          U(i, q) = s * up + c * uq;
        }
        for (int i = 0; i < C; ++i) {
          const T vp = V(i, p), vq = V(i, q);
          V(i, p) = c * vp - s * vq;
          V(i, q) = s * vp + c * vq;
        }
      }
    }
    info.converged = !rotated;
  }
  Vec<T, C> sigma2;
  T sigma2_max = T(0);
  for (int j = 0; j < C; ++j) {
    sigma2(j) = U.col(j).squaredNorm();
    if (sigma2(j) > sigma2_max) sigma2_max = sigma2(j);
  }
  // A = sum_j u_j sigma_j v_j^T  =>  A+ = sum_j v_j (sigma_j u_j)^T / sigma_j^2.
  A_pinv.setZero();
  const T threshold = rel_tol * rel_tol * sigma2_max;
  for (int j = 0; j < C; ++j) {
    if (!(sigma2(j) > threshold) || sigma2(j) == T(0)) continue;
    ++info.rank;
    A_pinv += (V.col(j) / sigma2(j)) * U.col(j).transpose();
  }
  return info;
}

}  // namespace mppi_vs
