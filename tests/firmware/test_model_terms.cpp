// The terms every MPPI model can carry beyond the paper's costs: the joint-
// limit term (joint_term.hpp) in MPPI-IBVS, MPPI-3DVS and the three MPPI-PBVS
// variants, the joints checked against a closed form (q += map v dt) and the
// cost against the same model with the term off; and the image term on 3D
// points (ImageTerm) against the projection with a divide.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/dvs3d_model.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/scene.hpp"
#include "test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::mppi;

namespace {
constexpr int kL = 4;  // lanes: 0 at rest, 1 drives q0 up, 2 drives q0 down, 3 drives q4 down
constexpr float kDt = 0.02f;
using test::kGoal;
using test::kStart;

std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

template <class Model>
Model model_with_joints(bool on) {
  Model m;
  if constexpr (std::is_same_v<Model, Dvs3dModel>) {
    m.set_target(test::target_at(kGoal));
  } else {
    m.set_target(test::target_at(kGoal), CameraIntrinsics<float>::paper());
  }
  m.joints.enabled = on;
  m.joints.set_bounds(afma6::JointLimits<float>::legacy(), 0.02f);
  Vec6<float> q;
  Mat6<float> map = Mat6<float>::Identity();  // a map with a known answer: q_dot = v
  map(0, 5) = 0.5f;                           // and one coupling term
  for (int j = 0; j < 6; ++j) q(j) = 0.5f * (m.joints.q_lo[j] + m.joints.q_hi[j]);
  q(0) = m.joints.q_hi[0] - 0.001f;
  q(4) = m.joints.q_lo[4] + 0.001f;
  m.joints.set_joints(q, map);
  return m;
}

template <class Model>
void start_state(const Model& m, float (&x)[Model::kStateDim][kL]) {
  const FeatureFrame<float> f = test::frame_at(kStart);
  std::array<float, kNumPoints> Z;  // the depths IbvsModel starts from
  for (int i = 0; i < kNumPoints; ++i) Z[static_cast<std::size_t>(i)] = f.cP[static_cast<std::size_t>(i)](2);
  float x0[Model::kStateDim];
  m.make_state(f, Z, x0);
  for (int i = 0; i < Model::kStateDim; ++i)
    for (int l = 0; l < kL; ++l) x[i][l] = x0[i];
}

void lane_velocities(float (&v)[6][kL]) {
  for (auto& row : v)
    for (float& e : row) e = 0.0f;
  v[0][1] = 0.1f;   // +0.1 m/s on q0: 2 mm per step, past q_hi
  v[0][2] = -0.1f;  // away from it
  v[4][3] = -0.1f;  // -0.1 rad/s on q4: past q_lo
  v[5][1] = 0.2f;   // the coupling: q0 gets another 0.5 * 0.2 m/s
}

template <class Model>
class ModelJointTerm : public ::testing::Test {};
using Models = ::testing::Types<IbvsModel, Dvs3dModel, PbvsModel<PbvsVisibility::kNone>,
                                PbvsModel<PbvsVisibility::kEq17>, PbvsModel<PbvsVisibility::kEq18>>;
// Names the typed tests by model (ModelJointTerm/Pbvs17.*); also gives the
// macro its third argument, which -Wpedantic wants.
struct ModelName {
  template <class M>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<M, IbvsModel>) return "Ibvs";
    if constexpr (std::is_same_v<M, Dvs3dModel>) return "Dvs3d";
    if constexpr (std::is_same_v<M, PbvsModel<PbvsVisibility::kNone>>) return "PbvsNone";
    if constexpr (std::is_same_v<M, PbvsModel<PbvsVisibility::kEq17>>) return "Pbvs17";
    return "Pbvs18";
  }
};
TYPED_TEST_SUITE(ModelJointTerm, Models, ModelName);
}  // namespace

