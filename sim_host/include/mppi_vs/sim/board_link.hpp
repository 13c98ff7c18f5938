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
#include <vector>

#include "mppi_vs/firmware/rng.hpp"
#include "mppi_vs/platform/joint_link.hpp"
#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

/// What the board did in one period.
struct BoardTick {
  Status status = Status::kOk;
  Status frame_status = Status::kNoFrame;  ///< why the board used no frame (kOk: it used one)
  PredictionReport prediction;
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
  /// Simulates a faulty line from here on: each frame, in each direction
  /// (features frames and answers to the board; requests, commands and
  /// reports from it), is lost with probability rate, half of the losses
  /// dropped and half with one bit flipped; seeded. The joint controller
  /// answers only the requests it gets and stops the robot for a period
  /// whose command it did not get; the statuses come from the board's raw
  /// reports (the simulator sees both ends of the line).
  void set_line_faults(double rate, std::uint64_t seed);
  const LinkFaultCounts& link_faults() const { return link_; }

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
  enum class LineFate { kDelivered, kDropped, kCorrupted };
  template <class Done>
  bool pump(Done&& done, const char* waiting_for, std::string* error);
  bool take_frames(std::string* error);
  void deliver_to_joint_controller(const std::uint8_t* f, int len);
  LineFate line_fate(std::vector<std::uint8_t>& frame);
  std::string failure(const std::string& what);
  bool qemu_running() const;

  pid_t qemu_ = -1;
  int joint_fd_ = -1, feature_fd_ = -1;
  std::string dir_, log_path_;
  platform::joint_link::RequestDecoder requests_;
  platform::joint_link::CommandDecoder commands_;
  std::uint32_t period_ = 0;
  int requests_seen_ = 0;                            // requests 0 .. requests_seen_ - 1 have come (numbers mod 2^16)
  std::vector<std::uint8_t> raw_;                    // the board's bytes not yet in a complete frame
  std::optional<std::uint16_t> delivered_request_;   // the last request the joint controller got
  bool have_command_ = false, have_report_ = false;  // of the current period, in the raw stream
  BoardTick tick_;
  double fault_rate_ = 0.0;
  Xorshift128Plus rng_;
  LinkFaultCounts link_;
};

}  // namespace mppi_vs::sim
