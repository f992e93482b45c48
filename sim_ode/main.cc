// pioneer-sim: the ODE Pioneer 3-AT simulator, an ARCOS server like the real robot (or MobileSim)
// and SimTruth and the stereo camera's StereoFrame on DDS. Thin: flags into configs, then
// SimRunner does the work. Two tool modes write the camera's calibration or chessboard pairs and
// exit without touching DDS.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "idl/service/data_files.h"
#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"
#include "sim_ode/arcos_server/arcos_server.h"
#include "sim_ode/arcos_server/arcos_summary.h"
#include "sim_ode/camera/chessboard_renderer.h"
#include "sim_ode/camera/sim_camera.h"
#include "sim_ode/camera/stereo_rig.h"
#include "sim_ode/sim_runner.h"
#include "sim_ode/sim_truth_publisher.h"
#include "sim_ode/simulation.h"
#include "sim_ode/start_pose_check.h"
#include "sim_ode/stereo_frame_publisher.h"
#include "sim_ode/trajectory_csv.h"
#include "sim_ode/trajectory_plotter.h"
#include "sim_ode/world_generator.h"
#include "sim_ode/world_loader.h"
#include "sim_ode/world_writer.h"

namespace {

using pmesh::validation::checked;
using pmesh::validation::Range;

// The accepted ranges (sim_ode/README.md). A run may last up to about 30 years of simulated
// time: far below what the nanosecond clock holds.
constexpr Range kDuration = Range::closed(0, 1e9, "s");
constexpr Range kSpeed = Range::closed(0.001, 1000);

// A world path as given (absolute, or relative to the working directory), else a world of that
// name shipped with the program (share/pioneer-mesh/worlds).
std::string resolve_world(const std::string& path) {
  return pmesh::resolve_data_file(path, "worlds", "--world").string();
}

pmesh::sim::Pose2D parse_pose(const std::string& text) {
  std::stringstream in(text);
  double v[3];
  char comma = 0;
  if (!(in >> v[0] >> comma) || comma != ',' || !(in >> v[1] >> comma) || comma != ',' ||
      !(in >> v[2]) || !(in >> std::ws).eof()) {
    throw std::invalid_argument(
        "--start-pose: expected x,y,theta (metres, metres, degrees), got '" + text + "'");
  }
  pmesh::validation::check_number("--start-pose x", v[0], Range::closed(-1e4, 1e4, "m"));
  pmesh::validation::check_number("--start-pose y", v[1], Range::closed(-1e4, 1e4, "m"));
  pmesh::validation::check_number("--start-pose theta", v[2], Range::closed(-3600, 3600, "deg"));
  return {v[0], v[1], v[2] * std::numbers::pi / 180};
}

}  // namespace