TYPED_TEST(ModelJointTerm, JointsFollowTheMapAndABoundCostsTheTermAndOnlyThat) {
  using Model = TypeParam;
  constexpr int j0 = Model::kJoint0, D = Model::kStateDim;
  float x_off[D][kL], x_on[D][kL], v[6][kL], q_off[kL], q_on[kL];
  const Model off = model_with_joints<Model>(false), on = model_with_joints<Model>(true);
  start_state(off, x_off);
  start_state(on, x_on);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(x_on[j0 + j][0], on.joints.q_now[j]);
  lane_velocities(v);
  off.template step<kL>(x_off, v, kDt);
  on.template step<kL>(x_on, v, kDt);
  EXPECT_NEAR(x_on[j0 + 0][1], on.joints.q_now[0] + (0.1f + 0.5f * 0.2f) * kDt, 1e-6f);
  EXPECT_NEAR(x_on[j0 + 5][1], on.joints.q_now[5] + 0.2f * kDt, 1e-6f);
  EXPECT_NEAR(x_on[j0 + 0][2], on.joints.q_now[0] - 0.1f * kDt, 1e-6f);
  EXPECT_NEAR(x_on[j0 + 4][3], on.joints.q_now[4] - 0.1f * kDt, 1e-6f);
  for (int i = 0; i < j0; ++i)  // the scheme's own rows do not see the term
    for (int l = 0; l < kL; ++l) ASSERT_EQ(bits(x_on[i][l]), bits(x_off[i][l])) << i << " " << l;
  off.template cost<kL>(x_off, q_off);
  on.template cost<kL>(x_on, q_on);
  EXPECT_EQ(bits(q_on[0]), bits(q_off[0]));
  EXPECT_EQ(q_on[1], q_off[1] + on.joints.cost);  // q0 beyond q_hi
  EXPECT_EQ(bits(q_on[2]), bits(q_off[2]));       // q0 moving inside
  EXPECT_EQ(q_on[3], q_off[3] + on.joints.cost);  // q4 beyond q_lo
  if constexpr (ModelFusesCostAndStep<Model>::value) {
    float x_fused[D][kL], q_fused[kL];
    start_state(on, x_fused);
    on.template step<kL>(x_fused, v, kDt);
    on.template cost_then_step<kL>(x_fused, q_fused, v, kDt);
    on.template step<kL>(x_on, v, kDt);
    for (int l = 0; l < kL; ++l) {
      EXPECT_EQ(bits(q_fused[l]), bits(q_on[l])) << l;
      for (int i = 0; i < D; ++i) ASSERT_EQ(bits(x_fused[i][l]), bits(x_on[i][l])) << i << " " << l;
    }
  }
}

// A reading 5 mm inside q0's margin (beyond the bound): the bound moves to
// the reading, so the lane at rest and the lane going back are not charged,
// the lane going deeper is, and q4's bound, which the reading is inside of,
// stays where it was.
TYPED_TEST(ModelJointTerm, AReadingInsideTheMarginMovesTheBoundToItForThatPeriod) {
  using Model = TypeParam;
  constexpr int D = Model::kStateDim;
  float x_off[D][kL], x_on[D][kL], v[6][kL], q_off[kL], q_on[kL];
  Model off = model_with_joints<Model>(false), on = model_with_joints<Model>(true);
  Vec6<float> q;
  Mat6<float> map;
  for (int j = 0; j < 6; ++j) {
    q(j) = on.joints.q_now[j];
    for (int c = 0; c < 6; ++c) map(j, c) = on.joints.qdot_map[j][c];
  }
  q(0) = on.joints.q_hi[0] + 0.005f;
  on.joints.set_joints(q, map);
  off.joints.set_joints(q, map);
  start_state(off, x_off);
  start_state(on, x_on);
  lane_velocities(v);
  off.template step<kL>(x_off, v, kDt);
  on.template step<kL>(x_on, v, kDt);
  ASSERT_GT(x_on[Model::kJoint0][0], on.joints.q_hi[0]);  // all lanes but 2 beyond the bound
  off.template cost<kL>(x_off, q_off);
  on.template cost<kL>(x_on, q_on);
  EXPECT_EQ(bits(q_on[0]), bits(q_off[0]));       // at rest on the reading
  EXPECT_EQ(q_on[1], q_off[1] + on.joints.cost);  // deeper than the reading
  EXPECT_EQ(bits(q_on[2]), bits(q_off[2]));       // going back
  EXPECT_EQ(q_on[3], q_off[3] + on.joints.cost);  // q4 beyond its own bound
}

