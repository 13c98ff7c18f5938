// The board in the loop (processor-in-the-loop): the product image
// (platform/board/board_image.cpp) under qemu-system-arm's mps2-an500, its
// UART0 (the joint link, joint_link.hpp) and UART1 (the feature link,
// feature_link.hpp) on Unix sockets, driven in lockstep by the simulated
// world. Once: the target and the MPPI seed. Each period: the features frame, if the sensor
// delivers one, then (once QEMU has taken every byte of it, so that the
// frame is on the board before the period starts) the answer to the
// board's joint request with the joints and the twist the robot executed;
// then the host waits for the command and its report. Every wait is
// bounded; a dead or hung image is an error, and QEMU is always killed and
// reaped.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mppi_vs/platform/joint_link.hpp"
#include "mppi_vs/sim/task.hpp"

namespace mppi_vs::sim {

/// What the board did in one period.
struct BoardTick {
  Status status = Status::kOk;
  Vec6<float> command = Vec6<float>::Zero();  ///< the twist on the line [m/s, rad/s]
  std::uint64_t compute_ns = 0;               ///< the step's time on the board's clock (timing model) [ns]
};

/// Empty if the task runs what the board image has compiled in (MPPI-IBVS
/// CASE #0 at the board's size, default profile with the joint-limit term,
/// the paper camera without calibration error, 20 ms periods); else why not.
std::string board_configuration_mismatch(const TaskSpec& spec);

class BoardLink {
 public:
  /// Starts QEMU on the image and connects both links; nullptr (and why in
  /// error) if it cannot.
  static std::unique_ptr<BoardLink> start(const std::string& image, std::string* error);
  ~BoardLink();
  BoardLink(const BoardLink&) = delete;
  BoardLink& operator=(const BoardLink&) = delete;

  /// The target and the seed of the controller's random streams.
  bool send_target(const VisualTarget<float>& target, std::uint64_t seed, std::string* error);
  /// Period k (k counts from 0 with each call): frame (nullptr: none this
  /// period), the joints q [m, rad] and the twist executed over the last
  /// period [m/s, rad/s]. nullopt with the reason in error if the board did
  /// not answer in time or broke the protocol.
  std::optional<BoardTick> period(const FeatureFrame<float>* frame, const Vec6<double>& q, const Vec6<float>& executed,
                                  std::string* error);

 private:
  BoardLink() = default;
  bool write_all(int fd, const std::uint8_t* p, std::size_t n, std::string* error);
  bool wait_taken(int fd, std::string* error);
  // Reads the joint link until done() or the period's time is up.
  template <class Done>
  bool pump(Done&& done, const char* waiting_for, std::string* error);
  std::string failure(const std::string& what);

  pid_t qemu_ = -1;
  int joint_fd_ = -1, feature_fd_ = -1;
  std::string dir_, log_path_;
  platform::joint_link::RequestDecoder requests_;
  platform::joint_link::CommandDecoder commands_;
  platform::joint_link::ReportDecoder reports_;
  std::uint32_t period_ = 0;
  int requests_seen_ = 0;  // requests 0 .. requests_seen_ - 1 have come (numbers mod 2^16)
  bool have_command_ = false, have_report_ = false;
  BoardTick tick_;
};

}  // namespace mppi_vs::sim
