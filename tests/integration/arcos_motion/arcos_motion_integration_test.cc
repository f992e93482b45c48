// pioneer-sim as a drop-in for MobileSim, judged over TCP as an ARIA program would judge it: the
// real simulator process, the tests' own ARCOS client, and the SIPs' pose (simulated time is the
// SIP count: one every 100 simulated ms). Wall-clock limits only guard against hanging.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "config_decoder.h"
#include "services/arcos/command.h"
#include "services/arcos/p3at.h"
#include "services/arcos/sip.h"
#include "test_client.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::sim {
namespace {

using namespace std::chrono_literals;
using arcos::Cmd;
using arcos::command_payload;
using pmesh::testing::ChildProcess;
using testing::TestClient;
using Bytes = std::vector<uint8_t>;

bool is_sip(const Bytes& p) {
  return !p.empty() && (p[0] == 0x32 || p[0] == 0x33);
}

// The pose a SIP reports, unwrapped for runs of a few metres from the odometry origin.
struct SipPose {
  double x_mm = 0, y_mm = 0, heading_deg = 0;
};
SipPose pose_of(const arcos::StandardSip& s) {
  const auto signed15 = [](uint16_t v) { return v >= 0x4000 ? int{v} - 0x8000 : int{v}; };
  SipPose p;
  p.x_mm = signed15(s.x) * arcos::p3at::kDistConvFactor;
  p.y_mm = signed15(s.y) * arcos::p3at::kDistConvFactor;
  p.heading_deg = std::remainder(s.heading * 360.0 / 4096.0, 360.0);
  return p;
}

class PioneerSimMotion : public ::testing::Test {
 protected:
  void start(const std::string& world, const std::string& speed) {
    sim_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        pmesh::testing::program("pioneer-sim"), "--speed", speed, "--port", "0", "--world",
        world.front() == '/' ? world : std::string(PMESH_SOURCE_DIR) + "/sim_ode/worlds/" + world,
        "--domain", std::to_string(pmesh::testing::test_domain()), "--robot", robot_,
        "--sonar-noise", "0"});
    const std::string ready = "pioneer-sim ready: arcos 127.0.0.1:";
    ASSERT_TRUE(sim_->wait_for_output(ready, 60s)) << sim_->stdout_text() << sim_->stderr_text();
    const std::string out = sim_->stdout_text();
    port_ = static_cast<uint16_t>(std::stoi(out.substr(out.find(ready) + ready.size())));
    client_.emplace(TestClient::tcp(port_));
  }

  // Reads until `pred` matches a payload that arrived after `from`.
  std::optional<Bytes> await(const std::function<bool(const Bytes&)>& pred, std::size_t from) {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < deadline && !client_->eof) {
      client_->pump();
      for (std::size_t i = from; i < client_->received.size(); ++i) {
        if (pred(client_->received[i])) return client_->received[i];
      }
      std::this_thread::sleep_for(2ms);
    }
    return std::nullopt;
  }

  void handshake() {
    TestClient& c = *client_;
    c.send(command_payload(arcos::kSync0));
    ASSERT_TRUE(await([](const Bytes& p) { return p == Bytes{0x00}; }, 0));
    c.send(command_payload(arcos::kSync1));
    ASSERT_TRUE(await([](const Bytes& p) { return p == Bytes{0x01}; }, 0));
    c.send(command_payload(arcos::kSync2));
    ASSERT_TRUE(await([](const Bytes& p) { return !p.empty() && p[0] == 0x02; }, 0));
    c.send(command_payload(Cmd::Open, 1));
    ASSERT_TRUE(await(is_sip, 0));
    c.send(command_payload(Cmd::Enable, 1));
    c.send(command_payload(Cmd::Sonar, 1));
    seen_ = c.received.size();
  }

  // Calls `on_sip` with each new SIP and the simulated seconds since the first one it saw, until
  // it returns true or `sim_limit_s` of simulated time has gone by; false then.
  bool each_sip(const std::function<bool(const arcos::StandardSip&, double)>& on_sip,
                double sim_limit_s) {
    const auto deadline = std::chrono::steady_clock::now() + 180s;
    int sips = 0;
    while (std::chrono::steady_clock::now() < deadline && !client_->eof) {
      client_->pump();
      for (; seen_ < client_->received.size(); ++seen_) {
        if (!is_sip(client_->received[seen_])) continue;
        const auto sip = arcos::decode_sip(client_->received[seen_]);
        if (!sip) continue;
        const double t = 0.1 * sips++;
        last_ = *sip;
        if (on_sip(*sip, t)) return true;
        if (t >= sim_limit_s) return false;
      }
      std::this_thread::sleep_for(2ms);
    }
    return false;
  }

  void send(Cmd cmd, int value) { client_->send(command_payload(cmd, value)); }

  std::string robot_ = "arcos-motion";
  std::unique_ptr<ChildProcess> sim_;
  uint16_t port_ = 0;
  std::optional<TestClient> client_;
  std::size_t seen_ = 0;
  arcos::StandardSip last_;
};

