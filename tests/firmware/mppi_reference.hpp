// A second, deliberately simple MPPI for the tests: double precision,
// dynamic Eigen matrices, the whole K x T x 6 noise tensor stored, the
// paper's equations written out directly. It draws its noise from the same
// seed streams as the core (one GaussianLanes<1> per sample), so the two can
// be compared on the same samples.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "mppi_vs/firmware/mppi/gaussian.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"

namespace mppi_vs::test {

struct ReferenceMppi {
  using Dynamics = std::function<Eigen::VectorXd(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt)>;
  using Cost = std::function<double(const Eigen::VectorXd& x)>;

  int K, T;
  mppi::MppiParams params;
  Dynamics dynamics;
  Cost state_cost;
  Eigen::MatrixXd U;                                      // T x 6
  Eigen::MatrixXd applied = Eigen::MatrixXd::Zero(4, 6);  // the last 4 commands, oldest first
  std::uint64_t step = 0;

  ReferenceMppi(int k, int t, const mppi::MppiParams& p, Dynamics f, Cost q)
      : K(k), T(t), params(p), dynamics(std::move(f)), state_cost(std::move(q)), U(Eigen::MatrixXd::Zero(t, 6)) {}

  Eigen::VectorXd solve(const Eigen::VectorXd& x0) {
    const double lambda = static_cast<double>(params.lambda), dt = static_cast<double>(params.dt);
    Eigen::VectorXd sigma(6), R(6);
    for (int j = 0; j < 6; ++j) {
      sigma(j) = std::sqrt(static_cast<double>(params.sigma2(j)));
      const float cost_var = params.cost_sigma2(j) > 0.0f ? params.cost_sigma2(j) : params.sigma2(j);
      R(j) = 0.5 * lambda / static_cast<double>(cost_var);
    }
    std::vector<Eigen::MatrixXd> noise(static_cast<std::size_t>(K), Eigen::MatrixXd(T, 6));
    Eigen::MatrixXd c(K, T);  // dt * running cost of sample k at step t
    for (int k = 0; k < K; ++k) {
      mppi::GaussianLanes<1> g;
      g.seed(params.seed, step, static_cast<std::uint64_t>(k));
      Eigen::VectorXd x = x0;
      for (int t = 0; t < T; ++t) {
        float z[6][1];
        g.next_pair(z[0], z[1]);
        g.next_pair(z[2], z[3]);
        g.next_pair(z[4], z[5]);
        Eigen::VectorXd du(6), v(6);
        for (int j = 0; j < 6; ++j) {
          du(j) = (k == 0 && params.keep_nominal_sample) ? 0.0 : sigma(j) * static_cast<double>(z[j][0]);
          v(j) =
              std::clamp(U(t, j) + du(j), static_cast<double>(params.u_min(j)), static_cast<double>(params.u_max(j)));
        }
        if (params.antithetic && k % 2 == 1) {  // the pair's partner, mirrored
          du = -noise[static_cast<std::size_t>(k - 1)].row(t).transpose();
          for (int j = 0; j < 6; ++j)
            v(j) =
                std::clamp(U(t, j) + du(j), static_cast<double>(params.u_min(j)), static_cast<double>(params.u_max(j)));
        }
        noise[static_cast<std::size_t>(k)].row(t) = du.transpose();
        x = dynamics(x, v, dt);
        const Eigen::VectorXd u = U.row(t).transpose();
        const double control = 0.5 * (1.0 - 1.0 / static_cast<double>(params.nu)) * du.dot(R.cwiseProduct(du)) +
                               u.dot(R.cwiseProduct(du)) + 0.5 * u.dot(R.cwiseProduct(u));
        c(k, t) = dt * (state_cost(x) + control);
      }
    }
    // Weighting costs: the whole sum S_k, or the cost-to-go S_{t,k} from t.
    Eigen::MatrixXd S(K, T);
    for (int k = 0; k < K; ++k)
      for (int t = 0; t < T; ++t)
        S(k, t) = params.weighting == mppi::Weighting::kCostToGo ? c.row(k).tail(T - t).sum() : c.row(k).sum();
    for (int t = 0; t < T; ++t) {
      const double s_min = S.col(t).minCoeff();
      const Eigen::VectorXd w = (-(S.col(t).array() - s_min) / lambda).exp();
      Eigen::VectorXd delta = Eigen::VectorXd::Zero(6);
      for (int k = 0; k < K; ++k) delta += w(k) * noise[static_cast<std::size_t>(k)].row(t).transpose();
      U.row(t) += (delta / w.sum()).transpose();
    }
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j)
        U(t, j) = std::clamp(U(t, j), static_cast<double>(params.u_min(j)), static_cast<double>(params.u_max(j)));
    if (params.smoothing == mppi::Smoothing::kSavitzkyGolay9) smooth_by_least_squares();
    const Eigen::VectorXd u0 = U.row(0).transpose();
    applied.topRows(3) = applied.bottomRows(3).eval();
    applied.row(3) = u0.transpose();
    U.topRows(T - 1) = U.bottomRows(T - 1).eval();
    U.row(T - 1).setZero();
    ++step;
    return u0;
  }

  // Each u_t becomes the value at s = 0 of the quadratic a + b s + c s^2
  // fitted by least squares to the 9 entries s = -4..4 around it (the applied
  // commands before t = 0, the last entry repeated after T - 1): the
  // definition of the Savitzky-Golay filter, solved directly.
  void smooth_by_least_squares() {
    Eigen::MatrixXd padded(T + 8, 6);
    padded << applied, U, U.row(T - 1).replicate(4, 1);
    Eigen::MatrixXd A(9, 3);
    for (int i = 0; i < 9; ++i) A.row(i) << 1.0, i - 4.0, (i - 4.0) * (i - 4.0);
    const Eigen::MatrixXd normal = A.transpose() * A;
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j) {
        const Eigen::Vector3d coef = normal.ldlt().solve(A.transpose() * padded.block(t, j, 9, 1));
        U(t, j) = std::clamp(coef(0), static_cast<double>(params.u_min(j)), static_cast<double>(params.u_max(j)));
      }
  }
};

}  // namespace mppi_vs::test
