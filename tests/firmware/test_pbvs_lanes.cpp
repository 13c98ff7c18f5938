// MPPI-PBVS's branch-free lane kernels against a per-lane reference written
// with the scalar Eigen and dmath functions (rotation_from_thetau,
// interaction_thetau, dmath::exp), as the model computed them before its
// kernels were vectorized: the same bits for every lane, in the step of all
// three variants and in the eq. 17 barrier.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

#include "mppi_vs/firmware/mppi/model_traits.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/camera.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;
using namespace mppi_vs::mppi;

namespace {
constexpr int kL = 16;

std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// One lane of s(t+1) = s(t) + L_pbvs(s) v dt, Eigen and dmath.
void reference_step(float (&s)[6], const float (&v)[6], float dt) {
  const Vec3<float> tu(s[3], s[4], s[5]);
  const Mat3<float> R = rotation_from_thetau(tu), L_tu = interaction_thetau(tu);
  const Vec3<float> dt_c = R * Vec3<float>(v[0], v[1], v[2]), dtu = L_tu * Vec3<float>(v[3], v[4], v[5]);
  for (int c = 0; c < 3; ++c) {
    s[c] += dt_c(c) * dt;
    s[3 + c] += dtu(c) * dt;
  }
}

// One lane of the eq. 17 cost, Eigen and dmath.
float reference_eq17(const PbvsModel<PbvsVisibility::kEq17>& m, const float (&s)[6], int& points_behind) {
  float sq = 0.0f;
  for (int r = 0; r < 6; ++r) sq += s[r] * s[r];
  const Mat3<float> R = rotation_from_thetau(Vec3<float>(s[3], s[4], s[5]));
  const Vec3<float> t(s[0], s[1], s[2]);
  float barrier = 0.0f;
  for (int i = 0; i < kNumPoints; ++i) {
    const Vec3<float> cdP(m.p_star[3 * i], m.p_star[3 * i + 1], m.p_star[3 * i + 2]);
    const Vec3<float> cP = R.transpose() * (cdP - t);
    const bool behind = !(cP(2) > 0.0f);
    points_behind += behind;
    const float ax = behind ? 1e3f : dmath::abs(cP(0) / cP(2));
    const float ay = behind ? 1e3f : dmath::abs(cP(1) / cP(2));
    const float ex = m.alpha * (ax - m.x_max), ey = m.alpha * (ay - m.y_max);
    barrier += dmath::exp(ex < 80.0f ? ex : 80.0f) + dmath::exp(ey < 80.0f ? ey : 80.0f);
  }
  return m.q_weight * sq + m.beta * barrier;
}

// Random PBVS states: |theta u| from 0 through the series thresholds to pi,
// translations up to 0.6 m (some points behind the camera, some far outside the image).
template <int D>
void random_lanes(std::mt19937& gen, float (&x)[D][kL], float (&v)[6][kL]) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const float thetas[] = {0.0f, 1e-5f, 0.019f, 0.021f, 0.07f, 0.09f};
  for (int l = 0; l < kL; ++l) {
    const Vec3<float> axis = Vec3<float>(u(gen), u(gen), u(gen)).normalized();
    const float theta = l < 6 ? thetas[l] : 1.6f * (u(gen) + 1.0f);
    for (int c = 0; c < 3; ++c) {
      x[c][l] = 0.6f * u(gen);
      x[3 + c][l] = theta * axis(c);
    }
    for (int r = 6; r < D; ++r) x[r][l] = u(gen);
    for (int c = 0; c < 6; ++c) v[c][l] = 0.3f * u(gen);
  }
}

VisualTarget<float> paper_target() {
  const auto cam = CameraIntrinsics<float>::paper();
  return make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), cam);
}
}  // namespace

template <class Model>
void expect_step_matches_reference() {
  Model m;
  m.set_target(paper_target(), CameraIntrinsics<float>::paper());
  std::mt19937 gen(5);
  for (int trial = 0; trial < 200; ++trial) {
    float x[Model::kStateDim][kL], v[6][kL];
    random_lanes(gen, x, v);
    float ref[kL][6];
    for (int l = 0; l < kL; ++l) {
      for (int c = 0; c < 6; ++c) ref[l][c] = x[c][l];
      float vl[6];
      for (int c = 0; c < 6; ++c) vl[c] = v[c][l];
      reference_step(ref[l], vl, 0.02f);
    }
    m.template step<kL>(x, v, 0.02f);
    for (int l = 0; l < kL; ++l)
      for (int c = 0; c < 6; ++c) ASSERT_EQ(bits(x[c][l]), bits(ref[l][c])) << "trial " << trial << " lane " << l;
  }
}

TEST(PbvsLanes, StepGivesTheScalarBitsForEveryVariant) {
  expect_step_matches_reference<PbvsModel<PbvsVisibility::kNone>>();
  expect_step_matches_reference<PbvsModel<PbvsVisibility::kEq17>>();
  expect_step_matches_reference<PbvsModel<PbvsVisibility::kEq18>>();
}

TEST(PbvsLanes, Eq17CostGivesTheScalarBits) {
  PbvsModel<PbvsVisibility::kEq17> m;
  m.set_target(paper_target(), CameraIntrinsics<float>::paper());
  std::mt19937 gen(6);
  int at_cap = 0, total = 0, behind = 0;
  for (int trial = 0; trial < 200; ++trial) {
    float x[PbvsModel<PbvsVisibility::kEq17>::kStateDim][kL], v[6][kL], q[kL];
    random_lanes(gen, x, v);
    m.cost<kL>(x, q);
    for (int l = 0; l < kL; ++l) {
      float s[6];
      for (int c = 0; c < 6; ++c) s[c] = x[c][l];
      const float ref = reference_eq17(m, s, behind);
      ASSERT_EQ(bits(q[l]), bits(ref)) << "trial " << trial << " lane " << l;
      at_cap += ref > 1e30f;  // an exponent at its cap of 80: a point behind or far outside
      ++total;
    }
  }
  // The draws reach both the barrier's cap and its smooth part.
  EXPECT_GT(at_cap, 0);
  EXPECT_LT(at_cap, total);
  EXPECT_GT(behind, 0);  // and the branch of a point behind the camera
}

TEST(PbvsLanes, Eq17FusedCostAndStepGiveTheSeparateBits) {
  // The core calls cost_then_step for eq. 17 (one rotation per lane instead of two).
  using Model = PbvsModel<PbvsVisibility::kEq17>;
  static_assert(mppi::ModelFusesCostAndStep<Model>::value, "eq. 17 fuses");
  static_assert(!mppi::ModelFusesCostAndStep<PbvsModel<PbvsVisibility::kNone>>::value, "no fusion");
  Model m;
  m.set_target(paper_target(), CameraIntrinsics<float>::paper());
  std::mt19937 gen(8);
  for (int trial = 0; trial < 200; ++trial) {
    float x[Model::kStateDim][kL], fused[Model::kStateDim][kL], v[6][kL], q[kL], q_fused[kL];
    random_lanes(gen, x, v);
    std::memcpy(fused, x, sizeof x);
    m.cost<kL>(x, q);
    m.step<kL>(x, v, 0.02f);
    m.cost_then_step<kL>(fused, q_fused, v, 0.02f);
    for (int l = 0; l < kL; ++l) {
      ASSERT_EQ(bits(q_fused[l]), bits(q[l])) << "trial " << trial << " lane " << l;
      for (int c = 0; c < Model::kStateDim; ++c) ASSERT_EQ(bits(fused[c][l]), bits(x[c][l])) << trial << " " << l;
    }
  }
}
