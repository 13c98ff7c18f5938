#include "campaign_cli.hpp"

#include <algorithm>
#include <thread>

#include "mppi_vs/sim/flag_parser.hpp"
#include "mppi_vs/sim/text_numbers.hpp"

namespace mppi_vs::sim {

const char* campaign_help() {
  return R"(Usage: mppi_vs_campaign [options]
       mppi_vs_campaign --merge --report FILE.md [--tests SET] FILE.jsonl...

Runs the paper's simulated evaluation (Section IV, Table II): every chosen
test on every chosen initial pose, in parallel, one JSON line per episode,
and a Markdown report with our R_LM / P_out / R_JL / N_success / S_rate
beside the paper's and the convergence-time statistics.

Data (defaults: the committed files under sim_host/data/campaign/):
  --tests-file F      tests, one per Table II row:
                      id;description;mppi_vs_sim flags;paper R_LM;P_out;R_JL;N_success
  --poses-file F      initial camera poses oPc: id,tx,ty,tz [m],tux,tuy,tuz [deg]
                      (made by mppi_vs_gen_poses)
  --tests SET         test ids, e.g. all (default), 1-5,8, 26
  --poses SET         pose ids, e.g. all (default), 1-10, 113
  --extra "FLAGS"     mppi_vs_sim flags applied after every test's own, e.g.
                      "--samples 32 --horizon 20 --duration 2" (smoke runs);
                      recorded in each JSON line ("extra") and the report
                      An episode's seed (MPPI streams, sensor noise) is
                      1000 x the test's --seed (default 1) + the pose id.

Running:
  --jobs N            episodes run at once (default: the machine's cores);
                      each MPPI episode uses one thread
  --shard i/N         run only shard i of N (1-based): every N-th episode of
                      the (test, pose) plan, starting at the i-th. Shards are
                      disjoint and together are the whole plan
  --board IMAGE       run every episode's controller in the board image under
                      qemu-system-arm, as mppi_vs_sim --board (one QEMU per
                      job); each JSON line gains "board", its compute times
  --out FILE          append the JSON lines to FILE (default stdout); episodes
                      already in FILE are skipped, so a killed run resumes
  --report FILE       write the Markdown report of FILE's episodes (with --out)
  --no-early-stop     run every episode for its full duration
  --hold S            early-stop hold time [s] (default 10)
  --progress          progress bar on stderr (default: when stderr is a terminal)
  --quiet             no progress bar

Merging: --merge --report FILE.md F1.jsonl F2.jsonl ... joins shard outputs
(a repeated (test, pose) keeps the first) into the report a single run
gives: the report depends only on the episodes' outcomes, and wall times
appear only in its last section.

Early stop (on by default): an episode ends when its outcome is fixed: a
classical law on noise-free features stopped on a joint limit (it then
commands the same twist forever: R_JL); and, heuristically, when an MPPI
robot has sat on a joint limit for the hold time (scored R_JL: the paper's
MPPI-IBVS escaped one after 2.6 s), or when the episode has converged and the
camera pose has met the R_LM test (MSE1 < 1e-5 m^2, MSE2 < 1e-4 rad^2) at
every step for the hold time (scored a success). results/paper-table.md
compares the heuristics with full runs.

JSON line fields: test, pose, scheme, success, failure (none, p_out, r_jl,
r_lm), r_lm, p_out, r_jl (the same class as flags: P_out if a point left the
image; else success if the final pose meets the R_LM test; else R_JL if the
robot stopped on a joint limit at some time; else R_LM),
joint_limit_stop_steps, convergence_time_s (null if never), final_translation_error_m,
final_rotation_error_deg, steps, stopped_early, wall_s.

Spreading shards: GNU parallel on one machine or over ssh,
  parallel mppi_vs_campaign --jobs 1 --shard {}/8 --out shard{}.jsonl ::: $(seq 8)
or a Slurm job array (#SBATCH --array=1-64) running
  mppi_vs_campaign --jobs $SLURM_CPUS_PER_TASK --shard $SLURM_ARRAY_TASK_ID/64 --out shard$SLURM_ARRAY_TASK_ID.jsonl
then: mppi_vs_campaign --merge --report table.md shard*.jsonl

Exit status: 0 when every episode ran, 1 if one could not start or a file
cannot be written, 2 on bad arguments or data files.
)";
}

namespace {

using V = FlagValues;

bool parse_shard(const V& v, CampaignOptions& opt) {
  const std::string s = v.size() == 1 ? v[0] : "";
  const auto slash = s.find('/');
  long i = 0, n = 0;
  if (slash == std::string::npos || !parse_integer(s.substr(0, slash), 1, 1000000, i) ||
      !parse_integer(s.substr(slash + 1), 1, 1000000, n) || i > n)
    return false;
  opt.shard_index = static_cast<int>(i), opt.shard_count = static_cast<int>(n);
  return true;
}

// Without leading and trailing blanks: the flags are compared byte for byte
// on resume, and a script's "$a $b" with an empty $b must not differ.
std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// They go into the JSON lines and the report as they are.
bool printable_flags(const std::string& s) {
  return std::none_of(s.begin(), s.end(), [](char c) {
    return c == '"' || c == '\\' || c == '`' || static_cast<unsigned char>(c) < 0x20 ||
           static_cast<unsigned char>(c) > 0x7e;
  });
}

void add_text_flag(FlagParser& p, const std::string& name, std::string& out) {
  p.add_valued(name, 1, [&out, name](const V& v) {
    if (v.size() != 1 || v[0].empty()) return name + " expects a value";
    return out = v[0], std::string();
  });
}

void add_campaign_flags(FlagParser& p, CampaignOptions& opt) {
  add_text_flag(p, "--tests-file", opt.tests_path);
  add_text_flag(p, "--poses-file", opt.poses_path);
  add_text_flag(p, "--tests", opt.test_set);
  add_text_flag(p, "--poses", opt.pose_set);
  add_text_flag(p, "--out", opt.out_path);
  add_text_flag(p, "--report", opt.report_path);
  add_text_flag(p, "--board", opt.board_image);
  // Its value is mppi_vs_sim flags, "--samples 32 ...": one word, taken even
  // though it starts with "--".
  p.add_one_word("--extra", [&opt](const V& v) -> std::string {
    if (!printable_flags(v.at(0)))
      return "--extra flags may not hold '\"', '\\', '`', control or non-ASCII characters (they go into the JSON "
             "lines and the report as they are)";
    if (v[0].empty()) return "--extra expects a value";
    return opt.extra_args = trimmed(v[0]), std::string();
  });
  p.add_valued("--jobs", 1, [&opt](const V& v) {
    long n = 0;
    if (v.size() != 1 || !parse_integer(v[0], 1, 1024, n)) return std::string("--jobs expects 1..1024");
    return opt.jobs = static_cast<int>(n), std::string();
  });
  p.add_valued("--shard", 1,
               [&opt](const V& v) { return parse_shard(v, opt) ? "" : "--shard expects i/N with 1 <= i <= N"; });
  p.add_valued("--hold", 1, [&opt](const V& v) {
    const bool ok = v.size() == 1 && parse_double(v[0], opt.hold_s) && opt.hold_s >= 0.0 && opt.hold_s <= 1e4;
    return ok ? "" : "--hold expects seconds in [0, 1e4]";
  });
  p.add_switch("--merge", [&opt] { opt.merge = true; });
  p.add_switch("--no-early-stop", [&opt] { opt.early_stop = false; });
  p.add_switch("--progress", [&opt] { opt.progress = true; });
  p.add_switch("--quiet", [&opt] { opt.progress = false; });
  p.add_positionals(opt.inputs);  // --merge's files
}

}  // namespace

CliParse parse_campaign_cli(int argc, char** argv, CampaignOptions& opt, std::string& err) {
  opt.tests_path = std::string(MPPI_VS_CAMPAIGN_DATA) + "/tests.csv";
  opt.poses_path = std::string(MPPI_VS_CAMPAIGN_DATA) + "/poses.csv";
  opt.jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  FlagParser p;
  add_campaign_flags(p, opt);
  const CliParse parsed = p.parse(V(argv + 1, argv + argc), err);
  if (parsed != CliParse::kOk) return parsed;
  if (!opt.merge && !opt.inputs.empty()) return err = "unknown argument '" + opt.inputs.front() + "'", CliParse::kError;
  if (opt.merge && (opt.inputs.empty() || opt.report_path.empty()))
    return err = "--merge needs --report FILE and at least one JSON-line file", CliParse::kError;
  if (!opt.merge && !opt.report_path.empty() && opt.out_path.empty())
    return err = "--report needs --out (the report is made from that file)", CliParse::kError;
  return CliParse::kOk;
}

bool resolve_id_sets(CampaignOptions& opt, const std::vector<CampaignTest>& tests, size_t n_poses, std::string& err) {
  int max_test = 0;
  for (const CampaignTest& t : tests) max_test = std::max(max_test, t.id);
  const auto test_ids = parse_id_set(opt.test_set, max_test);
  const auto pose_ids = parse_id_set(opt.pose_set, static_cast<int>(n_poses));
  if (!test_ids) return err = "--tests: not a set of ids in 1.." + std::to_string(max_test), false;
  if (!pose_ids) return err = "--poses: not a set of ids in 1.." + std::to_string(n_poses), false;
  opt.test_ids.clear();
  for (int id : *test_ids)
    if (std::any_of(tests.begin(), tests.end(), [id](const CampaignTest& t) { return t.id == id; }))
      opt.test_ids.push_back(id);
  opt.pose_ids = *pose_ids;
  return true;
}

}  // namespace mppi_vs::sim
