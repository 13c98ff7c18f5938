// Whole classical tasks against ViSP 3.5: vpServo's IBVS and PBVS laws with
// the CURRENT interaction matrix drive the same simulated Afma6 and camera
// (run_episode with a controller of ours around vpServo) as our C-IBVS and
// C-PBVS, on the paper's tasks #113, #45 and #15.
//
// Our laws compute in float (as on the board), vpServo in double, on the same
// float frames. With the true depths (C-IBVS --depth true, and C-PBVS, which
// has no estimate) the two laws are the same function (fu = fv, so the
// pixel and normalized least squares coincide), so the trajectories differ
// only by float rounding: about 6e-8 relative per twist, a few 1e-7 m over
// a servo that contracts errors. 1e-6 m and 1e-6 rad on every sample is
// that bound with a margin, and far below anything a wrong law would give.
// Our C-IBVS default propagates its depths instead (docs/protocol.md): there
// only the outcome, the joint and time of a joint-limit stop and the
// convergence time (within one period) are compared.
#include <gtest/gtest.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>
#include <visp3/vs/vpServo.h>

#include "mppi_vs/sim/controllers.hpp"
#include "mppi_vs/sim/episode.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {
constexpr double kLambda = 0.5;  // [1/s], the paper's classical gain

vpHomogeneousMatrix to_visp(const Pose<float>& M) {
  vpHomogeneousMatrix out;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c) out[r][c] = static_cast<double>(M.R(static_cast<int>(r), static_cast<int>(c)));
    out[r][3] = static_cast<double>(M.t(static_cast<int>(r)));
  }
  return out;
}

Status to_twist(const vpColVector& v, Vec6<float>& v_c) {
  for (unsigned i = 0; i < 6; ++i) v_c(static_cast<int>(i)) = static_cast<float>(v[i]);
  return Status::kOk;
}

// vpServo's eye-in-hand IBVS on the four points: normalized coordinates and
// the true depths of the frame, L = L(s, Z) (CURRENT), v = -lambda pinv(L) e.
struct VispIbvs final : HostController {
  vpServo task;
  vpFeaturePoint p[kNumPoints], pd[kNumPoints];
  CameraIntrinsics<float> cam;

  VispIbvs(const VisualTarget<float>& target, const CameraIntrinsics<float>& cam_hat) : cam(cam_hat) {
    task.setServo(vpServo::EYEINHAND_CAMERA);
    task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
    task.setLambda(kLambda);
    for (std::size_t i = 0; i < kNumPoints; ++i) {
      build(pd[i], target.uv[i], target.cP[i](2));
      task.addFeature(p[i], pd[i]);
    }
  }
  void build(vpFeaturePoint& f, const Vec2<float>& uv, float Z) const {
    f.buildFrom(static_cast<double>((uv(0) - cam.u0) / cam.fu), static_cast<double>((uv(1) - cam.v0) / cam.fv),
                static_cast<double>(Z));
  }
  Status reset(const FeatureFrame<float>&) override { return Status::kOk; }
  Status step(const FeatureFrame<float>& f, std::uint64_t, Vec6<float>& v_c, const Deadline&) override {
    for (std::size_t i = 0; i < kNumPoints; ++i) build(p[i], f.uv[i], f.cP[i](2));
    return to_twist(task.computeControlLaw(), v_c);
  }
  void observe_applied_twist(const Vec6<float>&) override {}
};

// vpServo's PBVS: s = (c*t_c, theta-u of c*R_c), both with s* = 0.
struct VispPbvs final : HostController {
  vpServo task;
  vpFeatureTranslation t{vpFeatureTranslation::cdMc};
  vpFeatureThetaU tu{vpFeatureThetaU::cdRc};
  vpHomogeneousMatrix cdMo;

  explicit VispPbvs(const VisualTarget<float>& target) : cdMo(to_visp(target.cdMo)) {
    task.setServo(vpServo::EYEINHAND_CAMERA);
    task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
    task.setLambda(kLambda);
    task.addFeature(t);
    task.addFeature(tu);
  }
  Status reset(const FeatureFrame<float>&) override { return Status::kOk; }
  Status step(const FeatureFrame<float>& f, std::uint64_t, Vec6<float>& v_c, const Deadline&) override {
    const vpHomogeneousMatrix cdMc = cdMo * to_visp(f.cMo).inverse();
    t.buildFrom(cdMc);
    tu.buildFrom(cdMc);
    return to_twist(task.computeControlLaw(), v_c);
  }
  void observe_applied_twist(const Vec6<float>&) override {}
};

ControllerFactory visp_factory(Scheme s) {
  return [s](const TaskSpec&, const VisualTarget<float>& target, const CameraIntrinsics<float>& cam_hat,
             std::string*) -> std::unique_ptr<HostController> {
    if (s == Scheme::kClassicalIbvs) return std::make_unique<VispIbvs>(target, cam_hat);
    return std::make_unique<VispPbvs>(target);
  };
}

