// Latency through sip-bridge (the SipBridge adapter and its core, in this process, over real DDS
// on loopback and a real TCP socket to a fake robot played by the benchmark itself):
//   BM_SipToSonarScan       from the last byte of a SIP written to the socket to the SonarScan
//                           taken by a subscriber
//   BM_WheelCommandToVel2   from a WheelCommand written to the VEL2 bytes read off the socket
// Each reports p50_us and p99_us counters over its iterations.
//   sip_bridge_bench                               the measurement
//   sip_bridge_bench --benchmark_min_time=0.05     the smoke run CTest does (label bench)
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"
#include "services/sip_bridge/sip_bridge.h"
#include "services/sip_bridge/tcp_link.h"

namespace pmesh::sip_bridge {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Set when a benchmark could not measure: the smoke run must fail then, not pass silently.
std::atomic<bool> g_failed{false};

// A participant on the benchmark's own domain, with the built-in loopback profile.
ParticipantConfig bench_config(const std::string& robot) {
  ParticipantConfig config;
  const char* env = std::getenv("PMESH_TEST_DOMAIN");
  config.domain_id = env && *env ? std::atoi(env) : 229;
  config.robot = robot;
  return config;
}

// The robot's end of the TCP link: accepts the bridge, answers the sync, then lets the
// benchmarks write SIPs and read commands.
class FakeRobot {
 public:
  FakeRobot() {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(listen_fd_, 1) != 0) {
      throw std::runtime_error("bench: cannot listen on 127.0.0.1");
    }
    socklen_t len = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
  }
  ~FakeRobot() {
    if (fd_ >= 0) ::close(fd_);
    ::close(listen_fd_);
  }
  uint16_t port() const { return port_; }

  // Accepts the bridge and answers SYNC0, SYNC1, SYNC2 until OPEN.
  void handshake() {
    fd_ = ::accept(listen_fd_, nullptr, nullptr);
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    int step = 0;
    while (step < 4) {
      for (const auto& p : read_packets(1000)) {
        const auto cmd = arcos::parse_command(p);
        if (!cmd || cmd->arg != arcos::Command::Arg::None) continue;
        if (step == 0 && cmd->number == 0)
          send({0}), step = 1;
        else if (step == 1 && cmd->number == 1)
          send({1}), step = 2;
        else if (step == 2 && cmd->number == 2)
          send(arcos::sync2_reply_payload("bench", "Pioneer", "p3at")), step = 3;
        else if (step == 3 && cmd->number == 1)
          step = 4;
      }
    }
  }

  void send(const std::vector<uint8_t>& payload) {
    const auto packet = arcos::frame_packet(payload);
    if (::send(fd_, packet.data(), packet.size(), MSG_NOSIGNAL) !=
        static_cast<ssize_t>(packet.size())) {
      throw std::runtime_error("bench: robot write failed");
    }
  }

  // Packets that arrive within `timeout_ms` (returns as soon as at least one is there).
  std::vector<std::vector<uint8_t>> read_packets(int timeout_ms) {
    std::vector<std::vector<uint8_t>> out;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) > 0) {
      uint8_t buf[1024];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) parser_.feed(std::span<const uint8_t>(buf, static_cast<std::size_t>(n)));
    }
    while (auto payload = parser_.next())
      out.push_back(std::move(*payload));
    return out;
  }

  void drain() {
    while (!read_packets(0).empty()) {
    }
  }

 private:
  int listen_fd_ = -1;
  int fd_ = -1;
  uint16_t port_ = 0;
  arcos::PacketParser parser_;
};

// The bridge (in a thread), the robot, and a mesh client, set up once for all benchmarks.
class Rig {
 public:
  static Rig& get() {
    static Rig rig;
    return rig;
  }
  ~Rig() {
    bridge_.load()->stop();
    thread_.join();
  }

  FakeRobot robot;
  Participant client{bench_config("bench-client")};
  Reader<pmesh_SonarScan> scans{client, {.qos = std::nullopt, .robot = "bench-robot"}};
  Writer<pmesh_WheelCommand> commands{client};
  arcos::StandardSip sip;
  Clock::time_point last_sip{};

  void send_sip() {
    robot.send(arcos::encode_sip(sip));
    last_sip = Clock::now();
  }

 private:
  Rig() {
    sip.sonars = {{3, 1000}, {4, 1000}};
    thread_ = std::thread([this] {
      BridgeConfig config;
      config.commands.timeout = 10s;  // the benchmark publishes no steady command stream
      SipBridge bridge(bridge_participant_, config,
                       std::make_unique<TcpLink>(TcpEndpoint{"127.0.0.1", robot.port()}));
      bridge_ = &bridge;
      bridge.run();
    });
    robot.handshake();
    send_sip();  // the first SIP connects the session
    if (!commands.wait_for_readers(1, 20s) || !scans.wait_for_writers(1, 20s)) {
      throw std::runtime_error("bench: the bridge did not appear on the mesh");
    }
  }

  Participant bridge_participant_{bench_config("bench-robot")};
  std::atomic<SipBridge*> bridge_{nullptr};  // the bridge in thread_, for stop()
  std::thread thread_;
};

void report(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(q * (us.size() - 1) + 0.5))];
  };
  state.counters["p50_us"] = at(0.50);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = us.back();
  state.counters["samples"] = static_cast<double>(us.size());
}

void BM_SipToSonarScan(benchmark::State& state) {
  Rig& rig = Rig::get();
  std::vector<double> us;
  rig.scans.take_each([](const auto&, const auto&) {});
  for (auto _ : state) {
    rig.robot.drain();  // PULSEs and the like, so the bridge never blocks writing
    rig.sip.x = static_cast<uint16_t>((rig.sip.x + 1) & 0x7FFF);
    rig.send_sip();
    const Clock::time_point sent = rig.last_sip;
    std::size_t got = 0;
    while (got == 0)
      got = rig.scans.take_each([](const auto&, const auto&) {}, 2s);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
  }
  report(state, us);
}
BENCHMARK(BM_SipToSonarScan)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_WheelCommandToVel2(benchmark::State& state) {
  Rig& rig = Rig::get();
  std::vector<double> us;
  int i = 0;
  for (auto _ : state) {
    // Keep the session alive: the bridge drops a link that sends no SIP for a second.
    if (Clock::now() - rig.last_sip > 100ms) {
      rig.send_sip();
      rig.scans.take_each([](const auto&, const auto&) {});
    }
    rig.robot.drain();
    pmesh_WheelCommand c{};
    set_text(c.robot, "bench-robot");  // the bridge takes only its own robot's commands
    c.left_mps = 0.02f * static_cast<float>(i % 10);
    c.right_mps = -c.left_mps;
    ++i;
    const Clock::time_point written = Clock::now();
    rig.commands.write(c);
    bool seen = false;
    while (!seen && Clock::now() - written < 5s) {
      for (const auto& p : rig.robot.read_packets(100)) {
        if (!p.empty() && p[0] == static_cast<uint8_t>(arcos::Cmd::Vel2)) seen = true;
      }
    }
    if (!seen) {
      g_failed = true;
      state.SkipWithError("no VEL2 from the bridge within 5 s");
      break;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - written).count());
  }
  report(state, us);
}
BENCHMARK(BM_WheelCommandToVel2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace pmesh::sip_bridge

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return pmesh::sip_bridge::g_failed ? 1 : 0;
}