// Turns with `command`, then watches: the first SIP within 1 degree of `goal`, the extreme
// heading passed on the way (in the turning direction), and the heading two seconds later.
struct TurnResult {
  double reached_s = -1, extreme_deg = 0, final_deg = 0;
};

TEST_F(PioneerSimMotion, HeadDheadAndMoveMeetTheirGoalsWithoutOvershoot) {
  ASSERT_NO_FATAL_FAILURE(start("empty_room.yaml", "2"));
  ASSERT_NO_FATAL_FAILURE(handshake());

  const auto turn = [&](const std::function<void()>& command, double goal, double sign) {
    TurnResult r;
    r.extreme_deg = pose_of(last_).heading_deg;
    command();
    each_sip(
        [&](const arcos::StandardSip& s, double t) {
          const double h = pose_of(s).heading_deg;
          r.extreme_deg = sign > 0 ? std::max(r.extreme_deg, h) : std::min(r.extreme_deg, h);
          if (r.reached_s < 0 && std::abs(h - goal) <= 1) r.reached_s = t;
          // As ARIA's state reflection does: the heading again every half second, else a pulse.
          if (static_cast<int>(t * 10) % 5 == 4)
            command();
          else
            send(Cmd::Pulse, 0);
          r.final_deg = h;
          return r.reached_s >= 0 && t >= r.reached_s + 2.0;
        },
        10.0);
    return r;
  };

  const TurnResult head = turn([&] { send(Cmd::Head, 90); }, 90, +1);
  std::printf("HEAD 90: within 1 deg after %.1f s, peak %.2f deg, 2 s later %.2f deg\n",
              head.reached_s, head.extreme_deg, head.final_deg);
  ASSERT_GE(head.reached_s, 0) << "never within a degree of 90";
  EXPECT_LE(head.extreme_deg, 91.0);
  EXPECT_NEAR(head.final_deg, 90, 1.0);

  const TurnResult dhead = turn([&] { send(Cmd::DHead, 0); }, head.final_deg, +1);  // no-op
  EXPECT_NEAR(dhead.final_deg, head.final_deg, 1.0);
  const double from = dhead.final_deg;
  bool sent = false;
  const TurnResult dhead90 = turn(
      [&] {
        if (!sent)
          send(Cmd::DHead, -90);  // once: a DHEAD again would turn another 90
        else
          send(Cmd::Pulse, 0);
        sent = true;
      },
      from - 90, -1);
  std::printf("DHEAD -90 from %.2f: within 1 deg after %.1f s, lowest %.2f, 2 s later %.2f deg\n",
              from, dhead90.reached_s, dhead90.extreme_deg, dhead90.final_deg);
  ASSERT_GE(dhead90.reached_s, 0);
  EXPECT_GE(dhead90.extreme_deg, from - 91);
  EXPECT_NEAR(dhead90.final_deg, from - 90, 1.0);

  // MOVE 500 mm along the current heading (about 0): judged by the SIP's displacement.
  const SipPose start = pose_of(last_);
  const double c = std::cos(start.heading_deg * M_PI / 180),
               s = std::sin(start.heading_deg * M_PI / 180);
  const auto progress = [&](const arcos::StandardSip& sip) {
    const SipPose p = pose_of(sip);
    return (p.x_mm - start.x_mm) * c + (p.y_mm - start.y_mm) * s;
  };
  send(Cmd::Move, 500);
  double peak = 0, reached = -1, final_mm = 0;
  each_sip(
      [&](const arcos::StandardSip& sip, double t) {
        const double d = progress(sip);
        peak = std::max(peak, d);
        if (reached < 0 && std::abs(d - 500) <= 10 && sip.left_vel == 0 && sip.right_vel == 0)
          reached = t;
        send(Cmd::Pulse, 0);  // ARIA only pulses while a MOVE runs
        final_mm = d;
        return reached >= 0 && t >= reached + 1.0;
      },
      15.0);
  std::printf("MOVE 500: stopped within 1 cm after %.1f s, peak %.1f mm, final %.1f mm\n", reached,
              peak, final_mm);
  ASSERT_GE(reached, 0) << "the MOVE never ended within a centimetre";
  EXPECT_LE(peak, 510);
  EXPECT_NEAR(final_mm, 500, 10);
}

