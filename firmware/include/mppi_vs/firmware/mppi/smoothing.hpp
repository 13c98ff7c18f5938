// Savitzky-Golay smoothing of the MPPI control sequence along the horizon.
//
// Why: with sharply peaked weights the update adds nearly independent noise
// to every u_t, step after step; the warm-started sequence then becomes white
// noise of growing amplitude (about sigma * sqrt(T) per entry) and the command
// jumps by tenths of m/s from one period to the next. The GPU MPPI the paper
// builds on (Williams et al.'s AutoRally controller) smooths the sequence with
// a 9-point quadratic Savitzky-Golay filter after each update, padded on the
// left with the controls already applied and on the right with the last
// entry. The paper does not mention it; it is on by default (MppiParams) because
// it gives the paper's smooth velocities: measured in results/paper-profile.md.
#pragma once

namespace mppi_vs::mppi {

enum class Smoothing : unsigned char {
  kNone = 0,
  kSavitzkyGolay9 = 1,  ///< quadratic fit over 9 periods
};

/// The filter and the 4 controls applied last (oldest first). Fixed size, no
/// allocation.
struct SavitzkyGolay9 {
  static constexpr int kHalf = 4;
  float history[kHalf][6] = {};

  void reset() {
    for (auto& h : history)
      for (float& x : h) x = 0.0f;
  }

  /// Smooths u[T][6] in place [m/s, rad/s], then clamps each component j to
  /// [lo[j], hi[j]] (the filter's negative taps can overshoot a bound). In
  /// place with a 4-entry window of the original values: O(1) stack.
  template <int T>
  void smooth(float (&u)[T][6], const float* lo, const float* hi) const {
    // Coefficients of the quadratic least-squares fit evaluated at the centre.
    constexpr float c[2 * kHalf + 1] = {-21.0f, 14.0f, 39.0f, 54.0f, 59.0f, 54.0f, 39.0f, 14.0f, -21.0f};
    constexpr float norm = 1.0f / 231.0f;
    float before[kHalf][6];  // original u[t-4 .. t-1] (the applied history first)
    float last[6];           // original u[T-1]: the right padding
    for (int k = 0; k < kHalf; ++k)
      for (int j = 0; j < 6; ++j) before[k][j] = history[k][j];
    for (int j = 0; j < 6; ++j) last[j] = u[T - 1][j];
    for (int t = 0; t < T; ++t) {
      float smoothed[6];
      for (int j = 0; j < 6; ++j) {
        float s = 0.0f;
        for (int k = 0; k < kHalf; ++k) s += c[k] * before[k][j];
        for (int k = kHalf; k < 2 * kHalf + 1; ++k) {
          const int i = t + k - kHalf;  // not yet overwritten: i >= t
          s += c[k] * (i < T ? u[i][j] : last[j]);
        }
        s *= norm;
        smoothed[j] = s < lo[j] ? lo[j] : (s > hi[j] ? hi[j] : s);
      }
      for (int k = 0; k + 1 < kHalf; ++k)
        for (int j = 0; j < 6; ++j) before[k][j] = before[k + 1][j];
      for (int j = 0; j < 6; ++j) {
        before[kHalf - 1][j] = u[t][j];
        u[t][j] = smoothed[j];
      }
    }
  }

  /// Records the control just applied [m/s, rad/s].
  void push(const float (&u0)[6]) {
    for (int t = 0; t + 1 < kHalf; ++t)
      for (int j = 0; j < 6; ++j) history[t][j] = history[t + 1][j];
    for (int j = 0; j < 6; ++j) history[kHalf - 1][j] = u0[j];
  }
};

}  // namespace mppi_vs::mppi