struct Outcome {
  EpisodeResult result;
  std::vector<TrajectorySample> traj;
};

Outcome run(const TaskSpec& spec, const ControllerFactory* make) {
  Outcome r;
  std::string err;
  const auto res = make ? run_episode(spec, *make, &r.traj, &err) : run_episode(spec, &r.traj, &err);
  EXPECT_TRUE(res.has_value()) << err;
  r.result = res.value_or(EpisodeResult{});
  return r;
}

// The first joint-limit stop: its step and the joint on its limit (-1, -1 if none).
std::pair<int, int> first_stop(const Outcome& r, const afma6::JointLimits<double>& limits) {
  for (std::size_t k = 0; k < r.traj.size(); ++k) {
    if (!r.traj[k].joint_limit_stop) continue;
    for (int j = 0; j < 6; ++j)
      if (r.traj[k].q(j) == limits.q_min(j) || r.traj[k].q(j) == limits.q_max(j)) return {static_cast<int>(k), j};
    return {static_cast<int>(k), -1};
  }
  return {-1, -1};
}

struct Task {
  const char* name;
  double pose[6];  // oMc: t [m], theta-u [deg]
};
const Task kTasks[] = {{"113", {0.44, -0.23, -1.35, 10.95, -20.48, -50.15}},
                       {"45", {0.115, -0.197, -1.311, 1.67, -19.58, -109.34}},
                       {"15", {0.74, 0.29, -1.13, 38.69, -11.09, -95.65}}};

TaskSpec task(Scheme s, const Task& t, bool measured_depth) {
  TaskSpec spec;
  spec.scheme = s;
  spec.lambda = kLambda;
  spec.measured_depth = measured_depth;
  spec.oMc_init = pose_from_paper(t.pose[0], t.pose[1], t.pose[2], t.pose[3], t.pose[4], t.pose[5]);
  spec.oMc_desired = paper_desired_pose_1<double>();
  spec.duration_s = 60.0;
  return spec;
}

void expect_same_outcome(const Outcome& ours, const Outcome& visp, const TaskSpec& spec, const char* name) {
  EXPECT_EQ(std::string(ours.result.failure), visp.result.failure) << name;
  EXPECT_EQ(ours.result.success, visp.result.success) << name;
  EXPECT_EQ(first_stop(ours, spec.robot.limits), first_stop(visp, spec.robot.limits)) << name;
  ASSERT_EQ(ours.result.convergence_time_s.has_value(), visp.result.convergence_time_s.has_value()) << name;
  if (ours.result.convergence_time_s) {
    EXPECT_LE(std::abs(*ours.result.convergence_time_s - *visp.result.convergence_time_s), spec.dt + 1e-9) << name;
  }
}

void expect_same_trajectory(const Outcome& ours, const Outcome& visp, const char* name) {
  ASSERT_EQ(ours.traj.size(), visp.traj.size()) << name;
  double dt = 0.0, dq = 0.0;
  for (std::size_t k = 0; k < ours.traj.size(); ++k) {
    dt = std::max(dt, (ours.traj[k].oMc.t - visp.traj[k].oMc.t).cwiseAbs().maxCoeff());
    dq = std::max(dq, (ours.traj[k].q - visp.traj[k].q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dt, 1e-6) << name << ": camera position [m]";
  EXPECT_LT(dq, 1e-6) << name << ": joints [m, rad]";
}
// Our law and vpServo's on every task, both on the true depths: the same
// outcomes and the same trajectories.
void expect_follows_vpservo(Scheme s) {
  const ControllerFactory visp = visp_factory(s);
  for (const Task& t : kTasks) {
    const TaskSpec spec = task(s, t, /*measured_depth=*/s == Scheme::kClassicalIbvs);
    const Outcome ours = run(spec, nullptr), theirs = run(spec, &visp);
    expect_same_outcome(ours, theirs, spec, t.name);
    expect_same_trajectory(ours, theirs, t.name);
  }
}
}  // namespace

TEST(VispTasks, CIbvsWithTrueDepthFollowsVpServoStepForStep) { expect_follows_vpservo(Scheme::kClassicalIbvs); }

TEST(VispTasks, CIbvsWithPropagatedDepthHasVpServosOutcomesStopsAndTimes) {
  const ControllerFactory visp = visp_factory(Scheme::kClassicalIbvs);
  for (const Task& t : kTasks) {
    const Outcome ours = run(task(Scheme::kClassicalIbvs, t, false), nullptr);
    const Outcome theirs = run(task(Scheme::kClassicalIbvs, t, true), &visp);
    expect_same_outcome(ours, theirs, task(Scheme::kClassicalIbvs, t, false), t.name);
  }
}

TEST(VispTasks, CPbvsFollowsVpServoStepForStep) { expect_follows_vpservo(Scheme::kClassicalPbvs); }