TYPED_TEST(ModelJointTerm, TheControllerRefusesABadReadingAndStepsAfterAGoodOne) {
  using Model = TypeParam;
  MppiController<Model, 32, 20> c;
  ASSERT_EQ(c.configure(MppiParams{}, model_with_joints<Model>(true), CameraIntrinsics<float>::paper()), Status::kOk);
  const FeatureFrame<float> f = test::frame_at(kStart);
  ASSERT_EQ(c.reset(f), Status::kOk);
  const auto limits = afma6::JointLimits<double>::legacy();
  afma6::Joints<double> q = 0.5 * (limits.q_min + limits.q_max), q_far = q;
  q_far(2) = limits.q_max(2) + 0.2;  // 0.2 m past the z limit: an encoder error
  Vec6<float> v;
  EXPECT_EQ(c.observe_joints(q_far), Status::kJointOutOfRange);
  EXPECT_EQ(c.step(f, v), Status::kNonFiniteInput);
  EXPECT_EQ(v.norm(), 0.0f);
  ASSERT_EQ(c.observe_joints(q), Status::kOk);
  EXPECT_EQ(c.step(f, v), Status::kOk);
  EXPECT_GT(v.norm(), 0.0f);
}

// Random points around the image, in front of and behind the camera; a lane
// costs the term iff one of its points projects outside or is behind, by the
// divide (points within 1e-3 px of a border are moved off it).
TEST(ImageTerm, MatchesTheProjectionWithADivide) {
  const auto cam = CameraIntrinsics<float>::paper();
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> pu(-20.0f, cam.width + 20.0f), pv(-20.0f, cam.height + 20.0f),
      depth(-0.1f, 1.5f);
  int costed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    float P[3 * kNumPoints][kL], q[kL] = {1.0f, 2.0f, 3.0f, 4.0f};
    bool want[kL] = {};
    for (int l = 0; l < kL; ++l)
      for (int i = 0; i < kNumPoints; ++i) {
        float u = pu(gen), v = pv(gen);
        for (const float b : {0.0f, cam.width})
          if (std::abs(u - b) < 1e-3f) u += 2e-3f;
        for (const float b : {0.0f, cam.height})
          if (std::abs(v - b) < 1e-3f) v += 2e-3f;
        const float z = depth(gen);
        const Vec3<float> p((u - cam.u0) / cam.fu * z, (v - cam.v0) / cam.fv * z, z);
        const Vec2<float> uv = cam.project(p);
        const bool inside = z > 0.0f && uv(0) >= 0.0f && uv(0) <= cam.width && uv(1) >= 0.0f && uv(1) <= cam.height;
        want[l] = want[l] || !inside;
        for (int c = 0; c < 3; ++c) P[3 * i + c][l] = p(c);
      }
    const float* rows[3 * kNumPoints];
    for (int r = 0; r < 3 * kNumPoints; ++r) rows[r] = P[r];
    ImageTerm term;
    term.enabled = true;
    term.cam = cam;
    term.add_cost<kL>(rows, q);
    for (int l = 0; l < kL; ++l) {
      EXPECT_EQ(q[l], static_cast<float>(l + 1) + (want[l] ? 1e7f : 0.0f)) << trial << " " << l;
      costed += want[l];
    }
  }
  EXPECT_GT(costed, 100);  // both outcomes occur often
  EXPECT_LT(costed, 700);
}
