#include "mppi_vs/sim/board_link.hpp"

#include <fcntl.h>
#include <linux/sockios.h>
#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/platform/feature_link.hpp"
#include "mppi_vs/scenario/configs.hpp"

namespace mppi_vs::sim {

namespace {
namespace jl = platform::joint_link;
namespace fl = platform::feature_link;
using Clock = std::chrono::steady_clock;

// Host-time bounds: QEMU's start and the links' connection; one wait of a
// period (the board's step takes tens of ms of host time under QEMU).
constexpr auto kConnectTimeout = std::chrono::seconds(20);
constexpr auto kWaitTimeout = std::chrono::seconds(60);

int listen_on(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.size() >= sizeof a.sun_path) {
    ::close(fd);
    return -1;
  }
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 1) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// The connection on a listening socket, or -1 at the deadline or once the
// child has exited (it is then reaped by BoardLink::failure()).
int accept_by(int listen_fd, Clock::time_point deadline, pid_t child) {
  while (Clock::now() < deadline) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == child)
      return -1;
    pollfd p{listen_fd, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd >= 0) return fd;
    }
  }
  return -1;
}

std::string tail_of(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  const std::string all = s.str();
  return all.size() > 2000 ? all.substr(all.size() - 2000) : all;
}

bool same_vec(const Vec6<double>& a, const Vec6<double>& b) { return (a.array() == b.array()).all(); }
}  // namespace

std::string board_configuration_mismatch(const TaskSpec& spec) {
  if (spec.scheme != Scheme::kMppiIbvs) return "the board image runs mppi-ibvs";
  if (spec.l_case != InteractionCase::kCurrent) return "the board image runs CASE #0 (--case 0)";
  if (spec.mppi.samples != scenario::kBoardSamples || spec.mppi.horizon != scenario::kBoardHorizon)
    return "the board image runs --samples " + std::to_string(scenario::kBoardSamples) + " --horizon " +
           std::to_string(scenario::kBoardHorizon);
  if (spec.dt != 0.02) return "the board image runs 20 ms periods";
  const CalibrationError& c = spec.calibration;
  if (c.df != 0.0 || c.drho_u != 0.0 || c.drho_v != 0.0 || c.du0 != 0.0 || c.dv0 != 0.0)
    return "the board image has the paper camera without calibration error (no --calib)";
  if (spec.measured_depth) return "the board image propagates its depths (no --depth true)";
  if (effective_lambda(spec) != mppi::kPaperLambdaIbvs) return "the board image runs the default lambda";
  // The default profile, field by field (sizes, threads and the seed aside:
  // the seed goes to the board with the target).
  const MppiSpec& m = spec.mppi;
  const MppiSpec d;
  const bool profile = same_vec(m.sigma_u, d.sigma_u) && m.sigma_reading == d.sigma_reading && m.v_max == d.v_max &&
                       m.w_max == d.w_max && m.z_max == d.z_max && m.weighting == d.weighting &&
                       m.keep_nominal_sample == d.keep_nominal_sample && m.antithetic == d.antithetic &&
                       m.joint_limit_term == d.joint_limit_term && m.joint_margin == d.joint_margin &&
                       m.smoothing == d.smoothing && m.ess_fraction == d.ess_fraction && m.lambda_min == d.lambda_min &&
                       m.lambda_max == d.lambda_max && m.ancillary_fraction == d.ancillary_fraction &&
                       m.brake_fraction == d.brake_fraction && m.ancillary_gain == d.ancillary_gain;
  if (!profile) return "the board image runs the default profile as it is (no MPPI option flags)";
  const afma6::JointLimits<double> legacy = afma6::JointLimits<double>::legacy();
  if (!same_vec(spec.robot.limits.q_min, legacy.q_min) || !same_vec(spec.robot.limits.q_max, legacy.q_max))
    return "the board image's joint term is built on the Afma6's limits";
  return "";
}

