// A second, deliberately simple MPPI for the tests: double precision,
// dynamic Eigen matrices, the whole K x T x 6 noise tensor stored, the
// paper's equations written out directly. It draws its noise from the same
// seed streams as the core (one GaussianLanes<1> per sample), so the two can
// be compared on the same samples.
//
// Beyond the paper it has the adaptive temperature (a bisection in log lambda
// in double, to the last bit) and the proposal groups, with the mixture's
// importance weight written from the group densities themselves (the core
// expands it into cross terms; proposals.hpp).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "mppi_vs/firmware/mppi/gaussian.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"

namespace mppi_vs::test {

struct ReferenceMppi {
  using Dynamics = std::function<Eigen::VectorXd(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt)>;
  using Cost = std::function<double(const Eigen::VectorXd& x)>;
  /// The ancillary sequence (T x 6) from x0, before the bounds.
  using Ancillary = std::function<Eigen::MatrixXd(const Eigen::VectorXd& x0)>;

  int K, T;
  mppi::MppiParams params;
  Dynamics dynamics;
  Cost state_cost;
  Eigen::MatrixXd U;                                      // T x 6
  Eigen::MatrixXd applied = Eigen::MatrixXd::Zero(4, 6);  // the last 4 commands, oldest first
  std::uint64_t step = 0;
  Ancillary ancillary;  // required with params.ancillary_fraction > 0

  ReferenceMppi(int k, int t, const mppi::MppiParams& p, Dynamics f, Cost q)
      : K(k), T(t), params(p), dynamics(std::move(f)), state_cost(std::move(q)), U(Eigen::MatrixXd::Zero(t, 6)) {}

  // The group of each sample: blocks of 16 samples, the ancillary and brake
  // groups at the end, each share rounded to whole blocks (at least one).
  std::vector<int> sample_groups() const {
    const int blocks = (K + 15) / 16;
    auto n_of = [blocks](float f) {
      return f > 0.0f ? std::max(1, static_cast<int>(std::lround(static_cast<double>(f) * blocks))) : 0;
    };
    const int n_brake = n_of(params.brake_fraction), n_anc = n_of(params.ancillary_fraction);
    std::vector<int> g(static_cast<std::size_t>(K));
    for (int k = 0; k < K; ++k) {
      const int b = k / 16;
      g[static_cast<std::size_t>(k)] = b >= blocks - n_brake ? 2 : (b >= blocks - n_brake - n_anc ? 1 : 0);
    }
    return g;
  }

