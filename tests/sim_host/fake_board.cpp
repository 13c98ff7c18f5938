// A stand-in for qemu-system-arm in test_board_link.cpp: started by BoardLink
// with QEMU's command line, it connects to the two links' sockets and plays
// a board that behaves as FAKE_BOARD says:
//   good        requests, then for each answer the next request, a zero
//               command and an ok report (a board that commands nothing,
//               and never reads its features); an answer that has not
//               come in 300 ms gives no_joint_reading, as a board's wait
//   die         exits with status 3 before connecting
//   garbage     sends bytes that are no frame of the board's
//   bad_crc     sends request 0 with its CRC broken
//   no_command  answers request 0 with a report but no command
//   silent      connects and sends nothing
//   sync_in_payload  as good, but its commands' vx has the bits 0x3F015AA5:
//               the bytes A5 5A 01 of a request's start inside a command
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "mppi_vs/firmware/status.hpp"
#include "mppi_vs/platform/feature_link.hpp"
#include "mppi_vs/platform/joint_link.hpp"

namespace jl = mppi_vs::platform::joint_link;
namespace fl = mppi_vs::platform::feature_link;

namespace {
int connect_to(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0 ? fd : -1;
}
// The path of "-chardev socket,id=ID,path=PATH".
std::string chardev_path(int argc, char** argv, const std::string& id) {
  const std::string key = "socket,id=" + id + ",path=";
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], key.c_str(), key.size()) == 0) return argv[i] + key.size();
  return "";
}
bool read_exact(int fd, std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}
void send_all(int fd, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w <= 0) std::exit(4);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}
template <std::size_t N>
void send_frame(int fd, const std::uint8_t (&f)[N]) {
  send_all(fd, f, N);
}
void request(int fd, std::uint16_t k) {
  std::uint8_t f[jl::kRequestBytes];
  jl::encode_request(k, f);
  send_frame(fd, f);
}
}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("FAKE_BOARD");
  const std::string mode = env ? env : "good";
  if (mode == "die") return 3;
  const int joint = connect_to(chardev_path(argc, argv, "joint"));
  const int feature = connect_to(chardev_path(argc, argv, "feature"));
  if (joint < 0 || feature < 0) return 5;
  std::uint8_t target[fl::kTargetBytes];
  if (!read_exact(feature, target, sizeof target)) return 6;
  // The features frames are taken and dropped (the host waits until they are read).
  std::thread([feature] {
    std::uint8_t b[256];
    while (::read(feature, b, sizeof b) > 0) {
    }
  }).detach();
  if (mode == "silent") {
    ::pause();
    return 0;
  }
  if (mode == "garbage") {
    const std::uint8_t junk[] = {'h', 'e', 'l', 'l', 'o'};
    send_frame(joint, junk);
    ::pause();
  }
  if (mode == "bad_crc") {
    std::uint8_t f[jl::kRequestBytes];
    jl::encode_request(0, f);
    f[jl::kRequestBytes - 1] ^= 0x01u;
    send_frame(joint, f);
    ::pause();
  }
  request(joint, 0);
  jl::AnswerDecoder answers;
  std::uint16_t k = 0;
  for (;;) {  // until the host kills it
    bool answered = false;
    for (;;) {
      pollfd p{joint, POLLIN, 0};
      if (::poll(&p, 1, 300) <= 0) break;  // no answer in time
      std::uint8_t b = 0;
      if (!read_exact(joint, &b, 1)) return 0;
      if (answers.feed(b) == jl::AnswerDecoder::Event::kFrame && answers.sequence() == k) {
        answered = true;
        break;
      }
    }
    const mppi_vs::Status status = answered ? mppi_vs::Status::kOk : mppi_vs::Status::kNoJointReading;
    std::uint8_t report[jl::kReportBytes];
    jl::Report r;
    r.status = static_cast<std::uint8_t>(status);
    r.frame_status = static_cast<std::uint8_t>(mppi_vs::Status::kOk);
    r.compute_ns = 1000u;
    jl::encode_report(k, r, report);
    if (mode == "no_command") {
      send_frame(joint, report);
      ::pause();
    }
    request(joint, static_cast<std::uint16_t>(k + 1));
    std::uint8_t command[jl::kCommandBytes];
    mppi_vs::Vec6<float> v = mppi_vs::Vec6<float>::Zero();
    if (mode == "sync_in_payload") {
      const std::uint32_t bits = 0x3F015AA5u;
      std::memcpy(&v(0), &bits, sizeof bits);
    }
    jl::encode_command(k, v, command);
    send_frame(joint, command);
    send_frame(joint, report);
    ++k;
  }
}