TEST_F(PioneerSimMotion, VelDuringAMoveCancelsTheMove) {
  ASSERT_NO_FATAL_FAILURE(start("empty_room.yaml", "2"));
  ASSERT_NO_FATAL_FAILURE(handshake());
  const SipPose start = pose_of(last_);
  send(Cmd::Move, 2000);
  double cancelled_at_mm = -1, final_mm = 0;
  bool stopped = false;
  each_sip(
      [&](const arcos::StandardSip& sip, double t) {
        const double d = pose_of(sip).x_mm - start.x_mm;
        if (cancelled_at_mm < 0 && t >= 1.5) {
          send(Cmd::Vel, 0);  // a velocity command of the same axis: the MOVE is over
          cancelled_at_mm = d;
        } else {
          send(Cmd::Pulse, 0);
        }
        final_mm = d;
        stopped = cancelled_at_mm >= 0 && !sip.moving && t >= 4.0;
        return stopped;
      },
      10.0);
  std::printf("VEL 0 during MOVE 2000 at %.0f mm: stopped at %.0f mm\n", cancelled_at_mm, final_mm);
  EXPECT_TRUE(stopped);
  EXPECT_GT(cancelled_at_mm, 100);  // it was moving
  EXPECT_LT(final_mm, 1000);        // and stopped long before the 2 m
  // Within a deceleration ramp of the VEL 0: from about 450 mm/s at 300 mm/s^2 that is 340 mm,
  // plus what the robot goes while the command is on its way (a SIP period, a few pumps).
  EXPECT_LT(final_mm - cancelled_at_mm, 500);
}