  static double clamp_to(double x, float lo, float hi) {
    return std::clamp(x, static_cast<double>(lo), static_cast<double>(hi));
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& x0) {
    const double lambda = static_cast<double>(params.lambda), dt = static_cast<double>(params.dt);
    const double nu = static_cast<double>(params.nu);
    Eigen::VectorXd sigma(6), R(6);
    for (int j = 0; j < 6; ++j) {
      sigma(j) = std::sqrt(static_cast<double>(params.sigma2(j)));
      const float cost_var = params.cost_sigma2(j) > 0.0f ? params.cost_sigma2(j) : params.sigma2(j);
      R(j) = 0.5 * lambda / static_cast<double>(cost_var);
    }
    const std::vector<int> group = sample_groups();
    const bool mixed = params.ancillary_fraction > 0.0f || params.brake_fraction > 0.0f;
    std::vector<Eigen::MatrixXd> mean(3, Eigen::MatrixXd::Zero(T, 6));  // plan, ancillary, brake
    mean[0] = U;
    if (params.ancillary_fraction > 0.0f) {
      mean[1] = ancillary(x0);
      for (int t = 0; t < T; ++t)
        for (int j = 0; j < 6; ++j) mean[1](t, j) = clamp_to(mean[1](t, j), params.u_min(j), params.u_max(j));
    }
    double alpha[3] = {0, 0, 0};
    for (int k = 0; k < K; ++k) alpha[group[static_cast<std::size_t>(k)]] += 1.0 / K;
    std::vector<Eigen::MatrixXd> noise(static_cast<std::size_t>(K), Eigen::MatrixXd(T, 6));
    Eigen::MatrixXd c(K, T);               // dt * running cost of sample k at step t
    Eigen::VectorXd state(K), control(K);  // dt * sum q, dt * sum control cost (with the mixture term)
    for (int k = 0; k < K; ++k) {
      const int gk = group[static_cast<std::size_t>(k)];
      const bool first_of_group = k == 0 || group[static_cast<std::size_t>(k - 1)] != gk;
      const bool nominal = params.keep_nominal_sample && first_of_group;  // and its mirror, below
      mppi::GaussianLanes<1> g;
      g.seed(params.seed, step, static_cast<std::uint64_t>(k));
      Eigen::VectorXd x = x0;
      state(k) = control(k) = 0.0;
      for (int t = 0; t < T; ++t) {
        float z[6][1];
        g.next_pair(z[0], z[1]);
        g.next_pair(z[2], z[3]);
        g.next_pair(z[4], z[5]);
        Eigen::VectorXd du(6), v(6);
        for (int j = 0; j < 6; ++j) du(j) = nominal ? 0.0 : sigma(j) * static_cast<double>(z[j][0]);
        if (params.antithetic && k % 2 == 1) du = -noise[static_cast<std::size_t>(k - 1)].row(t).transpose();
        const Eigen::VectorXd u = mean[static_cast<std::size_t>(gk)].row(t).transpose();
        for (int j = 0; j < 6; ++j) v(j) = clamp_to(u(j) + du(j), params.u_min(j), params.u_max(j));
        noise[static_cast<std::size_t>(k)].row(t) = du.transpose();
        x = dynamics(x, v, dt);
        const double ctrl = 0.5 * (1.0 - 1.0 / nu) * du.dot(R.cwiseProduct(du)) + u.dot(R.cwiseProduct(du)) +
                            0.5 * u.dot(R.cwiseProduct(u));
        c(k, t) = dt * (state_cost(x) + ctrl);
        state(k) += dt * state_cost(x);
        control(k) += dt * ctrl;
      }
      if (mixed) {  // the own group's -g_i replaced by lambda log sum_j alpha_j exp(-g_j / lambda)
        double g_own = 0.0, gd[3] = {0, 0, 0}, m = std::numeric_limits<double>::infinity();
        for (int j = 0; j < 3; ++j) {
          const Eigen::MatrixXd V = mean[static_cast<std::size_t>(gk)] + noise[static_cast<std::size_t>(k)];
          const Eigen::MatrixXd d = V - mean[static_cast<std::size_t>(j)];
          for (int t = 0; t < T; ++t)
            gd[j] += dt * d.row(t).dot(R.cwiseProduct(d.row(t).transpose()).transpose()) / (2 * nu);
          if (alpha[j] > 0.0) m = std::min(m, gd[j]);
        }
        g_own = gd[gk];
        double sum = 0.0;
        for (int j = 0; j < 3; ++j)
          if (alpha[j] > 0.0) sum += alpha[j] * std::exp(-(gd[j] - m) / lambda);
        const double correction = g_own + lambda * std::log(sum) - m;
        c(k, T - 1) += correction;
        control(k) += correction;
      }
    }
    // Weighting costs: the whole sum S_k, or the cost-to-go S_{t,k} from t.
    Eigen::MatrixXd S(K, T);
    for (int k = 0; k < K; ++k)
      for (int t = 0; t < T; ++t)
        S(k, t) = params.weighting == mppi::Weighting::kCostToGo ? c.row(k).tail(T - t).sum() : c.row(k).sum();
    Eigen::VectorXd adapted;
    if (params.ess_fraction > 0.0f) adapted = tempered_weights(state, control / lambda);
    for (int t = 0; t < T; ++t) {
      const double s_min = S.col(t).minCoeff();
      const Eigen::VectorXd w =
          params.ess_fraction > 0.0f ? adapted : Eigen::VectorXd((-(S.col(t).array() - s_min) / lambda).exp());
      Eigen::VectorXd delta = Eigen::VectorXd::Zero(6);
      for (int k = 0; k < K; ++k)
        delta += w(k) * (mean[static_cast<std::size_t>(group[static_cast<std::size_t>(k)])].row(t) - U.row(t) +
                         noise[static_cast<std::size_t>(k)].row(t))
                            .transpose();
      U.row(t) += (delta / w.sum()).transpose();
    }
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j) U(t, j) = clamp_to(U(t, j), params.u_min(j), params.u_max(j));
    if (params.smoothing == mppi::Smoothing::kSavitzkyGolay9) smooth_by_least_squares();
    const Eigen::VectorXd u0 = U.row(0).transpose();
    applied.topRows(3) = applied.bottomRows(3).eval();
    applied.row(3) = u0.transpose();
    U.topRows(T - 1) = U.bottomRows(T - 1).eval();
    U.row(T - 1).setZero();
    ++step;
    return u0;
  }

  // The weights exp(-S_k / lambda - C_k) at the lambda where the effective
  // sample size reaches gamma K (all samples valid here): a bisection in
  // log lambda, in double, run until the interval stops shrinking.
  Eigen::VectorXd tempered_weights(const Eigen::VectorXd& S, const Eigen::VectorXd& C) {
    auto weights = [&](double lambda) {
      const Eigen::ArrayXd z = S.array() / lambda + C.array();
      return Eigen::VectorXd((-(z - z.minCoeff())).exp());
    };
    auto ess = [&](double lambda) {
      const Eigen::VectorXd w = weights(lambda);
      return w.sum() * w.sum() / w.squaredNorm();
    };
    const double target = static_cast<double>(params.ess_fraction) * K;
    double lo = std::log(static_cast<double>(params.lambda_min)), hi = std::log(static_cast<double>(params.lambda_max));
    if (ess(std::exp(lo)) >= target) return weights(std::exp(lo));
    if (ess(std::exp(hi)) < target) return weights(std::exp(hi));
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ess(std::exp(mid)) >= target ? hi : lo) = mid;
    }
    last_lambda = std::exp(hi);
    return weights(last_lambda);
  }
  double last_lambda = 0.0;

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
