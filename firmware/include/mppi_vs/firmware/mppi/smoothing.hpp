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
// it gives the paper's smooth velocities: measured in issue 3's notes.
#pragma once

namespace mppi_vs::mppi {

enum class Smoothing : unsigned char {
  kNone = 0,
  kSavitzkyGolay9 = 1,  ///< quadratic fit over 9 periods
};

/// The filter and the 4 controls applied last (oldest first). Fixed size: O(T)
/// scratch on the stack of smooth(), no allocation.
struct SavitzkyGolay9 {
  static constexpr int kHalf = 4;
  float history[kHalf][6] = {};

  void reset() {
    for (auto& h : history)
      for (float& x : h) x = 0.0f;
  }

  /// Smooths u[T][6] in place [m/s, rad/s], then clamps each component j to
  /// [lo[j], hi[j]] (the filter's negative taps can overshoot a bound).
  template <int T>
  void smooth(float (&u)[T][6], const float* lo, const float* hi) const {
    // Coefficients of the quadratic least-squares fit evaluated at the centre.
    constexpr float c[2 * kHalf + 1] = {-21.0f, 14.0f, 39.0f, 54.0f, 59.0f, 54.0f, 39.0f, 14.0f, -21.0f};
    constexpr float norm = 1.0f / 231.0f;
    float padded[T + 2 * kHalf][6];
    for (int t = 0; t < kHalf; ++t)
      for (int j = 0; j < 6; ++j) padded[t][j] = history[t][j];
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j) padded[t + kHalf][j] = u[t][j];
    for (int t = 0; t < kHalf; ++t)
      for (int j = 0; j < 6; ++j) padded[T + kHalf + t][j] = u[T - 1][j];
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j) {
        float s = 0.0f;
        for (int k = 0; k < 2 * kHalf + 1; ++k) s += c[k] * padded[t + k][j];
        s *= norm;
        u[t][j] = s < lo[j] ? lo[j] : (s > hi[j] ? hi[j] : s);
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