TEST_F(PioneerSimMotion, ConfigIsAnsweredEveryTimeAndTheRearRingReports) {
  ASSERT_NO_FATAL_FAILURE(start("empty_room.yaml", "2"));
  ASSERT_NO_FATAL_FAILURE(handshake());
  const auto is_config = [](const Bytes& p) { return !p.empty() && p[0] == 0x20; };
  send(Cmd::SetV, 450);
  send(Cmd::SetRa, -80);
  std::size_t from = client_->received.size();
  send(Cmd::Config, 1);
  const auto packet = await(is_config, from);
  ASSERT_TRUE(packet) << "no configuration packet";
  arcos::testing::ConfigDecoder d;
  ASSERT_TRUE(d.decode(*packet)) << d.error;
  EXPECT_EQ(d.text("type"), "Pioneer");
  EXPECT_EQ(d.text("subtype"), "p3at");
  EXPECT_EQ(d.text("serial"), "SIM");  // ARIA: a simulator
  EXPECT_EQ(d.text("name"), robot_);
  EXPECT_EQ(d.num("trans_vel_top"), 1200);
  EXPECT_EQ(d.num("rot_vel_top"), 300);
  EXPECT_EQ(d.num("trans_vel_max"), 450);  // the SETV just sent
  EXPECT_EQ(d.num("rot_vel_max"), 100);
  EXPECT_EQ(d.num("trans_accel"), 300);
  EXPECT_EQ(d.num("trans_decel"), 300);
  EXPECT_EQ(d.num("rot_accel"), 100);
  EXPECT_EQ(d.num("rot_decel"), 80);  // the SETRA -80
  EXPECT_EQ(d.num("sip_cycle"), 100);
  EXPECT_EQ(d.num("watchdog"), 2000);
  EXPECT_EQ(d.num("front_sonar"), 1);
  EXPECT_EQ(d.num("rear_sonar"), 1);
  EXPECT_EQ(d.num("front_bumpers"), 5);
  EXPECT_EQ(d.num("rear_bumpers"), 5);
  EXPECT_EQ(d.num("sonar_cycle"), 40);
  // Every request is answered, with the values of the moment.
  send(Cmd::SetV, 600);
  from = client_->received.size();
  send(Cmd::Config, 1);
  const auto again = await(is_config, from);
  ASSERT_TRUE(again);
  arcos::testing::ConfigDecoder d2;
  ASSERT_TRUE(d2.decode(*again)) << d2.error;
  EXPECT_EQ(d2.num("trans_vel_max"), 600);

  // Both rings fire: within a second every one of the 16 sonars has reported.
  std::array<bool, 16> fired{};
  each_sip(
      [&](const arcos::StandardSip& sip, double) {
        for (const auto& r : sip.sonars)
          if (r.index < 16) fired[r.index] = true;
        send(Cmd::Pulse, 0);
        return std::all_of(fired.begin(), fired.end(), [](bool f) { return f; });
      },
      1.0);
  for (int i = 0; i < 16; ++i)
    EXPECT_TRUE(fired[i]) << "sonar " << i;

  // A command it does not simulate: named once in the log, counted in the exit summary.
  send(Cmd::IoRequest, 1);
  send(Cmd::IoRequest, 1);
  each_sip([&](const arcos::StandardSip&, double t) { return t >= 0.5; }, 1.0);
  client_->close();
  EXPECT_EQ(sim_->stop(), 0);
  const std::string log = sim_->stdout_text() + sim_->stderr_text();
  EXPECT_NE(log.find("ARCOS command IOREQUEST (40) is not simulated"), std::string::npos) << log;
  EXPECT_NE(log.find("not simulated: IOREQUEST (40) x2"), std::string::npos) << log;
}

// What ARIA's wander example does with its actions, as plain ARCOS: drive at 400 mm/s with VEL;
// when something is in the robot's path within half a metre, stop and steer away with HEAD (a
// heading a little further round each SIP, as AvoidFront's delta heading comes out); when the
// wheels stall or a bumper touches, back off with VEL, then turn away with HEAD.
struct WanderResult {
  bool passed = false;
  double x_m = 0, elapsed_s = 0;
  int avoids = 0, recoveries = 0;
};

