// A closed loop for the determinism tests: an MppiController on MPPI-IBVS
// CASE #0 whose own kinematics play the world (the camera moves by the
// commanded twist, scaled into the Afma6's bounds), so that many steps
// exercise the warm start and the step counter; and a bit-for-bit comparison.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "test_support.hpp"

namespace mppi_vs::test {

/// The commands of `steps` periods from oMc_start towards oMc_goal [m/s, rad/s].
template <int K, int T, class Executor>
std::vector<Vec6<float>> ibvs_closed_loop(int steps, Executor& ex, const mppi::MppiParams& p,
                                          const Pose<double>& oMc_start, const Pose<double>& oMc_goal) {
  const mppi::IbvsModel m = mppi::make_ibvs_model(target_at(oMc_goal), CameraIntrinsics<float>::paper());
  mppi::MppiController<mppi::IbvsModel, K, T, 4> c;
  EXPECT_EQ(c.configure(p, m, CameraIntrinsics<float>::paper()), Status::kOk);
  Pose<double> oMc = oMc_start;
  EXPECT_EQ(c.reset(frame_at(oMc)), Status::kOk);
  std::vector<Vec6<float>> out;
  for (int k = 0; k < steps; ++k) {
    Vec6<float> v;
    EXPECT_EQ(c.step(frame_at(oMc), v, ex), Status::kOk);
    out.push_back(v);
    const Vec6<float> applied = saturate_twist_scaled<float>(v, 0.2f, 0.7f);
    oMc = oMc * se3_exp<double>(applied.cast<double>(), 0.02);
    c.observe_applied_twist(applied);
  }
  return out;
}

inline bool bit_identical(const std::vector<Vec6<float>>& a, const std::vector<Vec6<float>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    // The bits themselves, on purpose: -0 vs +0 or two NaNs must count as different.
    if (std::memcmp(a[k].data(), b[k].data(), sizeof(float) * 6) != 0)  // NOLINT(bugprone-suspicious-memory-comparison)
      return false;
  return true;
}

}  // namespace mppi_vs::test
