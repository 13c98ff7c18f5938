// The paper's simulated evaluation (Section IV, Table II) as data and
// functions: the test and pose files, the episode plan and its shards, one
// JSON line per episode, and the Markdown report beside the paper's numbers.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

/// The paper's Table II row of a test: counts over its 120 poses.
struct PaperRow {
  int r_lm = 0, p_out = 0, r_jl = 0, n_success = 0;
  bool reported = true;  ///< false for a row the paper does not have (counts written "-")
};

/// One row of the tests file: id;description;mppi_vs_sim flags;paper counts.
struct CampaignTest {
  int id = 0;
  std::string description;
  std::string args;  ///< flags as written in the file
  PaperRow paper;
  TaskSpec spec;  ///< the flags applied to a default task (no initial pose yet)
};

/// One row of the poses file: the camera pose in the object frame.
struct CampaignPose {
  int id = 0;
  double paper_numbers[6] = {};  ///< tx ty tz [m], theta-u [deg], as written
  Pose<double> oMc;
};

/// Parses the tests file (see sim_host/data/campaign/tests.csv); every row's
/// flags are checked with the mppi_vs_sim parser, and extra_args (e.g. a smoke
/// campaign's "--samples 32 --horizon 20 --duration 2") are applied after
/// them. False with "file:line: reason" in err.
bool load_tests(const std::string& path, const std::string& extra_args, std::vector<CampaignTest>& tests,
                std::string& err);
bool load_poses(const std::string& path, std::vector<CampaignPose>& poses, std::string& err);
/// The same from a stream; path only names it in messages.
bool load_tests(std::istream& in, const std::string& path, const std::string& extra_args,
                std::vector<CampaignTest>& tests, std::string& err);
bool load_poses(std::istream& in, const std::string& path, std::vector<CampaignPose>& poses, std::string& err);

/// Parses "all" or a list of ids and ranges ("1-5,8,26-28") of ids in 1..max.
std::optional<std::vector<int>> parse_id_set(const std::string& text, int max_id);

struct EpisodeKey {
  int test = 0, pose = 0;
  bool operator<(const EpisodeKey& o) const { return test != o.test ? test < o.test : pose < o.pose; }
  bool operator==(const EpisodeKey& o) const { return test == o.test && pose == o.pose; }
};

/// The episodes of tests x poses in (test, pose) order; shard i of n (1-based)
/// keeps every n-th, starting at the i-th, so shards are disjoint, cover the
/// plan and get the same mix of tests.
std::vector<EpisodeKey> plan_episodes(const std::vector<int>& tests, const std::vector<int>& poses, int shard_index,
                                      int shard_count);

/// The seed of an episode's MPPI streams and sensor noise: 1000 x the test's
/// --seed (default 1) + the pose id. Poses get independent noise (with one
/// seed for all, the noise-driven last phase of MPPI made different poses
/// converge at the same instant); tests share it per pose (common random
/// numbers, which sharpen comparisons between tests).
inline std::uint64_t episode_seed(std::uint64_t test_seed, int pose_id) {
  return test_seed * 1000u + static_cast<std::uint64_t>(pose_id);
}

/// One episode's outcome as the campaign records it.
struct EpisodeRecord {
  EpisodeKey key;
  std::string scheme;
  bool success = false;
  std::string failure = "none";  ///< exclusive class (EpisodeResult): none, r_lm, p_out, r_jl
  bool r_lm = false, p_out = false, r_jl = false;
  int joint_limit_stop_steps = 0;  ///< steps stopped on a joint limit, whatever the outcome
  std::optional<double> convergence_time_s;
  double final_translation_error_m = 0.0, final_rotation_error_deg = 0.0;
  int steps = 0;
  bool stopped_early = false;
  bool commands_finite = true;                      ///< every command finite (under faults)
  double max_abs_v = 0.0, max_abs_w = 0.0;          ///< largest commanded |v_i| [m/s], |w_i| [rad/s]
  int faulted_steps = 0;                            ///< periods whose status was not ok
  std::optional<FeaturePathCounts> feature_path;    ///< absent in lines written before it
  double wall_s = 0.0;                              ///< host time of the episode [s]
  std::string extra;                                ///< the --extra flags it ran with ("" for none)
  std::optional<EpisodeResult::BoardTiming> board;  ///< --board: the board's compute times
};

EpisodeRecord make_record(const EpisodeKey& key, const TaskSpec& spec, const EpisodeResult& r, double wall_s,
                          const std::string& extra);
std::string to_json_line(const EpisodeRecord& r);
/// Reads a line written by to_json_line; false if it is not one.
bool parse_json_line(const std::string& line, EpisodeRecord& r);

/// Reads JSON-line files, one record per (test, pose): a repeated key keeps
/// the first. False with the reason in err (unreadable file, bad line, a
/// test whose episodes ran with different --extra flags).
bool read_records(const std::vector<std::string>& paths, std::vector<EpisodeRecord>& out, std::string& err);

/// The Markdown report of the records (sorted by key), every test of the file
/// beside its paper row. Deterministic in the records' outcomes: wall times
/// appear only in the final "## Timing" section.
std::string campaign_report(const std::vector<CampaignTest>& tests, std::vector<EpisodeRecord> records,
                            int poses_planned);

}  // namespace mppi_vs::sim
