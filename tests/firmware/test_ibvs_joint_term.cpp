// MPPI-IBVS's optional joint-limit term (ibvs_model.hpp): the joints are
// predicted by q += map v dt (a closed form to compare with) and a step with
// a joint beyond its bounds costs joint_limit_cost more; off, nothing changes.
#include <gtest/gtest.h>

#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;
using mppi::IbvsModel;

namespace {
constexpr int kL = 4;  // lanes: 0 at rest, 1 drives q0 up, 2 drives q0 down, 3 drives q4 down
constexpr float kDt = 0.02f;

IbvsModel model_with_joints(bool on) {
  IbvsModel m;
  m.cam_hat = CameraIntrinsics<float>::paper();
  m.set_target(make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), m.cam_hat));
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

void rest_state(const IbvsModel& m, float (&x)[IbvsModel::kStateDim][kL]) {
  FeatureFrame<float> f;
  const Pose<float> cMo = paper_desired_pose_1<float>().inverse();
  for (int i = 0; i < kNumPoints; ++i) {
    f.cP[i] = cMo.apply(paper_object_points<float>()[i]);
    f.uv[i] = m.cam_hat.project(f.cP[i]);
  }
  std::array<float, kNumPoints> Z;
  for (int i = 0; i < kNumPoints; ++i) Z[i] = f.cP[i](2);
  float x0[IbvsModel::kStateDim];
  m.make_state(f, Z, x0);
  for (int i = 0; i < IbvsModel::kStateDim; ++i)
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
}  // namespace

TEST(IbvsJointTerm, JointsFollowTheMapInClosedForm) {
  const IbvsModel m = model_with_joints(true);
  float x[IbvsModel::kStateDim][kL], v[6][kL];
  rest_state(m, x);
  lane_velocities(v);
  m.step<kL>(x, v, kDt);
  const int j0 = IbvsModel::kJoint0;
  EXPECT_FLOAT_EQ(x[j0 + 0][0], m.joints.q_now[0]);
  EXPECT_NEAR(x[j0 + 0][1], m.joints.q_now[0] + (0.1f + 0.5f * 0.2f) * kDt, 1e-6f);
  EXPECT_NEAR(x[j0 + 5][1], m.joints.q_now[5] + 0.2f * kDt, 1e-6f);
  EXPECT_NEAR(x[j0 + 0][2], m.joints.q_now[0] - 0.1f * kDt, 1e-6f);
  EXPECT_NEAR(x[j0 + 4][3], m.joints.q_now[4] - 0.1f * kDt, 1e-6f);
}

TEST(IbvsJointTerm, AStepBeyondTheBoundsCostsTheTermAndOnlyThat) {
  for (const bool on : {true, false}) {
    const IbvsModel m = model_with_joints(on);
    float x[IbvsModel::kStateDim][kL], v[6][kL], q[kL];
    rest_state(m, x);
    lane_velocities(v);
    m.step<kL>(x, v, kDt);
    // Only the joint rows decide: give every lane the features of lane 0.
    for (int i = 0; i < IbvsModel::kJoint0; ++i)
      for (int l = 1; l < kL; ++l) x[i][l] = x[i][0];
    m.cost<kL>(x, q);
    const float extra = on ? m.joints.cost : 0.0f;
    EXPECT_FLOAT_EQ(q[1] - q[0], extra) << "q0 beyond q_hi, term " << on;
    EXPECT_FLOAT_EQ(q[2] - q[0], 0.0f) << "q0 moving inside, term " << on;
    EXPECT_FLOAT_EQ(q[3] - q[0], extra) << "q4 beyond q_lo, term " << on;
    EXPECT_LT(q[0], 1e3f);  // at the goal: the features cost almost nothing
  }
}