std::unique_ptr<BoardLink> BoardLink::start(const std::string& image, std::string* error) {
  const auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return std::unique_ptr<BoardLink>{};
  };
  if (::access(image.c_str(), R_OK) != 0) return fail("--board: cannot read the image " + image);
  std::unique_ptr<BoardLink> b(new BoardLink);
  char dir[] = "/tmp/mppi_vs_board.XXXXXX";
  if (!::mkdtemp(dir)) return fail("--board: cannot make a temporary folder");
  b->dir_ = dir;
  b->log_path_ = b->dir_ + "/qemu.log";
  const std::string joint_path = b->dir_ + "/joint.sock", feature_path = b->dir_ + "/feature.sock";
  const int joint_listen = listen_on(joint_path), feature_listen = listen_on(feature_path);
  const auto close_listeners = [&] {
    if (joint_listen >= 0) ::close(joint_listen);
    if (feature_listen >= 0) ::close(feature_listen);
  };
  if (joint_listen < 0 || feature_listen < 0) {
    close_listeners();
    return fail("--board: cannot listen on " + b->dir_);
  }
  const std::vector<std::string> args = {"qemu-system-arm",
                                         "-M",
                                         "mps2-an500",
                                         "-display",
                                         "none",
                                         "-monitor",
                                         "none",
                                         "-chardev",
                                         "socket,id=joint,path=" + joint_path,
                                         "-chardev",
                                         "socket,id=feature,path=" + feature_path,
                                         "-serial",
                                         "chardev:joint",
                                         "-serial",
                                         "chardev:feature",
                                         "-semihosting-config",
                                         "enable=on,target=native",
                                         "-icount",
                                         "shift=0,align=off,sleep=off",
                                         "-kernel",
                                         image};
  std::vector<std::string> all_args = args;
  // A hook for measurements (sim_host/scripts/board-cycles.sh adds QEMU's exec log): extra
  // arguments, separated by spaces.
  if (const char* extra = std::getenv("MPPI_VS_BOARD_QEMU_ARGS")) {
    std::istringstream words(extra);
    for (std::string w; words >> w;) all_args.push_back(w);
  }
  std::vector<char*> argv;
  argv.reserve(all_args.size() + 1);
  for (const std::string& a : all_args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log_fd = ::open(b->log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = log_fd >= 0 && null_fd >= 0 ? ::fork() : -1;
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  if (log_fd >= 0) ::close(log_fd);
  if (null_fd >= 0) ::close(null_fd);
  if (pid < 0) {
    close_listeners();
    return fail("--board: cannot start qemu-system-arm");
  }
  b->qemu_ = pid;
  const auto deadline = Clock::now() + kConnectTimeout;
  b->joint_fd_ = accept_by(joint_listen, deadline, pid);
  b->feature_fd_ = b->joint_fd_ >= 0 ? accept_by(feature_listen, deadline, pid) : -1;
  close_listeners();
  if (b->joint_fd_ < 0 || b->feature_fd_ < 0)
    return fail(
        b->failure("qemu-system-arm did not connect to the links (is it installed? bash .ci/install-deps.sh "
                   "--cross)"));
  return b;
}

BoardLink::~BoardLink() {
  if (joint_fd_ >= 0) ::close(joint_fd_);
  if (feature_fd_ >= 0) ::close(feature_fd_);
  if (qemu_ > 0) {
    // SIGTERM lets QEMU flush its logs; SIGKILL if it has not gone in 5 s.
    ::kill(qemu_, SIGTERM);
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    while (qemu_running() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (qemu_running()) ::kill(qemu_, SIGKILL);
    int st = 0;
    while (::waitpid(qemu_, &st, 0) < 0 && errno == EINTR) {
    }
  }
  if (!dir_.empty()) {
    for (const char* f : {"/joint.sock", "/feature.sock", "/qemu.log"}) ::unlink((dir_ + f).c_str());
    ::rmdir(dir_.c_str());
  }
}

bool BoardLink::qemu_running() const {
  siginfo_t info{};
  return qemu_ > 0 &&
         !(::waitid(P_PID, static_cast<id_t>(qemu_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == qemu_);
}

// The error, with whether QEMU is still running and the end of its output.
std::string BoardLink::failure(const std::string& what) {
  std::string s = "--board: " + what;
  int st = 0;
  if (qemu_ > 0 && ::waitpid(qemu_, &st, WNOHANG) == qemu_) {
    qemu_ = -1;
    s += WIFEXITED(st) ? "; the image exited with status " + std::to_string(WEXITSTATUS(st))
                       : "; qemu-system-arm was killed by signal " + std::to_string(WTERMSIG(st));
  }
  const std::string log = tail_of(log_path_);
  if (!log.empty()) s += "\nqemu-system-arm's output:\n" + log;
  return s;
}

bool BoardLink::write_all(int fd, const std::uint8_t* p, std::size_t n, std::string* error) {
  const auto deadline = Clock::now() + kWaitTimeout;
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) {
      if (error) *error = failure("the link to the board closed");
      return false;
    }
    pollfd pf{fd, POLLOUT, 0};
    ::poll(&pf, 1, 50);
    if (Clock::now() > deadline) {
      if (error) *error = failure("the board does not take its bytes");
      return false;
    }
  }
  return true;
}

// Until QEMU has read every byte sent on fd: QEMU takes a byte from the
// socket only when the UART can receive it, so then the last one is in the
// UART, its interrupt pending, before anything sent afterwards can arrive.
bool BoardLink::wait_taken(int fd, std::string* error) {
  const auto deadline = Clock::now() + kWaitTimeout;
  for (;;) {
    int unread = 0;
    if (::ioctl(fd, SIOCOUTQ, &unread) != 0) {
      if (error) *error = failure("cannot query the feature link");
      return false;
    }
    if (unread == 0) return true;
    if (!qemu_running() || Clock::now() > deadline) {
      if (error) *error = failure("the board does not read its feature link");
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

// The board's frames in the raw stream, by type: its length (0: not one of the board's).
int board_frame_bytes(std::uint8_t type) {
  switch (type) {
    case jl::kTypeRequest: return jl::kRequestBytes;
    case jl::kTypeCommand: return jl::kCommandBytes;
    case jl::kTypeReport: return jl::kReportBytes;
    default: return 0;
  }
}

template <class Done>
bool BoardLink::pump(Done&& done, const char* waiting_for, std::string* error) {
  const auto deadline = Clock::now() + kWaitTimeout;
  std::uint8_t buf[512];
  while (!done()) {
    if (Clock::now() > deadline) {
      if (error) *error = failure(std::string("no ") + waiting_for + " from the board in time");
      return false;
    }
    const ssize_t n = ::recv(joint_fd_, buf, sizeof buf, 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      if (error) *error = failure(std::string("the joint link closed while waiting for ") + waiting_for);
      return false;
    }
    if (n < 0) {
      pollfd pf{joint_fd_, POLLIN, 0};
      ::poll(&pf, 1, 50);
      continue;
    }
    raw_.insert(raw_.end(), buf, buf + n);
    if (!take_frames(error)) return false;
  }
  return true;
}

// The complete frames at the front of the raw stream: each checked strictly
// (the board's own output, before the simulated line), then passed through
// the line's faults to the joint controller's decoders.
bool BoardLink::take_frames(std::string* error) {
  std::size_t at = 0;
  for (;;) {
    if (raw_.size() - at < 3) break;
    const std::uint8_t* f = raw_.data() + at;
    const int len = board_frame_bytes(f[2]);
    if (f[0] != jl::kSync0 || f[1] != jl::kSync1 || len == 0) {
      if (error) *error = failure("the board sent bytes that are not one of its frames");
      return false;
    }
    if (raw_.size() - at < static_cast<std::size_t>(len)) break;
    if (jl::crc16(f + 2, len - 4) != platform::link::detail::get_u16(f + len - 2)) {
      if (error) {
        std::string hex;
        char b[4];
        for (std::size_t i = at; i < raw_.size() && i < at + 2 * static_cast<std::size_t>(len); ++i) {
          std::snprintf(b, sizeof b, "%02x ", raw_[i]);
          hex += b;
        }
        *error = failure("period " + std::to_string(period_) + ": a frame from the board failed its CRC: " + hex);
      }
      return false;
    }
    const std::uint16_t seq = platform::link::detail::get_u16(f + 3);
    const auto expect = [&](std::uint32_t want, const char* what) {
      if (seq == static_cast<std::uint16_t>(want)) return true;
      if (error)
        *error = failure(std::string(what) + " " + std::to_string(seq) + " out of order (expected " +
                         std::to_string(static_cast<std::uint16_t>(want)) + ")");
      return false;
    };
    if (f[2] == jl::kTypeRequest) {
      if (!expect(static_cast<std::uint32_t>(requests_seen_), "request")) return false;
      ++requests_seen_;
    } else if (f[2] == jl::kTypeCommand) {
      if (!expect(period_, "command")) return false;
      have_command_ = true;
    } else {
      if (!expect(period_, "report")) return false;
      if (!have_command_) {
        if (error) *error = failure("the board reported on a command it did not send");
        return false;
      }
      const jl::Report r = jl::ReportDecoder::report_of(f + jl::kHeaderBytes);
      tick_.status = static_cast<Status>(r.status);
      tick_.frame_status = static_cast<Status>(r.frame_status);
      tick_.prediction = r.prediction;
      tick_.compute_ns = r.compute_ns;
      have_report_ = true;
    }
    deliver_to_joint_controller(f, len);
    at += static_cast<std::size_t>(len);
  }
  raw_.erase(raw_.begin(), raw_.begin() + static_cast<std::ptrdiff_t>(at));
  return true;
}

// One frame of the board's through the line (dropped, a bit flipped, or as
// it is) to the joint controller's decoders; what they take is what it got.
void BoardLink::deliver_to_joint_controller(const std::uint8_t* f, int len) {
  std::vector<std::uint8_t> bytes(f, f + len);
  const LineFate fate = line_fate(bytes);
  LinkFaultCounts& c = link_;
  if (fate != LineFate::kDelivered) {
    if (f[2] == jl::kTypeRequest) ++c.requests_lost;
    if (f[2] == jl::kTypeCommand) ++c.commands_lost;
    if (f[2] == jl::kTypeReport) ++c.reports_lost;
  }
  for (const std::uint8_t b : bytes) {
    if (requests_.feed(b) == jl::RequestDecoder::Event::kFrame) delivered_request_ = requests_.sequence();
    if (commands_.feed(b) == jl::CommandDecoder::Event::kFrame &&
        commands_.sequence() == static_cast<std::uint16_t>(period_))
      tick_.command = commands_.twist();
  }
}

// The line's fate for a frame: with the fault rate, half of the faults drop
// it and half flip one of its bits (in place).
BoardLink::LineFate BoardLink::line_fate(std::vector<std::uint8_t>& frame) {
  if (!(fault_rate_ > 0.0) || !(rng_.uniform_double() < fault_rate_)) return LineFate::kDelivered;
  if (rng_.uniform_double() < 0.5) {
    frame.clear();
    return LineFate::kDropped;
  }
  const auto bit = static_cast<std::size_t>(rng_.uniform_double() * 8.0 * static_cast<double>(frame.size()));
  frame[bit / 8] = static_cast<std::uint8_t>(frame[bit / 8] ^ (1u << (bit % 8)));
  return LineFate::kCorrupted;
}

void BoardLink::set_line_faults(double rate, std::uint64_t seed) {
  fault_rate_ = rate;
  rng_ = Xorshift128Plus(seed ^ 0x6c696e65ULL);  // "line"
}

bool BoardLink::send_target(const VisualTarget<float>& target, std::uint64_t seed, std::string* error) {
  std::uint8_t f[fl::kTargetBytes];
  fl::encode_target(target, seed, f);
  return write_all(feature_fd_, f, sizeof f, error);
}

std::optional<BoardTick> BoardLink::period(const FeatureFrame<float>* frame, const Vec6<double>& q,
                                           const Vec6<float>& executed, std::string* error) {
  LinkFaultCounts& c = link_;
  tick_ = BoardTick{};  // zero until the line delivers the command: the joint controller stops the robot
  have_command_ = have_report_ = false;
  bool frame_reaches_board = false;
  if (frame) {
    std::uint8_t f[fl::kFeaturesBytes];
    fl::encode_features(*frame, f);
    std::vector<std::uint8_t> bytes(f, f + fl::kFeaturesBytes);
    const LineFate fate = line_fate(bytes);
    c.features_lost += fate != LineFate::kDelivered;
    frame_reaches_board = fate == LineFate::kDelivered;
    if (!bytes.empty() &&
        (!write_all(feature_fd_, bytes.data(), bytes.size(), error) || !wait_taken(feature_fd_, error)))
      return std::nullopt;
  }
  // The board's request k came before its last command and report (or comes now, at the start).
  const int k = static_cast<int>(period_);
  if (requests_seen_ <= k && !pump([&] { return requests_seen_ > k; }, "joint request", error)) return std::nullopt;
  // A joint controller answers only the requests it received.
  bool answer_reaches_board = false;
  if (delivered_request_ == static_cast<std::uint16_t>(period_)) {
    std::uint8_t a[jl::kAnswerBytes];
    jl::encode_answer(static_cast<std::uint16_t>(period_), q, executed, a);
    std::vector<std::uint8_t> bytes(a, a + jl::kAnswerBytes);
    const LineFate fate = line_fate(bytes);
    c.answers_lost += fate != LineFate::kDelivered;
    answer_reaches_board = fate == LineFate::kDelivered;
    if (!bytes.empty() && !write_all(joint_fd_, bytes.data(), bytes.size(), error)) return std::nullopt;
  }
  if (!pump([&] { return have_report_; }, "command and report", error)) return std::nullopt;
  // What the board must have made of the period: no frame, or no joints, when the line lost them
  // (a period without a frame may still command: MPPI bridges it on its prediction).
  const bool mismatch = (tick_.frame_status == Status::kNoFrame) == frame_reaches_board ||
                        (tick_.status == Status::kNoJointReading) == answer_reaches_board;
  c.status_mismatches += mismatch;
  // On a sound line that is the host's doing: a step of its world slower than the board's wait.
  if (mismatch && !(fault_rate_ > 0.0)) {
    if (error)
      *error = failure("period " + std::to_string(period_) + ": the board gave " + to_string(tick_.status) +
                       " (frame " + to_string(tick_.frame_status) +
                       ") though its frame and answer were sent (the host slower than the board's bounded wait?)");
    return std::nullopt;
  }
  ++period_;
  return tick_;
}

}  // namespace mppi_vs::sim
