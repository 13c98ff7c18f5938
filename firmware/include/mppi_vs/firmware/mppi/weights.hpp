// The exponential of the MPPI weights, w = exp(-(S - S_min) / lambda).
#pragma once

#include <cstdint>
#include <cstring>

namespace mppi_vs::mppi {

// e^x for the weights, x = -(S - S_min) / lambda <= 0 (or -inf, or NaN):
// branch-free so the weight loops vectorize; below -87 (and for NaN) the
// weight is 0. Cody-Waite reduction and a degree-7 Taylor polynomial, ~1 ulp.
inline float weight_exp(float x) {
  const bool zero = !(x >= -87.0f);
  const float xc = zero ? -87.0f : (x > 0.0f ? 0.0f : x);
  const int k = static_cast<int>(xc * 1.44269504088896341f - 0.5f);  // nearest, xc <= 0
  const float kf = static_cast<float>(k);
  const float r = (xc - kf * 0.693145751953125f) - kf * 1.428606765330187045e-06f;
  float p = 1.0f / 5040;
  p = p * r + 1.0f / 720;
  p = p * r + 1.0f / 120;
  p = p * r + 1.0f / 24;
  p = p * r + 1.0f / 6;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const std::uint32_t bits = static_cast<std::uint32_t>(k + 127) << 23;  // 2^k, k in [-126, 0]
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return zero ? 0.0f : p * scale;
}

}  // namespace mppi_vs::mppi