int main(int argc, char** argv) {
  pmesh::CommonOptions common;
  common.robot = "pioneer";
  std::string world = "corridor.yaml";
  std::string speed = "1";
  double duration = 0;
  uint64_t seed = 1;
  uint16_t port = 8101;
  std::string bind = "127.0.0.1";
  std::string pty;
  std::string start_pose;
  std::string png;
  double sonar_noise = 0.005;
  bool headless = false;
  bool no_camera = false;
  std::string camera_encoding = "mono8";
  int camera_quality = 85;
  std::string camera_key = "front";
  double camera_rate = 0;
  bool camera_wait = false;
  std::string write_calibration;
  int chessboards = 0;
  std::string chessboard_dir;
  std::string generate;
  bool no_movers = false;
  std::string trajectory_csv;
  double goal_radius = 0;
  bool gyro = false;
  bool true_odometry = false;
  pmesh::sim::RateGyroConfig gyro_config;

  CLI::App app{
      "pioneer-sim: ODE Pioneer 3-AT simulator serving ARCOS on TCP (like MobileSim), "
      "publishing SimTruth on DDS. There is no GUI: it always runs headless."};
  pmesh::add_common_options(app, common, "pioneer-sim");
  app.add_option("--world", world,
                 "world YAML file (a name alone is looked up in the shipped worlds)")
      ->capture_default_str();
  app.add_option("--speed", speed,
                 "simulated seconds per wall second: a number (1 = real time) or 'max'")
      ->capture_default_str();
  app.add_option("--duration", duration,
                 "simulated seconds to run, then exit cleanly (0: until stopped)")
      ->check(checked(kDuration));
  app.add_option("--seed", seed,
                 "seed for sonar noise and the solver: same seed and commands, same run")
      ->check(checked(Range::closed(0, 18446744073709551615.0)))
      ->capture_default_str();
  app.add_option("--port", port, "ARCOS TCP port (0 picks a free one)")
      ->check(checked(Range::closed(0, 65535)))
      ->capture_default_str();
  app.add_option("--bind", bind, "ARCOS listen address")->capture_default_str();
  app.add_option("--pty", pty, "also serve ARCOS on a pseudo-terminal, symlinked at this path");
  app.add_option("--start-pose", start_pose,
                 "x,y,theta start pose (m, m, degrees), overriding the world file's");
  app.add_option("--trajectory-png", png, "write a top-down picture of the run here at exit");
  app.add_option("--sonar-noise", sonar_noise, "sonar noise standard deviation, metres")
      ->capture_default_str()
      ->check(checked(Range::closed(0, 1, "m")));
  CLI::Option* gyro_flag = app.add_flag(
      "--gyro", gyro,
      "fit the P3-AT's optional rate gyro: the SIP's heading integrates the gyro (ARCOS gyro type "
      "2) instead of the wheels' difference");
  app.add_option("--gyro-bias", gyro_config.bias_deg_s,
                 "with --gyro: the gyro's residual bias after calibration, deg/s")
      ->capture_default_str()
      ->check(checked(Range::closed(-1, 1, "deg/s")))
      ->needs(gyro_flag);
  app.add_option("--gyro-noise", gyro_config.noise_deg_per_sqrt_s,
                 "with --gyro: the gyro's angle random walk, deg/sqrt(s)")
      ->capture_default_str()
      ->check(checked(Range::closed(0, 1, "deg/sqrt(s)")))
      ->needs(gyro_flag);
  app.add_option("--gyro-scale-error", gyro_config.scale_error,
                 "with --gyro: the gyro's scale-factor error (0.003: reads 0.3 % high)")
      ->capture_default_str()
      ->check(checked(Range::closed(-0.1, 0.1)))
      ->needs(gyro_flag);
  app.add_flag("--true-odometry", true_odometry,
               "a diagnostic no robot has: the SIP's pose is the true pose (from the start or the "
               "last SETO), with no slip, no drift and a walker's push seen; shows what a perfect "
               "odometry would give")
      ->excludes(gyro_flag);
  app.add_flag("--headless", headless,
               "accepted for compatibility: there is no GUI, the simulator is always headless");
  app.add_flag("--no-camera", no_camera, "do not render or publish the stereo camera");
  app.add_option("--camera-encoding", camera_encoding,
                 "StereoFrame encoding: mono8 or bgr8 (raw rows), jpeg or png (each gray image "
                 "compressed, as sent over a wireless link)")
      ->capture_default_str()
      ->check(CLI::IsMember({"mono8", "bgr8", "jpeg", "png"}));
  app.add_option("--camera-quality", camera_quality, "JPEG quality of --camera-encoding jpeg")
      ->check(checked(Range::closed(1, 100)))
      ->capture_default_str();
  app.add_option("--camera-key", camera_key, "the StereoFrame camera key")->capture_default_str();
  app.add_option("--camera-rate", camera_rate,
                 "frames per simulated second (default: the world file's, else 10)")
      ->check(checked(Range::closed(0.1, 100, "Hz")));
  app.add_flag("--camera-wait", camera_wait,
               "let the simulation wait for a frame still rendering instead of dropping the next "
               "(every frame at its simulated time, even at --speed max)");
  app.add_option("--write-camera-calibration", write_calibration,
                 "write the camera's true calibration (stereo-calibrate's format) here and exit");
  app.add_option("--render-chessboards", chessboards,
                 "write N stereo pairs of a 9x6 chessboard and the true calibration to --out, exit")
      ->check(checked(Range::closed(1, 500)));
  app.add_option("--out", chessboard_dir,
                 "folder for --render-chessboards; world file for --generate");
  app.add_option("--generate", generate,
                 "write a random valid world of this kind (corridor, room, doorways, office) for "
                 "--seed to --out and exit (no DDS)")
      ->check(CLI::IsMember({"corridor", "room", "doorways", "office"}));
  app.add_flag("--no-movers", no_movers, "with --generate: no moving obstacles");
  app.add_option(
      "--trajectory-csv", trajectory_csv,
      "write the run's trajectory (true pose, speed, clearance, collisions) here at exit");
  app.add_option("--end-at-goal", goal_radius,
                 "end the run when the robot's centre is within this distance of the world's goal, "
                 "m (0: never)")
      ->check(checked(Range::closed(0, 10, "m")));
  CLI11_PARSE(app, argc, argv);

  // Tool modes: no simulation, no DDS.
  if (!generate.empty()) {
    try {
      if (chessboard_dir.empty()) throw std::invalid_argument("--generate needs --out FILE");
      pmesh::sim::GeneratorOptions options;
      options.movers = !no_movers;
      const auto made =
          pmesh::sim::generate_world(*pmesh::sim::parse_world_kind(generate), seed, options);
      char comment[256];
      std::snprintf(comment, sizeof comment,
                    "Generated by pioneer-sim --generate %s --seed %llu%s: valid (a route of "
                    "%.1f m from start to goal, %.2f m wide or wider; draw %d).",
                    generate.c_str(), static_cast<unsigned long long>(seed),
                    no_movers ? " --no-movers" : "", made.route_length_m,
                    2 * options.grid.inflation_m, made.draws);
      pmesh::sim::write_world_file(chessboard_dir, made.spec, comment);
      // The file as written must load and be valid, as any world file.
      pmesh::sim::load_world_file(chessboard_dir);
      std::printf(
          "wrote %s world %s to %s: %zu walls/boxes, %zu cylinders, %zu moving, %zu doors, "
          "route %.1f m\n",
          generate.c_str(), made.spec.name.c_str(), chessboard_dir.c_str(), made.spec.boxes.size(),
          made.spec.cylinders.size(), made.spec.movers.size(), made.spec.doors.size(),
          made.route_length_m);
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pioneer-sim: %s\n", e.what());
      return 2;
    }
  }
  if (!write_calibration.empty() || chessboards > 0) {
    try {
      pmesh::sim::WorldSpec spec = pmesh::sim::load_world_file(resolve_world(world));
      const pmesh::sim::StereoRig rig(spec.camera);
      if (!write_calibration.empty()) {
        rig.calibration().save(write_calibration);
        std::printf("wrote the camera's true calibration to %s\n", write_calibration.c_str());
      }
      if (chessboards > 0) {
        if (chessboard_dir.empty())
          throw std::invalid_argument("--render-chessboards needs --out DIR");
        const auto files = pmesh::sim::write_chessboard_set(rig, chessboards, chessboard_dir, seed);
        std::printf("wrote %zu chessboard pairs, pairs.xml and true_calibration.yml to %s\n",
                    files.size(), chessboard_dir.c_str());
      }
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pioneer-sim: %s\n", e.what());
      return 2;
    }
  }

  pmesh::sim::RunOptions run_options;
  pmesh::sim::SimConfig sim_config;
  try {
    run_options.speed = pmesh::sim::SimPacer::parse_speed(speed);
    if (run_options.speed) pmesh::validation::check_number("--speed", *run_options.speed, kSpeed);
    if (!start_pose.empty()) sim_config.start_pose = parse_pose(start_pose);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pioneer-sim: %s\n", e.what());
    return 2;
  }
  if (duration > 0) run_options.duration_s = duration;
  sim_config.seed = seed;
  sim_config.sonar.noise_stddev_m = sonar_noise;
  if (gyro) sim_config.gyro = gyro_config;
  sim_config.true_odometry = true_odometry;

  return pmesh::run_service("pioneer-sim", common, [&](pmesh::ServiceContext& ctx) {
    const std::string world_path = resolve_world(world);
    pmesh::sim::WorldSpec spec = pmesh::sim::load_world_file(world_path);
    if (camera_rate > 0) spec.camera.rate_hz = camera_rate;
    if (sim_config.start_pose) {
      const std::string problem = pmesh::sim::start_pose_problem(spec, *sim_config.start_pose);
      if (!problem.empty()) throw std::invalid_argument("--start-pose: " + problem);
    }
    pmesh::sim::Simulation sim(spec, sim_config);

    pmesh::sim::ArcosServerConfig server_config;
    server_config.bind_address = bind;
    server_config.port = port;
    server_config.pty_link = pty;
    server_config.robot_name = ctx.robot();
    server_config.has_gyro = sim.has_gyro();
    server_config.log = [](const std::string& line) { spdlog::warn("{}", line); };
    pmesh::sim::ArcosServer server(server_config, sim);
    pmesh::sim::SimTruthPublisher truth(ctx.participant());

    const auto& start = sim.start_pose();
    spdlog::info(
        "world {} ({}): {} boxes/walls, {} cylinders; start ({:.2f}, {:.2f}, {:.0f} deg); speed "
        "{}; "
        "ARCOS on {}:{}{}",
        spec.name, world_path, spec.boxes.size(), spec.cylinders.size(), start.x, start.y,
        start.theta * 180 / std::numbers::pi, speed, bind, server.port(),
        server.pty_path().empty() ? "" : " and " + server.pty_path());
    if (sim_config.gyro) {
      spdlog::info(
          "gyro fitted (CONFIG gyro type 2): the SIP heading integrates it; bias {} deg/s, angle "
          "random walk {} deg/sqrt(s), scale error {}",
          gyro_config.bias_deg_s, gyro_config.noise_deg_per_sqrt_s, gyro_config.scale_error);
    }
    if (sim_config.true_odometry)
      spdlog::info("--true-odometry: the SIP's pose is the true pose, not dead reckoning");
    // Tests and scripts wait for this line to know the server is up (and which port it took).
    std::printf("pioneer-sim ready: arcos %s:%u\n", bind.c_str(), server.port());
    std::fflush(stdout);
    ctx.set_state(pmesh_SERVICE_RUNNING, "simulating " + spec.name);

    pmesh::sim::SimRunner runner(sim, &server, run_options);
    // The camera renders on its own thread; the loop only hands it the pose of each exposure.
    std::unique_ptr<pmesh::sim::StereoFramePublisher> frames;
    std::unique_ptr<pmesh::sim::SimCamera> camera;
    if (!no_camera) {
      std::optional<pmesh::stereo::FrameCodec> codec;
      if (camera_encoding == "jpeg" || camera_encoding == "png")
        codec.emplace(pmesh::stereo::parse_frame_encoding(camera_encoding), camera_quality);
      frames = std::make_unique<pmesh::sim::StereoFramePublisher>(ctx.participant(), camera_key,
                                                                  std::move(codec));
      pmesh::sim::SimCameraOptions camera_options;
      camera_options.format = camera_encoding == "bgr8" ? pmesh::sim::PixelFormat::Bgr8
                                                        : pmesh::sim::PixelFormat::Mono8;
      camera_options.seed = seed;
      camera_options.wait_when_busy = camera_wait;
      camera = std::make_unique<pmesh::sim::SimCamera>(
          spec, camera_options, [&](const pmesh::sim::StereoImages& images) {
            try {
              frames->publish(images);
            } catch (const std::exception& e) {
              spdlog::error("StereoFrame {} not published: {}", images.index, e.what());
            }
          });
      // Frames nobody receives are not rendered: a run without stereo-depth (or pmesh-topic)
      // listening costs no camera time.
      camera->set_demand([&] { return frames->writer().status().matched_readers > 0; });
      runner.set_after_slice([&](const pmesh::sim::Simulation& s) { camera->after_step(s); });
      spdlog::info("camera '{}': {}x{} {} at {:.1f} Hz simulated, baseline {:.3f} m", camera_key,
                   spec.camera.width, spec.camera.height, camera_encoding, spec.camera.rate_hz,
                   spec.camera.baseline);
    }
    bool goal_logged = false;
    const pmesh::sim::RunSummary summary =
        runner.run([&](std::chrono::nanoseconds d) { return ctx.wait_for(d); },
                   [&] {
                     if (ctx.stop_requested()) return true;
                     if (goal_radius <= 0 || !spec.goal) return false;
                     const auto pose = sim.robot().pose();
                     if (std::hypot(pose.x - spec.goal->x, pose.y - spec.goal->y) > goal_radius)
                       return false;
                     if (!goal_logged) {
                       spdlog::info("goal reached at {:.1f} s: ({:.2f}, {:.2f}) within {:.2f} m",
                                    sim.sim_seconds(), pose.x, pose.y, goal_radius);
                       goal_logged = true;
                     }
                     return true;
                   },
                   [&](const pmesh::sim::Simulation& s) { truth.publish(s); });
    server.poll(sim.sim_time());  // let the stop reach a client's last SIP
    sim.record_final_sample();    // the instant the run ended (at the goal, say) is in the picture
    spdlog::info("{}", summary.line());
    spdlog::info("{}", pmesh::sim::arcos_summary(server.stats()));
    if (camera) {
      camera->finish();
      spdlog::info("camera: {} frames rendered ({:.1f} ms a pair), {} dropped while rendering",
                   camera->frames_rendered(), camera->mean_render_ms(), camera->frames_dropped());
      camera.reset();  // joins the worker before the publisher goes
    }
    if (!trajectory_csv.empty()) {
      pmesh::sim::write_trajectory_csv(trajectory_csv, sim.trajectory().samples());
      spdlog::info("trajectory CSV written to {}", trajectory_csv);
    }
    if (!png.empty()) {
      pmesh::sim::write_trajectory_png(png, spec, sim.trajectory().samples(),
                                       sim.truth().collisions());
      spdlog::info("trajectory picture written to {}", png);
    }
    return 0;
  });
}
