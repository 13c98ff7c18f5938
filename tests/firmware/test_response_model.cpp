// The robot's response in the MPPI rollouts (mppi/response_model.hpp): the
// first-order lag's step response is u (1 - exp(-t / tau)) and the
// acceleration bound a ramp of a dt per step, in every lane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mppi_vs/firmware/mppi/response_model.hpp"

using namespace mppi_vs;
using namespace mppi_vs::mppi;

TEST(ResponseModel, TheLagFollowsTheFirstOrderClosedForm) {
  MppiParams p;
  p.lag_s = 0.05f;
  const ResponseModel m = ResponseModel::of(p);
  constexpr int L = 4;
  float v[6][L], executed[6][L] = {};
  for (int j = 0; j < 6; ++j)
    for (int l = 0; l < L; ++l) v[j][l] = 0.1f * static_cast<float>(j + 1) * static_cast<float>(l % 2 ? -1 : 1);
  for (int n = 1; n <= 30; ++n) {
    m.step<L>(v, executed);
    const double share = 1.0 - std::exp(-n * 0.02 / 0.05);
    for (int j = 0; j < 6; ++j)
      for (int l = 0; l < L; ++l)
        EXPECT_NEAR(executed[j][l], static_cast<double>(v[j][l]) * share, 2e-6) << n << " " << j << " " << l;
  }
}

TEST(ResponseModel, TheAccelerationBoundRampsAndNoBoundIsTheCommand) {
  MppiParams p;
  p.accel_v = 0.5f;  // 0.01 m/s per step
  p.accel_w = 2.0f;  // 0.04 rad/s per step
  const ResponseModel m = ResponseModel::of(p);
  float v[6][2] = {{0.05f, -0.05f}, {0.0f, 0.0f}, {0.0f, 0.0f}, {0.2f, -0.2f}, {0.0f, 0.0f}, {0.0f, 0.0f}};
  float executed[6][2] = {};
  for (int n = 1; n <= 8; ++n) {
    m.step<2>(v, executed);
    EXPECT_NEAR(executed[0][0], std::min(0.05, 0.01 * n), 1e-6) << n;
    EXPECT_NEAR(executed[0][1], -std::min(0.05, 0.01 * n), 1e-6) << n;
    EXPECT_NEAR(executed[3][0], std::min(0.2, 0.04 * n), 1e-6) << n;
  }
  const ResponseModel none = ResponseModel::of(MppiParams{});
  EXPECT_FALSE(MppiParams{}.models_response());
  float e[6][2] = {};
  none.step<2>(v, e);
  for (int j = 0; j < 6; ++j)
    for (int l = 0; l < 2; ++l) EXPECT_EQ(e[j][l], v[j][l]);
}

TEST(ResponseModel, BadValuesAreRefused) {
  for (const float lag : {-0.1f, 2.0f, std::nanf("")}) {
    MppiParams p;
    p.lag_s = lag;
    EXPECT_EQ(validate(p), Status::kInvalidParameter) << lag;
  }
  for (const float a : {0.0f, -1.0f, std::nanf("")}) {
    MppiParams p;
    p.accel_w = a;
    EXPECT_EQ(validate(p), Status::kInvalidParameter) << a;
  }
}
