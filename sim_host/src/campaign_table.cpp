// The campaign's Markdown report: our Table II beside the paper's, and the
// convergence-time statistics (campaign.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "mppi_vs/sim/campaign.hpp"

namespace mppi_vs::sim {

namespace {

struct Tally {
  int n = 0, r_lm = 0, p_out = 0, r_jl = 0, success = 0, early_goal = 0, early_jl = 0;
  std::vector<double> times;  // convergence times of the successes [s]
  double wall_s = 0.0;
  long steps = 0;
  void add(const EpisodeRecord& r) {
    ++n;
    r_lm += r.failure == "r_lm";
    p_out += r.failure == "p_out";
    r_jl += r.failure == "r_jl";
    success += r.success;
    early_goal += r.stopped_early && r.success;
    early_jl += r.stopped_early && !r.success;
    if (r.success && r.convergence_time_s) times.push_back(*r.convergence_time_s);
    wall_s += r.wall_s;
    steps += r.steps;
  }
};

std::string fmt(const char* f, double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string counts(int a, int b, int c, int d) {
  return std::to_string(a) + "/" + std::to_string(b) + "/" + std::to_string(c) + "/" + std::to_string(d);
}

// Quantile q of sorted values (nearest rank).
double quantile(const std::vector<double>& v, double q) {
  const size_t i = static_cast<size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[std::min(i, v.size() - 1)];
}

std::string time_stats(std::vector<double> t) {
  if (t.empty()) return "-";
  std::sort(t.begin(), t.end());
  double sum = 0.0;
  for (double x : t) sum += x;
  return fmt("%.2f", sum / static_cast<double>(t.size())) + " / " + fmt("%.2f", quantile(t, 0.5)) + " / " +
         fmt("%.2f", t.front()) + "-" + fmt("%.2f", t.back());
}

std::string test_rows(const std::vector<CampaignTest>& tests, const std::map<int, Tally>& by_test) {
  std::string s =
      "| # | test | n | ours R_LM/P_out/R_JL/N_success | ours S_rate | paper | paper S_rate | diff [pt] | "
      "conv. time [s] mean / median / range |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const CampaignTest& t : tests) {
    const auto it = by_test.find(t.id);
    const PaperRow& p = t.paper;
    const double paper_rate = 100.0 * p.n_success / 120.0;
    const std::string paper = p.reported
                                  ? counts(p.r_lm, p.p_out, p.r_jl, p.n_success) + " | " + fmt("%.1f%%", paper_rate)
                                  : std::string("- | -");
    s += "| " + std::to_string(t.id) + " | " + t.description + " | ";
    if (it == by_test.end()) {
      s += "0 | - | - | " + paper + " | - | - |\n";
      continue;
    }
    const Tally& a = it->second;
    const double rate = 100.0 * a.success / a.n;
    s += std::to_string(a.n) + " | " + counts(a.r_lm, a.p_out, a.r_jl, a.success) + " | " + fmt("%.1f%%", rate) +
         " | " + paper + " | " + (p.reported ? fmt("%+.1f", rate - paper_rate) : std::string("-")) + " | " +
         time_stats(a.times) + " |\n";
  }
  return s;
}

std::string scheme_rows(const std::map<std::string, Tally>& by_scheme) {
  std::string s =
      "| scheme | episodes | successes | conv. time [s] mean / median / range | p90 [s] |\n|---|---|---|---|---|\n";
  for (const auto& [name, a] : by_scheme) {
    std::vector<double> t = a.times;
    std::sort(t.begin(), t.end());
    s += "| " + name + " | " + std::to_string(a.n) + " | " + std::to_string(a.success) + " | " + time_stats(t) + " | " +
         (t.empty() ? std::string("-") : fmt("%.2f", quantile(t, 0.9))) + " |\n";
  }
  return s;
}

// The tests that ran with --extra flags: variants, not the rows' own settings.
std::string extra_flags_note(const std::vector<EpisodeRecord>& records) {
  std::map<int, std::string> extra;  // read_records keeps one set of flags per test
  for (const EpisodeRecord& r : records)
    if (!r.extra.empty()) extra[r.key.test] = r.extra;
  std::string s;
  for (const auto& [test, flags] : extra) s += "- Test " + std::to_string(test) + ": `" + flags + "`\n";
  return s.empty() ? s : "\nRun with extra mppi_vs_sim flags after the test's own (a variant of the row):\n\n" + s;
}

}  // namespace

std::string campaign_report(const std::vector<CampaignTest>& tests, std::vector<EpisodeRecord> records,
                            int poses_planned) {
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  std::map<int, Tally> by_test;
  std::map<std::string, Tally> by_scheme;
  Tally all;
  for (const EpisodeRecord& r : records) {
    by_test[r.key.test].add(r);
    by_scheme[r.scheme].add(r);
    all.add(r);
  }
  std::string s = "# MPPI-VS campaign: our Table II beside the paper's\n\n";
  s +=
      std::to_string(records.size()) + " episodes over " + std::to_string(by_test.size()) + " tests (" +
      std::to_string(poses_planned) + " poses per test planned). Counts are exclusive: P_out if a point left " +
      "the image (the robot stops); else success if the final pose meets the R_LM test; else R_JL if the robot " +
      "stopped on a joint limit; else R_LM. S_rate = " +
      "N_success / n; the paper's rows are over 120 poses. Convergence times (the first time the error is below 0.6 px "
      "for the image-based schemes, 3 mm otherwise) are over the successes that have one: a success whose final pose "
      "meets the R_LM test without its error ever reaching the threshold has none.\n\n";
  s += test_rows(tests, by_test);
  s += extra_flags_note(records);
  s += "\n## Convergence time per scheme (successful episodes)\n\n" + scheme_rows(by_scheme);
  s += "\n## Early stops\n\n" + std::to_string(all.early_goal) + " episodes ended early at the goal (R_LM test met " +
       "for the hold time after convergence), " + std::to_string(all.early_jl) +
       " stopped on a joint limit (a classical law at once: its outcome is then fixed; MPPI after the hold " +
       "time).\n";
  s += "\n## Timing\n\n" + fmt("%.0f", all.wall_s) + " s of episode wall time in all (" +
       fmt("%.2f", all.wall_s / 3600.0) + " h, summed over parallel workers), " + std::to_string(all.steps) +
       " control steps.\n";
  return s;
}

}  // namespace mppi_vs::sim
