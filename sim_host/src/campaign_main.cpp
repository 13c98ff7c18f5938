// mppi_vs_campaign: runs the paper's evaluation (tests x poses) in parallel,
// writes one JSON line per episode and a Markdown report. See --help.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "campaign_cli.hpp"
#include "mppi_vs/sim/campaign.hpp"

namespace mppi_vs::sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string hms(double s) {
  const long t = static_cast<long>(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

// Shared state of the workers: the plan, the output and the progress line.
struct Run {
  Run(const CampaignOptions& o, const std::vector<CampaignTest>& t, const std::vector<CampaignPose>& p)
      : opt(o), tests(t), poses(p) {}
  const CampaignOptions& opt;
  const std::vector<CampaignTest>& tests;
  const std::vector<CampaignPose>& poses;
  std::vector<EpisodeKey> todo;
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::ostream* out = nullptr;
  size_t done = 0, successes = 0, errors = 0;
  Clock::time_point t0 = Clock::now();

  const CampaignTest& test(int id) const {
    for (const CampaignTest& t : tests)
      if (t.id == id) return t;
    return tests.front();  // unreachable: ids come from the tests file
  }

  void progress() const {
    if (!opt.progress) return;
    const double frac = static_cast<double>(done) / static_cast<double>(todo.size());
    const int width = 30, filled = static_cast<int>(frac * width);
    const double elapsed = seconds_since(t0);
    const std::string eta =
        done ? hms(elapsed / static_cast<double>(done) * static_cast<double>(todo.size() - done)) : std::string("?");
    std::fprintf(stderr, "\r[%s%s] %zu/%zu episodes, %zu successes, elapsed %s, eta %s ",
                 std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), '.').c_str(), done, todo.size(), successes,
                 hms(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
  }

  void run_one(const EpisodeKey& key) {
    TaskSpec spec = test(key.test).spec;
    spec.oMc_init = poses[static_cast<size_t>(key.pose - 1)].oMc;
    spec.seed = spec.mppi.seed = episode_seed(spec.seed, key.pose);
    spec.early_stop = opt.early_stop;
    spec.early_stop_hold_s = opt.hold_s;
    spec.board_image = opt.board_image;
    std::string err;
    const Clock::time_point start = Clock::now();
    const auto result = run_episode(spec, nullptr, &err);
    const double wall = seconds_since(start);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (!result) {
      ++errors;
      std::fprintf(stderr, "\nmppi_vs_campaign: test %d pose %d: %s\n", key.test, key.pose, err.c_str());
    } else {
      successes += result->success;
      *out << to_json_line(make_record(key, spec, *result, wall, opt.extra_args)) << "\n" << std::flush;
    }
    progress();
  }

  void worker() {
    for (size_t i = next++; i < todo.size(); i = next++) run_one(todo[i]);
  }
};

// The episodes of the plan not yet in the output file (resume). False with
// the reason in err if the file cannot be read back or holds episodes of a
// planned test run with other --extra flags (appending would mix two
// variants in one test).
bool remaining(const std::vector<EpisodeKey>& plan, const std::string& out_path, const std::string& extra,
               std::vector<EpisodeKey>& todo, std::string& err) {
  std::vector<EpisodeRecord> have;
  std::set<EpisodeKey> done;
  std::set<int> planned_tests;
  for (const EpisodeKey& k : plan) planned_tests.insert(k.test);
  if (!out_path.empty() && std::ifstream(out_path)) {
    if (!read_records({out_path}, have, err)) return false;
    const auto other = std::find_if(have.begin(), have.end(), [&](const EpisodeRecord& r) {
      return planned_tests.count(r.key.test) && r.extra != extra;
    });
    if (other != have.end())
      return err = out_path + " holds episodes run with --extra \"" + other->extra + "\", not \"" + extra + "\"", false;
    for (const EpisodeRecord& r : have) done.insert(r.key);
  }
  todo.clear();
  for (const EpisodeKey& k : plan)
    if (!done.count(k)) todo.push_back(k);
  return true;
}

int write_report(const CampaignOptions& opt, const std::vector<CampaignTest>& tests, size_t n_poses,
                 const std::vector<std::string>& inputs) {
  std::vector<EpisodeRecord> records;
  std::string err;
  if (!read_records(inputs, records, err)) return std::fprintf(stderr, "mppi_vs_campaign: %s\n", err.c_str()), 1;
  std::vector<CampaignTest> shown;
  for (const CampaignTest& t : tests)
    if (std::find(opt.test_ids.begin(), opt.test_ids.end(), t.id) != opt.test_ids.end()) shown.push_back(t);
  std::vector<EpisodeRecord> kept;
  for (const EpisodeRecord& r : records)
    if (std::find(opt.test_ids.begin(), opt.test_ids.end(), r.key.test) != opt.test_ids.end()) kept.push_back(r);
  std::ofstream f(opt.report_path);
  f << campaign_report(shown, kept, static_cast<int>(n_poses));
  if (!f) return std::fprintf(stderr, "mppi_vs_campaign: cannot write %s\n", opt.report_path.c_str()), 1;
  return 0;
}

int run_campaign(const CampaignOptions& opt, const std::vector<CampaignTest>& tests,
                 const std::vector<CampaignPose>& poses) {
  Run run(opt, tests, poses);
  std::string err;
  if (!remaining(plan_episodes(opt.test_ids, opt.pose_ids, opt.shard_index, opt.shard_count), opt.out_path,
                 opt.extra_args, run.todo, err))
    return std::fprintf(stderr, "mppi_vs_campaign: %s\n", err.c_str()), 1;
  std::ofstream file;
  if (!opt.out_path.empty()) {
    file.open(opt.out_path, std::ios::app);
    if (!file) return std::fprintf(stderr, "mppi_vs_campaign: cannot write %s\n", opt.out_path.c_str()), 1;
  }
  run.out = opt.out_path.empty() ? &std::cout : &file;
  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(opt.jobs));
  for (int j = 0; j < opt.jobs; ++j) workers.emplace_back([&run] { run.worker(); });
  for (std::thread& w : workers) w.join();
  if (opt.progress) std::fputc('\n', stderr);
  if (run.errors) return std::fprintf(stderr, "mppi_vs_campaign: %zu episodes could not start\n", run.errors), 1;
  if (!opt.report_path.empty() && !opt.out_path.empty())
    return write_report(opt, tests, opt.pose_ids.size(), {opt.out_path});
  return 0;
}

}  // namespace
}  // namespace mppi_vs::sim

int main(int argc, char** argv) {
  using namespace mppi_vs::sim;
  CampaignOptions opt;
  std::string err;
  opt.progress = isatty(2) != 0;
  const CliParse parsed = parse_campaign_cli(argc, argv, opt, err);
  if (parsed == CliParse::kHelp) return std::fputs(campaign_help(), stdout), 0;
  if (parsed == CliParse::kError)
    return std::fprintf(stderr, "mppi_vs_campaign: %s\nTry 'mppi_vs_campaign --help'.\n", err.c_str()), 2;
  std::vector<CampaignTest> tests;
  std::vector<CampaignPose> poses;
  if (!load_tests(opt.tests_path, opt.extra_args, tests, err) || !load_poses(opt.poses_path, poses, err))
    return std::fprintf(stderr, "mppi_vs_campaign: %s\n", err.c_str()), 2;
  if (!resolve_id_sets(opt, tests, poses.size(), err))
    return std::fprintf(stderr, "mppi_vs_campaign: %s\n", err.c_str()), 2;
  if (opt.merge) return write_report(opt, tests, opt.pose_ids.size(), opt.inputs);
  return run_campaign(opt, tests, poses);
}