class WanderingClient : public PioneerSimMotion {
 protected:
  // Wanders until the SIP's x (plus `start_x`, the world's start) passes `past_x`.
  WanderResult wander(double start_x, double past_x, double limit_s) {
    WanderResult w;
    std::array<std::optional<double>, 16> range_mm{};
    enum class State { Drive, Avoid, Back, Turn } state = State::Drive;
    int turn_dir = 0;
    double until_s = 0, turn_goal = 0;
    SipPose stalled_at;
    w.passed = each_sip(
        [&](const arcos::StandardSip& sip, double t) {
          for (const auto& r : sip.sonars)
            if (r.index < 16) range_mm[r.index] = r.range;
          const SipPose p = pose_of(sip);
          w.x_m = start_x + p.x_mm / 1000;
          w.elapsed_s = t;
          if (w.x_m > past_x) return true;
          // The nearest echo in the robot's path (a band 0.8 m wide ahead), and its side.
          double nearest = 1e9, side = 0;
          for (int i = 1; i <= 6; ++i) {
            if (!range_mm[i] || *range_mm[i] >= 5000) continue;
            const arcos::p3at::SonarMount m = arcos::p3at::sonar_mount(i);
            const double a = m.heading_deg * M_PI / 180;
            const double px = m.x_mm + *range_mm[i] * std::cos(a);
            const double py = m.y_mm + *range_mm[i] * std::sin(a);
            if (px > 0 && std::abs(py) < 400 && px - 254 < nearest) {
              nearest = px - 254;
              side = py;
            }
          }
          const bool touched = sip.stall_bumpers != 0;  // a stalled wheel or a bump ring
          if (touched && state != State::Back && state != State::Turn) {
            state = State::Back;
            until_s = t + 4;  // or a quarter metre back, whichever comes first
            stalled_at = p;
            ++w.recoveries;
          }
          switch (state) {
            case State::Back:
              send(Cmd::Vel, -200);
              if (t >= until_s ||
                  std::hypot(p.x_mm - stalled_at.x_mm, p.y_mm - stalled_at.y_mm) > 250) {
                turn_dir = side > 0 ? -1 : 1;
                turn_goal = p.heading_deg + 45 * turn_dir;
                send(Cmd::Vel, 0);
                send(Cmd::Head, static_cast<int>(std::lround(turn_goal)));
                state = State::Turn;
                until_s = t + 3;
              }
              break;
            case State::Turn:
              send(Cmd::Head, static_cast<int>(std::lround(turn_goal)));
              if (std::abs(std::remainder(p.heading_deg - turn_goal, 360)) < 3 || t >= until_s)
                state = State::Drive;
              break;
            case State::Drive:
            case State::Avoid:
              if (nearest < 500) {
                if (state == State::Drive) {
                  turn_dir = side > 0 ? -1 : 1;  // away from the side the echo is on
                  ++w.avoids;
                }
                state = State::Avoid;
                send(Cmd::Vel, 0);
                send(Cmd::Head, static_cast<int>(std::lround(p.heading_deg + 15 * turn_dir)));
              } else {
                if (state == State::Avoid) send(Cmd::RVel, 0);  // clear: stop turning
                state = State::Drive;
                send(Cmd::Vel, nearest < 1000 ? 200 : 400);
              }
              break;
          }
          return false;
        },
        limit_s);
    std::printf("wander: x %.2f m after %.1f simulated s, %d avoids, %d stall recoveries\n", w.x_m,
                w.elapsed_s, w.avoids, w.recoveries);
    return w;
  }
};

TEST_F(WanderingClient, GetsPastTheCorridorsFirstObstacle) {
  robot_ = "arcos-wander";
  ASSERT_NO_FATAL_FAILURE(start("corridor.yaml", "3"));
  ASSERT_NO_FATAL_FAILURE(handshake());
  // corridor.yaml starts at x = 0.7 facing +x; the cabinet ends at x = 3.25: past it when the
  // robot's rear is.
  const WanderResult w = wander(0.7, 3.6, 90);
  EXPECT_TRUE(w.passed) << "still at x " << w.x_m << " m after 90 simulated seconds";
  EXPECT_GE(w.avoids, 1);  // it did have to steer round the cabinet
}

TEST_F(WanderingClient, RecoversFromAStallOnWhatTheSonarCannotSee) {
  robot_ = "arcos-wander-stall";
  ASSERT_NO_FATAL_FAILURE(start(
      std::string(PMESH_SOURCE_DIR) + "/tests/integration/arcos_motion/worlds/low_step.yaml", "3"));
  ASSERT_NO_FATAL_FAILURE(handshake());
  // The step spans x 1.35-1.65: past it when the robot's rear is beyond 1.95.
  const WanderResult w = wander(0.0, 2.0, 60);
  EXPECT_TRUE(w.passed) << "still at x " << w.x_m << " m after 60 simulated seconds";
  EXPECT_GE(w.recoveries, 1);  // it ran into the step, backed off and went round
}

}  // namespace
}  // namespace pmesh::sim
