#include "mppi_vs/sim/board_compare.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "mppi_vs/sim/report.hpp"

namespace mppi_vs::sim {

namespace {
// The twist as the board sent it: every command is a float widened to double.
std::string twist_text(const Vec6<double>& v) {
  std::string s;
  char buf[32];
  for (int i = 0; i < 6; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.9g", i ? " " : "", v(i));
    s += buf;
  }
  return s;
}

bool same_bits(const Vec6<double>& a, const Vec6<double>& b) {
  for (int i = 0; i < 6; ++i) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a(i), sizeof x);
    std::memcpy(&y, &b(i), sizeof y);
    if (x != y) return false;
  }
  return true;
}

// The summary less the fields that time the controller, and the weights'
// temperature, which the board does not report.
nlohmann::json untimed_summary(const TaskSpec& spec, const EpisodeResult& r) {
  nlohmann::json j = nlohmann::json::parse(summary_json(spec, r));
  j.erase("max_compute_ms");
  j.erase("board");
  j.erase("temperature");
  return j;
}
}  // namespace

std::string compare_with_host(const std::vector<TrajectorySample>& board, const EpisodeResult& board_result,
                              const std::vector<TrajectorySample>& host, const EpisodeResult& host_result,
                              const TaskSpec& spec) {
  const std::size_t n = std::min(board.size(), host.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (same_bits(board[k].v_c, host[k].v_c) && board[k].status == host[k].status) continue;
    return "MISMATCH at period " + std::to_string(k) + " (t = " + std::to_string(host[k].t) + " s): board " +
           twist_text(board[k].v_c) + " status " + to_string(board[k].status) + "; host " + twist_text(host[k].v_c) +
           " status " + to_string(host[k].status);
  }
  if (board.size() != host.size())
    return "MISMATCH: the board's episode has " + std::to_string(board.size()) + " periods, the host's " +
           std::to_string(host.size());
  TaskSpec host_spec = spec;
  host_spec.board_image.clear();
  const nlohmann::json b = untimed_summary(spec, board_result), h = untimed_summary(host_spec, host_result);
  if (b != h) return "MISMATCH in the summary: board " + b.dump() + "; host " + h.dump();
  return "IDENTICAL: " + std::to_string(n) +
         " periods, every command's bits and status, and the summary less its timing and temperature fields";
}

}  // namespace mppi_vs::sim
