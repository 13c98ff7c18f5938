// The campaign's data files and episode plan (campaign.hpp).
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "mppi_vs/sim/campaign.hpp"
#include "mppi_vs/sim/cli.hpp"
#include "mppi_vs/sim/text_numbers.hpp"

namespace mppi_vs::sim {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Ids and counts: whole integers within +-1e6.
bool to_int(const std::string& s, int& out) {
  long v = 0;
  if (!parse_integer(s, -1000000, 1000000, v)) return false;
  out = static_cast<int>(v);
  return true;
}

// Reads the data lines of a file: no blank lines, no '#' comments, and the
// first remaining line (the header) skipped. Each with its 1-based line number.
void data_lines(std::istream& f, std::vector<std::pair<int, std::string>>& out) {
  bool header = true;
  int n = 0;
  for (std::string line; std::getline(f, line);) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    out.emplace_back(n, t);
  }
}

bool parse_test_row(const std::string& line, const std::string& extra, CampaignTest& t, std::string& why) {
  const std::vector<std::string> f = split(line, ';');
  if (f.size() != 7) return why = "expected 7 ';'-separated fields", false;
  int counts[4] = {0, 0, 0, 0};
  int dashes = 0;  // "-": a row the paper does not report
  for (int i = 0; i < 4; ++i) {
    const std::string c = trim(f[3 + static_cast<size_t>(i)]);
    if (c == "-") {
      ++dashes;
      continue;
    }
    if (!to_int(c, counts[i]) || counts[i] < 0) return why = "bad paper count", false;
  }
  if (dashes != 0 && dashes != 4) return why = "paper counts: four numbers or four '-'", false;
  if (!to_int(trim(f[0]), t.id) || t.id < 1) return why = "bad test id", false;
  t.description = trim(f[1]);
  t.args = trim(f[2]);
  t.paper = PaperRow{counts[0], counts[1], counts[2], counts[3], dashes == 0};
  CliOptions opt;
  opt.spec.oMc_desired = paper_desired_pose_1<double>();
  std::vector<std::string> tokens = words(t.args);
  const std::vector<std::string> more = words(extra);
  tokens.insert(tokens.end(), more.begin(), more.end());
  if (!apply_task_flags(tokens, opt, why)) return false;
  if (!opt.have_scheme) return why = "no --scheme", false;
  if (opt.have_init) return why = "--init belongs to the poses file", false;
  t.spec = opt.spec;
  return true;
}

}  // namespace

bool load_tests(std::istream& in, const std::string& path, const std::string& extra_args,
                std::vector<CampaignTest>& tests, std::string& err) {
  std::vector<std::pair<int, std::string>> lines;
  data_lines(in, lines);
  std::set<int> ids;
  for (const auto& [n, line] : lines) {
    CampaignTest t;
    std::string why;
    if (!parse_test_row(line, extra_args, t, why) || !ids.insert(t.id).second) {
      err = path + ":" + std::to_string(n) + ": " + (why.empty() ? "repeated test id" : why);
      return false;
    }
    tests.push_back(t);
  }
  if (tests.empty()) return err = path + ": no tests", false;
  return true;
}

bool load_tests(const std::string& path, const std::string& extra_args, std::vector<CampaignTest>& tests,
                std::string& err) {
  std::ifstream f(path);
  if (!f) return err = "cannot read " + path, false;
  return load_tests(f, path, extra_args, tests, err);
}

bool load_poses(std::istream& in, const std::string& path, std::vector<CampaignPose>& poses, std::string& err) {
  std::vector<std::pair<int, std::string>> lines;
  data_lines(in, lines);
  for (const auto& [n, line] : lines) {
    const std::vector<std::string> f = split(line, ',');
    CampaignPose p;
    bool ok = f.size() == 7 && to_int(trim(f[0]), p.id) && p.id == static_cast<int>(poses.size()) + 1;
    for (size_t i = 0; ok && i < 6; ++i)  // |t| <= 100 m, |theta-u| <= 360 deg
      ok = parse_double(trim(f[i + 1]), p.paper_numbers[i]) && std::abs(p.paper_numbers[i]) <= (i < 3 ? 100.0 : 360.0);
    if (!ok)
      return err = path + ":" + std::to_string(n) +
                   ": expected id (1, 2, ... in order) and 6 numbers (|t| <= 100 m, |theta-u| <= 360 deg)",
             false;
    const double* q = p.paper_numbers;
    p.oMc = pose_from_paper(q[0], q[1], q[2], q[3], q[4], q[5]);
    poses.push_back(p);
  }
  if (poses.empty()) return err = path + ": no poses", false;
  return true;
}

bool load_poses(const std::string& path, std::vector<CampaignPose>& poses, std::string& err) {
  std::ifstream f(path);
  if (!f) return err = "cannot read " + path, false;
  return load_poses(f, path, poses, err);
}

std::optional<std::vector<int>> parse_id_set(const std::string& text, int max_id) {
  std::set<int> ids;
  if (text == "all") {
    for (int i = 1; i <= max_id; ++i) ids.insert(i);
  } else {
    for (const std::string& part : split(text, ',')) {
      const auto dash = part.find('-');
      int a = 0, b = 0;
      bool ok = false;
      if (dash == std::string::npos) {
        ok = to_int(part, a);
        b = a;
      } else {
        ok = to_int(part.substr(0, dash), a) && to_int(part.substr(dash + 1), b);
      }
      if (!ok || a < 1 || b > max_id || a > b) return std::nullopt;
      for (int i = a; i <= b; ++i) ids.insert(i);
    }
  }
  if (ids.empty()) return std::nullopt;
  return std::vector<int>(ids.begin(), ids.end());
}

std::vector<EpisodeKey> plan_episodes(const std::vector<int>& tests, const std::vector<int>& poses, int shard_index,
                                      int shard_count) {
  std::vector<EpisodeKey> plan;
  long n = 0;
  for (int t : tests)
    for (int p : poses) {
      if (n % shard_count == shard_index - 1) plan.push_back(EpisodeKey{t, p});
      ++n;
    }
  return plan;
}

}  // namespace mppi_vs::sim
