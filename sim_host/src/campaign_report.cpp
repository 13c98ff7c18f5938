// Episode records (JSON lines) and the campaign's Markdown report (campaign.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "mppi_vs/sim/campaign.hpp"

namespace mppi_vs::sim {

namespace {

std::string num(double x, const char* fmt = "%.9g") {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// The raw text of "key": in a flat JSON object (up to the next ',' or '}'),
// without quotes for strings; nullopt if absent.
std::optional<std::string> field(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const auto at = line.find(k);
  if (at == std::string::npos) return std::nullopt;
  size_t b = at + k.size();
  if (b < line.size() && line[b] == '"') {
    const auto e = line.find('"', b + 1);
    if (e == std::string::npos) return std::nullopt;
    return line.substr(b + 1, e - b - 1);
  }
  const auto e = line.find_first_of(",}", b);
  if (e == std::string::npos) return std::nullopt;
  return line.substr(b, e - b);
}

// A string value: it must be quoted (found by the fuzzer: "failure":x"none").
std::optional<std::string> quoted_field(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\":\"";
  const auto at = line.find(k);
  if (at == std::string::npos) return std::nullopt;
  const auto b = at + k.size(), e = line.find('"', b);
  if (e == std::string::npos) return std::nullopt;
  return line.substr(b, e - b);
}

bool get_int(const std::string& line, const char* key, int& out) {
  const auto v = field(line, key);
  if (!v) return false;
  char* end = nullptr;
  out = static_cast<int>(std::strtol(v->c_str(), &end, 10));
  return !v->empty() && *end == '\0';
}

bool get_double(const std::string& line, const char* key, double& out) {
  const auto v = field(line, key);
  if (!v) return false;
  char* end = nullptr;
  out = std::strtod(v->c_str(), &end);
  return !v->empty() && *end == '\0' && std::isfinite(out);
}

bool get_bool(const std::string& line, const char* key, bool& out) {
  const auto v = field(line, key);
  if (!v || (*v != "true" && *v != "false")) return false;
  out = *v == "true";
  return true;
}

const char* tf(bool b) { return b ? "true" : "false"; }

}  // namespace

EpisodeRecord make_record(const EpisodeKey& key, const TaskSpec& spec, const EpisodeResult& r, double wall_s,
                          const std::string& extra) {
  EpisodeRecord e;
  e.key = key;
  e.scheme = scheme_name(spec.scheme);
  e.success = r.success;
  e.failure = r.failure;
  e.r_lm = r.r_lm;
  e.p_out = r.p_out;
  e.r_jl = r.r_jl;
  e.joint_limit_stop_steps = r.joint_limit_stop_steps;
  e.convergence_time_s = r.convergence_time_s;
  e.final_translation_error_m = r.final_translation_error_m;
  e.final_rotation_error_deg = r.final_rotation_error_deg;
  e.steps = r.steps;
  e.stopped_early = r.stopped_early;
  e.commands_finite = r.commands_finite;
  e.max_abs_v = r.max_abs_v;
  e.max_abs_w = r.max_abs_w;
  e.faulted_steps = r.faulted_steps;
  e.wall_s = wall_s;
  e.extra = extra;
  return e;
}

std::string to_json_line(const EpisodeRecord& r) {
  std::string s = "{\"test\":" + std::to_string(r.key.test) + ",\"pose\":" + std::to_string(r.key.pose);
  s += ",\"scheme\":\"" + r.scheme + "\",\"success\":" + tf(r.success) + ",\"failure\":\"" + r.failure + "\"";
  s += ",\"r_lm\":" + std::string(tf(r.r_lm)) + ",\"p_out\":" + tf(r.p_out) + ",\"r_jl\":" + tf(r.r_jl);
  s += ",\"joint_limit_stop_steps\":" + std::to_string(r.joint_limit_stop_steps);
  s += ",\"convergence_time_s\":" + (r.convergence_time_s ? num(*r.convergence_time_s) : std::string("null"));
  s += ",\"final_translation_error_m\":" + num(r.final_translation_error_m);
  s += ",\"final_rotation_error_deg\":" + num(r.final_rotation_error_deg);
  s += ",\"steps\":" + std::to_string(r.steps) + ",\"stopped_early\":" + tf(r.stopped_early);
  s += ",\"commands_finite\":" + std::string(tf(r.commands_finite)) + ",\"max_abs_v\":" + num(r.max_abs_v) +
       ",\"max_abs_w\":" + num(r.max_abs_w) + ",\"faulted_steps\":" + std::to_string(r.faulted_steps);
  // Only when set, so that the paper-parameter lines keep their bytes; the
  // flags hold no '"' or '\\' (the command line refuses them).
  if (!r.extra.empty()) s += ",\"extra\":\"" + r.extra + "\"";
  s += ",\"wall_s\":" + num(r.wall_s, "%.3f") + "}";
  return s;
}

bool parse_json_line(const std::string& line, EpisodeRecord& r) {
  r = EpisodeRecord{};  // the optional fields default when absent
  const auto scheme = quoted_field(line, "scheme"), failure = quoted_field(line, "failure");
  const auto conv = field(line, "convergence_time_s");
  if (!scheme || !failure || !conv || !parse_scheme(*scheme)) return false;
  if (*failure != "none" && *failure != "r_lm" && *failure != "p_out" && *failure != "r_jl") return false;
  r.scheme = *scheme;
  r.failure = *failure;
  double t = 0.0;
  if (*conv == "null") {
    r.convergence_time_s.reset();
  } else if (get_double(line, "convergence_time_s", t)) {
    r.convergence_time_s = t;
  } else {
    return false;
  }
  // Optional fields, for older files: the --extra flags (absent: none), and
  // those added with the fault runs.
  if (field(line, "extra")) {
    const auto extra = quoted_field(line, "extra");
    if (!extra || extra->empty()) return false;
    r.extra = *extra;
  }
  if (field(line, "commands_finite") &&
      !(get_bool(line, "commands_finite", r.commands_finite) && get_double(line, "max_abs_v", r.max_abs_v) &&
        get_double(line, "max_abs_w", r.max_abs_w) && get_int(line, "faulted_steps", r.faulted_steps)))
    return false;
  return get_int(line, "test", r.key.test) && get_int(line, "pose", r.key.pose) &&
         get_bool(line, "success", r.success) && get_bool(line, "r_lm", r.r_lm) && get_bool(line, "p_out", r.p_out) &&
         get_bool(line, "r_jl", r.r_jl) && get_int(line, "joint_limit_stop_steps", r.joint_limit_stop_steps) &&
         get_double(line, "final_translation_error_m", r.final_translation_error_m) &&
         get_double(line, "final_rotation_error_deg", r.final_rotation_error_deg) && get_int(line, "steps", r.steps) &&
         get_bool(line, "stopped_early", r.stopped_early) && get_double(line, "wall_s", r.wall_s);
}

bool read_records(const std::vector<std::string>& paths, std::vector<EpisodeRecord>& out, std::string& err) {
  std::map<EpisodeKey, EpisodeRecord> by_key;
  std::map<int, std::string> extra_of_test;
  for (const std::string& path : paths) {
    std::ifstream f(path);
    if (!f) return err = "cannot read " + path, false;
    int n = 0;
    for (std::string line; std::getline(f, line);) {
      ++n;
      if (line.empty()) continue;
      EpisodeRecord r;
      if (!parse_json_line(line, r)) return err = path + ":" + std::to_string(n) + ": not an episode record", false;
      const auto flags = extra_of_test.emplace(r.key.test, r.extra).first;
      if (flags->second != r.extra)
        return err = path + ":" + std::to_string(n) + ": test " + std::to_string(r.key.test) +
                     " mixes episodes run with different --extra flags (\"" + flags->second + "\", \"" + r.extra +
                     "\")",
               false;
      by_key.emplace(r.key, r);
    }
  }
  out.clear();
  for (const auto& kv : by_key) out.push_back(kv.second);
  return true;
}

}  // namespace mppi_vs::sim
