// Fixed-size Moore-Penrose pseudo-inverse by one-sided Jacobi (Hestenes) SVD.
// No heap, a bounded number of sweeps, only + - * / sqrt: the same bits on
// every target.
#pragma once

#include <limits>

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

namespace mppi_vs {

/// Least squares x = argmin |A x - b| for an R x C matrix A (R >= C) given
/// as rows, by the normal equations A^T A x = A^T b and a Cholesky
/// factorization, with explicit loops in a fixed order (+ - * / sqrt only:
/// the same bits on every target). Squares the condition number: for the
/// well-conditioned 8 x 6 and 12 x 6 interaction matrices of four points.
/// False, and x zero, if A^T A is not positive definite to working precision
/// (a pivot <= eps * its diagonal) or an entry is not finite.
template <class T, int R, int C>
inline bool least_squares_normal(const T (&A)[R][C], const T (&b)[R], T (&x)[C]) {
  static_assert(R >= C, "least_squares_normal: rows must be >= columns");
  T N[C][C], y[C];
  for (int i = 0; i < C; ++i) {
    y[i] = T(0);
    for (int r = 0; r < R; ++r) y[i] += A[r][i] * b[r];
    for (int j = 0; j <= i; ++j) {
      T s = T(0);
      for (int r = 0; r < R; ++r) s += A[r][i] * A[r][j];
      N[i][j] = s;
    }
  }
  for (int i = 0; i < C; ++i) x[i] = T(0);
  // N = G G^T, G lower triangular, stored in place.
  for (int j = 0; j < C; ++j) {
    T d = N[j][j];
    for (int k = 0; k < j; ++k) d -= N[j][k] * N[j][k];
    if (!(d > std::numeric_limits<T>::epsilon() * N[j][j]) || !dmath::is_finite(d)) return false;
    const T g = dmath::sqrt(d);
    N[j][j] = g;
    for (int i = j + 1; i < C; ++i) {
      T s = N[i][j];
      for (int k = 0; k < j; ++k) s -= N[i][k] * N[j][k];
      N[i][j] = s / g;
    }
  }
  T z[C];
  for (int i = 0; i < C; ++i) {  // G z = y
    T s = y[i];
    for (int k = 0; k < i; ++k) s -= N[i][k] * z[k];
    z[i] = s / N[i][i];
  }
  for (int i = C - 1; i >= 0; --i) {  // G^T x = z
    T s = z[i];
    for (int k = i + 1; k < C; ++k) s -= N[k][i] * x[k];
    x[i] = s / N[i][i];
  }
  for (int i = 0; i < C; ++i)
    if (!dmath::is_finite(x[i])) {
      for (int k = 0; k < C; ++k) x[k] = T(0);
      return false;
    }
  return true;
}

}  // namespace mppi_vs
