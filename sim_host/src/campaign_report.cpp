// Episode records (JSON lines) and the campaign's Markdown report (campaign.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "mppi_vs/sim/campaign.hpp"
#include "mppi_vs/sim/report.hpp"
#include "mppi_vs/sim/text_numbers.hpp"

namespace mppi_vs::sim {

namespace {

using Json = nlohmann::ordered_json;  // keeps the fields in the order written

bool get_int(const Json& j, const char* key, int& out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_integer()) return false;
  if (it->is_number_unsigned() ? it->get<std::uint64_t>() > std::numeric_limits<int>::max()
                               : it->get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                     it->get<std::int64_t>() > std::numeric_limits<int>::max())
    return false;
  out = it->get<int>();
  return true;
}

bool get_double(const Json& j, const char* key, double& out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return false;
  out = it->get<double>();
  return std::isfinite(out);
}

bool get_bool(const Json& j, const char* key, bool& out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_boolean()) return false;
  out = it->get<bool>();
  return true;
}

std::optional<std::string> get_string(const Json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_string()) return std::nullopt;
  return it->get<std::string>();
}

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
  e.feature_path = r.feature_path;
  e.wall_s = wall_s;
  e.extra = extra;
  e.board = r.board;
  return e;
}

std::string to_json_line(const EpisodeRecord& r) {
  Json j;
  j["test"] = r.key.test;
  j["pose"] = r.key.pose;
  j["scheme"] = r.scheme;
  j["success"] = r.success;
  j["failure"] = r.failure;
  j["r_lm"] = r.r_lm;
  j["p_out"] = r.p_out;
  j["r_jl"] = r.r_jl;
  j["joint_limit_stop_steps"] = r.joint_limit_stop_steps;
  j["convergence_time_s"] = r.convergence_time_s ? Json(to_9_digits(*r.convergence_time_s)) : Json(nullptr);
  j["final_translation_error_m"] = to_9_digits(r.final_translation_error_m);
  j["final_rotation_error_deg"] = to_9_digits(r.final_rotation_error_deg);
  j["steps"] = r.steps;
  j["stopped_early"] = r.stopped_early;
  j["commands_finite"] = r.commands_finite;
  j["max_abs_v"] = to_9_digits(r.max_abs_v);
  j["max_abs_w"] = to_9_digits(r.max_abs_w);
  j["faulted_steps"] = r.faulted_steps;
  if (r.feature_path) j["feature_path"] = feature_path_json(*r.feature_path);
  if (!r.extra.empty()) j["extra"] = r.extra;      // only when set: the paper-parameter lines have none
  j["wall_s"] = std::round(r.wall_s * 1e3) / 1e3;  // [s], to the millisecond
  if (r.board)
    j["board"] = {{"steps", r.board->steps},
                  {"compute_mean_ms", to_9_digits(r.board->mean_ms)},
                  {"compute_p99_ms", to_9_digits(r.board->p99_ms)},
                  {"compute_max_ms", to_9_digits(r.board->max_ms)},
                  {"overruns", r.board->overruns}};
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool parse_json_line(const std::string& line, EpisodeRecord& r) {
  r = EpisodeRecord{};  // the optional fields default when absent
  const Json j = Json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return false;
  const auto scheme = get_string(j, "scheme"), failure = get_string(j, "failure");
  if (!scheme || !failure || !parse_scheme(*scheme)) return false;
  if (*failure != "none" && *failure != "r_lm" && *failure != "p_out" && *failure != "r_jl") return false;
  r.scheme = *scheme;
  r.failure = *failure;
  const auto conv = j.find("convergence_time_s");
  double t = 0.0;
  if (conv == j.end() || !(conv->is_null() || get_double(j, "convergence_time_s", t))) return false;
  if (!conv->is_null()) r.convergence_time_s = t;
  // Optional fields, for older files: the --extra flags (absent: none), and
  // those added with the fault runs.
  if (j.contains("extra")) {
    const auto extra = get_string(j, "extra");
    if (!extra || extra->empty()) return false;
    r.extra = *extra;
  }
  if (j.contains("board")) {
    const Json& b = j["board"];
    EpisodeResult::BoardTiming bt;
    if (!b.is_object() || !get_int(b, "steps", bt.steps) || !get_double(b, "compute_mean_ms", bt.mean_ms) ||
        !get_double(b, "compute_p99_ms", bt.p99_ms) || !get_double(b, "compute_max_ms", bt.max_ms) ||
        !get_int(b, "overruns", bt.overruns))
      return false;
    r.board = bt;
  }
  if (j.contains("feature_path")) {
    FeaturePathCounts c;
    if (!parse_feature_path(j["feature_path"], c)) return false;
    r.feature_path = c;
  }
  if (j.contains("commands_finite") &&
      !(get_bool(j, "commands_finite", r.commands_finite) && get_double(j, "max_abs_v", r.max_abs_v) &&
        get_double(j, "max_abs_w", r.max_abs_w) && get_int(j, "faulted_steps", r.faulted_steps)))
    return false;
  return get_int(j, "test", r.key.test) && get_int(j, "pose", r.key.pose) && get_bool(j, "success", r.success) &&
         get_bool(j, "r_lm", r.r_lm) && get_bool(j, "p_out", r.p_out) && get_bool(j, "r_jl", r.r_jl) &&
         get_int(j, "joint_limit_stop_steps", r.joint_limit_stop_steps) &&
         get_double(j, "final_translation_error_m", r.final_translation_error_m) &&
         get_double(j, "final_rotation_error_deg", r.final_rotation_error_deg) && get_int(j, "steps", r.steps) &&
         get_bool(j, "stopped_early", r.stopped_early) && get_double(j, "wall_s", r.wall_s);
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
