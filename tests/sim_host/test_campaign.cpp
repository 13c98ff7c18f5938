// The campaign's data files, plan, records and report (sim/campaign.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>

#include "mppi_vs/sim/camera_sim.hpp"
#include "mppi_vs/sim/campaign.hpp"
#include "mppi_vs/sim/robot_sim.hpp"

namespace mppi_vs::sim {
namespace {

const std::string kData = MPPI_VS_CAMPAIGN_DATA;

TEST(CampaignIds, ParsesListsAndRangesAndRejectsTheRest) {
  EXPECT_EQ(parse_id_set("all", 4), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(parse_id_set("5,1-3,2", 8), (std::vector<int>{1, 2, 3, 5}));
  for (const char* bad : {"", "0", "9", "3-2", "a", "1,", "1-", "-2", "1-9"}) EXPECT_FALSE(parse_id_set(bad, 8)) << bad;
}

TEST(CampaignPlan, ShardsAreDisjointAndCoverThePlan) {
  const std::vector<int> tests{1, 4, 6}, poses{1, 2, 3, 4, 5, 6, 7};
  const auto full = plan_episodes(tests, poses, 1, 1);
  ASSERT_EQ(full.size(), 21u);
  std::set<EpisodeKey> seen;
  size_t smallest = full.size(), largest = 0;
  for (int i = 1; i <= 4; ++i) {
    const auto shard = plan_episodes(tests, poses, i, 4);
    smallest = std::min(smallest, shard.size());
    largest = std::max(largest, shard.size());
    for (const EpisodeKey& k : shard) EXPECT_TRUE(seen.insert(k).second) << "episode in two shards";
  }
  EXPECT_EQ(seen, std::set<EpisodeKey>(full.begin(), full.end()));
  EXPECT_LE(largest - smallest, 1u);
}

TEST(CampaignRecords, JsonLineRoundTrips) {
  EpisodeRecord r;
  r.key = {17, 113};
  r.scheme = "mppi-ibvs";
  r.failure = "r_jl";
  r.r_jl = true;
  r.joint_limit_stop_steps = 12;
  r.convergence_time_s = 19.82;
  r.final_translation_error_m = 0.0123;
  r.final_rotation_error_deg = 1.5;
  r.steps = 4500;
  r.stopped_early = true;
  r.commands_finite = false;
  r.max_abs_v = 0.2;
  r.faulted_steps = 7;
  r.wall_s = 12.25;
  EpisodeRecord back;
  ASSERT_TRUE(parse_json_line(to_json_line(r), back));
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.failure, "r_jl");
  EXPECT_TRUE(back.r_jl && !back.r_lm && !back.p_out && !back.success && back.stopped_early);
  EXPECT_EQ(back.joint_limit_stop_steps, 12);
  EXPECT_DOUBLE_EQ(*back.convergence_time_s, 19.82);
  EXPECT_DOUBLE_EQ(back.final_translation_error_m, 0.0123);
  EXPECT_EQ(back.steps, 4500);
  EXPECT_FALSE(back.commands_finite);
  EXPECT_DOUBLE_EQ(back.max_abs_v, 0.2);
  EXPECT_EQ(back.faulted_steps, 7);
  r.convergence_time_s.reset();
  ASSERT_TRUE(parse_json_line(to_json_line(r), back));
  EXPECT_FALSE(back.convergence_time_s);
  EXPECT_FALSE(parse_json_line("{\"test\":1}", back));
}

// A line as the campaign files committed under results/ hold it (written
// before the JSON library, "wall_s" with three decimals).
const char* kCommittedLine =
    R"({"test":10,"pose":2,"scheme":"mppi-ibvs","success":true,"failure":"none","r_lm":false,"p_out":false,)"
    R"("r_jl":false,"joint_limit_stop_steps":0,"convergence_time_s":10.64,"final_translation_error_m":4.22999978e-05,)"
    R"("final_rotation_error_deg":0.00281576825,"steps":1048,"stopped_early":true,"commands_finite":true,)"
    R"("max_abs_v":0.288491011,"max_abs_w":0.534783602,"faulted_steps":0,"extra":"--profile default","wall_s":2.630})";

TEST(CampaignRecords, ACommittedLineReadsAndIsWrittenBackWithTheSameValues) {
  EpisodeRecord r;
  ASSERT_TRUE(parse_json_line(kCommittedLine, r));
  EXPECT_EQ(r.key, (EpisodeKey{10, 2}));
  EXPECT_EQ(r.extra, "--profile default");
  EXPECT_EQ(*r.convergence_time_s, 10.64);
  EXPECT_EQ(r.final_translation_error_m, 4.22999978e-05);
  // Written back: every field with the same text, but for the millisecond
  // clock's trailing zero.
  std::string expected = kCommittedLine;
  expected.replace(expected.find("2.630"), 5, "2.63");
  EXPECT_EQ(to_json_line(r), expected);
}

TEST(CampaignRecords, AnyValidJsonSpellingReadsButWrongTypesAndRangesDoNot) {
  std::string spaced = kCommittedLine;
  for (std::size_t at = 0; (at = spaced.find("\":", at)) != std::string::npos; at += 3) spaced.insert(at + 2, " ");
  EpisodeRecord r;
  ASSERT_TRUE(parse_json_line(spaced, r));
  EXPECT_EQ(r.steps, 1048);
  const auto with = [](const char* from, const char* to) {
    std::string s = kCommittedLine;
    s.replace(s.find(from), std::string(from).size(), to);
    return s;
  };
  EXPECT_FALSE(parse_json_line(with("\"steps\":1048", "\"steps\":\"1048\""), r));
  EXPECT_FALSE(parse_json_line(with("\"steps\":1048", "\"steps\":10.5"), r));
  EXPECT_FALSE(parse_json_line(with("\"pose\":2", "\"pose\":4294967298"), r));  // 2^32 + 2: not an int
  EXPECT_FALSE(parse_json_line(with("\"success\":true", "\"success\":1"), r));
  EXPECT_FALSE(parse_json_line(with("\"failure\":\"none\"", "\"failure\":x\"none\""), r));
  EXPECT_FALSE(parse_json_line(with("\"failure\":\"none\"", "\"failure\":\"lost\""), r));
  EXPECT_FALSE(parse_json_line(with("\"extra\":\"--profile default\"", "\"extra\":\"\""), r));
  EXPECT_FALSE(parse_json_line(std::string(kCommittedLine) + ",", r));
  EXPECT_TRUE(parse_json_line(with("\"convergence_time_s\":10.64", "\"convergence_time_s\":null"), r));
  EXPECT_FALSE(r.convergence_time_s);
}

EpisodeRecord record(int pose, const char* failure, double conv) {
  EpisodeRecord r;
  r.key = {1, pose};
  r.scheme = "mppi-ibvs";
  r.failure = failure;
  r.success = r.failure == "none";
  if (conv > 0) r.convergence_time_s = conv;
  return r;
}

TEST(CampaignReport, CountsExclusiveClassesAndTimesOfSuccesses) {
  CampaignTest t;
  t.id = 1;
  t.description = "MPPI-IBVS CASE #0";
  t.paper = PaperRow{0, 0, 1, 119};
  // Two successes (10 s, 30 s), one of each failure; the r_jl one converged
  // before it failed and must not count in the times.
  const std::vector<EpisodeRecord> recs{record(5, "none", 30.0), record(2, "p_out", 0), record(3, "r_jl", 5.0),
                                        record(4, "r_lm", 0), record(1, "none", 10.0)};
  const std::string md = campaign_report({t}, recs, 5);
  EXPECT_NE(md.find("| 1 | MPPI-IBVS CASE #0 | 5 | 1/1/1/2 | 40.0% | 0/0/1/119 | 99.2% | -59.2 | 20.00 / "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("10.00-30.00"), std::string::npos);
  // The same records in another order give the same report.
  std::vector<EpisodeRecord> shuffled(recs.rbegin(), recs.rend());
  EXPECT_EQ(campaign_report({t}, shuffled, 5), md);
}

// A variant's flags travel with its episodes: written only when set (the
// paper-parameter lines keep their bytes), read back, refused when one test
// would mix two sets, and named in the report.
TEST(CampaignRecords, ExtraFlagsRoundTripAndATestMayNotMixThem) {
  EpisodeRecord plain = record(1, "none", 10.0), variant = record(2, "none", 12.0);
  variant.extra = "--lambda 50 --antithetic";
  EXPECT_EQ(to_json_line(plain).find("extra"), std::string::npos);
  EpisodeRecord back;
  ASSERT_TRUE(parse_json_line(to_json_line(variant), back));
  EXPECT_EQ(back.extra, variant.extra);
  ASSERT_TRUE(parse_json_line(to_json_line(plain), back));
  EXPECT_EQ(back.extra, "");
  const std::string dir = ::testing::TempDir();
  const auto write = [&dir](const char* name, const std::vector<EpisodeRecord>& recs) {
    std::ofstream f(dir + name);
    for (const EpisodeRecord& r : recs) f << to_json_line(r) << "\n";
    return dir + name;
  };
  const std::string a = write("extra_a.jsonl", {variant}), b = write("extra_b.jsonl", {plain});
  std::vector<EpisodeRecord> out;
  std::string err;
  EXPECT_FALSE(read_records({a, b}, out, err));
  EXPECT_NE(err.find("different --extra flags"), std::string::npos) << err;
  EpisodeRecord variant_too = plain;
  variant_too.extra = variant.extra;
  ASSERT_TRUE(read_records({a, write("extra_c.jsonl", {variant_too})}, out, err)) << err;
  ASSERT_EQ(out.size(), 2u);
  CampaignTest t;
  t.id = 1;
  t.description = "MPPI-IBVS CASE #0";
  EXPECT_NE(campaign_report({t}, out, 2).find("- Test 1: `--lambda 50 --antithetic`"), std::string::npos);
  EXPECT_EQ(campaign_report({t}, {plain}, 1).find("extra"), std::string::npos);
  for (const char* name : {"extra_a.jsonl", "extra_b.jsonl", "extra_c.jsonl"}) std::remove((dir + name).c_str());
}

TEST(CampaignFiles, CommittedTestsAreTableTwo) {
  std::vector<CampaignTest> tests;
  std::string err;
  ASSERT_TRUE(load_tests(kData + "/tests.csv", "", tests, err)) << err;
  ASSERT_EQ(tests.size(), 28u);
  for (size_t i = 0; i < tests.size(); ++i) {
    const CampaignTest& t = tests[i];
    EXPECT_EQ(t.id, static_cast<int>(i) + 1);
    // Every Table II row accounts for all 120 poses.
    EXPECT_EQ(t.paper.r_lm + t.paper.p_out + t.paper.r_jl + t.paper.n_success, 120) << t.id;
    EXPECT_DOUBLE_EQ(t.spec.duration_s, is_mppi(t.spec.scheme) ? (t.id == 9 ? 180.0 : 90.0) : 60.0) << t.id;
  }
  EXPECT_EQ(tests[4].spec.mppi.samples, 1000);  // Test 5: t_p = 5 s at 50 Hz, K = 1000
  EXPECT_EQ(tests[4].spec.mppi.horizon, 250);
  EXPECT_EQ(tests[8].spec.mppi.horizon, 50);  // Test 9: t_p = 1 s
  EXPECT_EQ(tests[9].spec.mppi.samples, 100);
  EXPECT_DOUBLE_EQ(tests[10].spec.mppi.w_max, 0.3);
  EXPECT_DOUBLE_EQ(tests[16].spec.calibration.du0, -0.15);
  EXPECT_DOUBLE_EQ(tests[11].spec.oMc_desired.t(1), 0.202);  // Pc2*
  EXPECT_EQ(tests[27].spec.mppi.visibility, mppi::PbvsVisibility::kEq18);
}

TEST(CampaignFiles, BadRowNamesItsLine) {
  const std::string path = testing::TempDir() + "bad_tests.csv";
  std::ofstream(path)
      << "# comment\nid;d;flags;a;b;c;d\n1;ok;--scheme c-ibvs;0;0;0;120\n2;bad;--scheme nope;0;0;0;120\n";
  std::vector<CampaignTest> tests;
  std::string err;
  EXPECT_FALSE(load_tests(path, "", tests, err));
  EXPECT_NE(err.find(":4:"), std::string::npos) << err;
  std::remove(path.c_str());
}

TEST(CampaignFiles, CommittedPosesAreReachableVisibleAndHoldThePaperTasks) {
  std::vector<CampaignPose> poses;
  std::string err;
  ASSERT_TRUE(load_poses(kData + "/poses.csv", poses, err)) << err;
  ASSERT_EQ(poses.size(), 120u);
  const CameraSim camera(CameraIntrinsics<double>::paper(), paper_object_points<double>(), {}, 1);
  for (const CampaignPose& p : poses) {
    for (const auto& limits : {afma6::JointLimits<double>::legacy(), afma6::JointLimits<double>::visp37()}) {
      RobotSimParams params;
      params.limits = limits;
      RobotSim robot(params);
      EXPECT_TRUE(robot.set_camera_pose(p.oMc)) << p.id;
    }
    EXPECT_TRUE(camera.view(p.oMc).all_visible) << p.id;
  }
  EXPECT_DOUBLE_EQ(poses[112].paper_numbers[5], -50.15);  // #113
  EXPECT_DOUBLE_EQ(poses[14].paper_numbers[0], 0.74);     // #15
  EXPECT_DOUBLE_EQ(poses[44].paper_numbers[2], -1.311);   // #45
}

}  // namespace
}  // namespace mppi_vs::sim
