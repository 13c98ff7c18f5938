// The fixed-size pseudo-inverse: Moore-Penrose conditions, and agreement
// with the normal-equation solution computed by Eigen's LU (a second method).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "mppi_vs/model/pinv.hpp"

using namespace mppi_vs;

TEST(Pinv, FullRankMatchesNormalEquations) {
  std::mt19937 gen(31);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    Mat<double, 8, 6> A;
    for (int k = 0; k < A.size(); ++k) A(k) = n(gen) * (k % 3 == 0 ? 800.0 : 1.0);  // pixel-like scales
    Mat<double, 6, 8> P;
    const PinvInfo info = pseudo_inverse(A, P);
    EXPECT_TRUE(info.converged);
    EXPECT_EQ(info.rank, 6);
    const Mat<double, 6, 8> ref = (A.transpose() * A).inverse() * A.transpose();
    EXPECT_LT((P - ref).norm(), 1e-9 * ref.norm());
  }
}

TEST(Pinv, RankDeficientSatisfiesPenroseConditions) {
  std::mt19937 gen(32);
  std::normal_distribution<double> n(0.0, 1.0);
  Mat<double, 8, 6> A;
  for (int k = 0; k < A.size(); ++k) A(k) = n(gen);
  A.col(5) = A.col(1) * 2.0 - A.col(3);  // rank 5
  Mat<double, 6, 8> P;
  EXPECT_EQ(pseudo_inverse(A, P).rank, 5);
  EXPECT_LT((A * P * A - A).norm(), 1e-10);
  EXPECT_LT((P * A * P - P).norm(), 1e-10);
  EXPECT_LT(((A * P).transpose() - A * P).norm(), 1e-10);
  EXPECT_LT(((P * A).transpose() - P * A).norm(), 1e-10);
}

TEST(Pinv, FloatIsCloseToDouble) {
  std::mt19937 gen(33);
  std::normal_distribution<double> n(0.0, 1.0);
  Mat<double, 12, 6> A;
  for (int k = 0; k < A.size(); ++k) A(k) = n(gen);
  Mat<double, 6, 12> Pd;
  Mat<float, 6, 12> Pf;
  pseudo_inverse(A, Pd);
  pseudo_inverse<float, 12, 6>(A.cast<float>(), Pf);
  EXPECT_LT((Pf.cast<double>() - Pd).norm(), 1e-5 * Pd.norm());
}

TEST(Pinv, ZeroMatrixHasZeroPseudoInverse) {
  Mat<double, 6, 6> P;
  const PinvInfo info = pseudo_inverse<double, 6, 6>(Mat<double, 6, 6>::Zero(), P);
  EXPECT_EQ(info.rank, 0);
  EXPECT_EQ(P.norm(), 0.0);
}

TEST(LeastSquaresNormal, MatchesThePseudoInverseAndRefusesARankDeficientMatrix) {
  std::mt19937 gen(33);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    double A[12][6], b[12], x[6];
    Mat<double, 12, 6> Am;
    Vec<double, 12> bm;
    for (int r = 0; r < 12; ++r) {
      bm(r) = b[r] = n(gen);
      for (int c = 0; c < 6; ++c) Am(r, c) = A[r][c] = n(gen) * (c < 3 ? 1.0 : 0.5);
    }
    ASSERT_TRUE(least_squares_normal(A, b, x));
    Mat<double, 6, 12> P;
    ASSERT_EQ(pseudo_inverse(Am, P).rank, 6);
    const Vec6<double> want = P * bm;
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(x[c], want(c), 1e-10 * want.norm()) << i << " " << c;
  }
  double A[8][6] = {}, b[8] = {1, 2, 3, 4, 5, 6, 7, 8}, x[6];
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 5; ++c) A[r][c] = r == c ? 1.0 : 0.0;  // column 5 is zero
  EXPECT_FALSE(least_squares_normal(A, b, x));
  for (double xi : x) EXPECT_EQ(xi, 0.0);
}
