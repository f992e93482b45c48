// pioneer-dashboard: the terminal monitor of the mesh. Thin main: flags, then the service
// skeleton runs either the interactive ncurses loop or one --once frame.
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <string>

#include "dashboard/dashboard.h"
#include "dashboard/mesh_adapter.h"
#include "dashboard/mesh_model.h"
#include "dashboard/ncurses_screen.h"
#include "dashboard/text_screen.h"
#include "idl/runtime/clock.h"
#include "idl/service/executor.h"
#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"

namespace {

using namespace std::chrono_literals;
using pmesh::dashboard::Dashboard;
using pmesh::validation::checked;
using pmesh::validation::Range;

struct Options {
  bool once = false;
  double once_wait_s = 2.0;
  double refresh_hz = 4.0;
  int width = 100;
  int height = 40;
  std::string log_file;
};

// On the terminal the dashboard draws on, log lines would scribble over the frame: they go to
// --log-file, or nowhere.
void move_logging_off_the_terminal(const std::string& log_file) {
  auto& sinks = spdlog::default_logger()->sinks();
  sinks.clear();
  if (log_file.empty()) {
    sinks.push_back(std::make_shared<spdlog::sinks::null_sink_mt>());
  } else {
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file));
  }
}

int run_once(pmesh::dashboard::MeshAdapter& adapter, Dashboard& dashboard, const Options& options) {
  // Long enough for discovery and for transient-local samples to arrive, and for a rate.
  pmesh::Executor executor;
  adapter.attach(executor);
  executor.loop().add_deadline(
      pmesh::EventLoop::Clock::now() + pmesh::from_seconds(options.once_wait_s),
      [&](pmesh::EventLoop::TimePoint) {
        executor.stop();
        return pmesh::EventLoop::kNever;
      });
  executor.spin();  // until --once-wait passed or shutdown was asked for
  adapter.update_counters();
  pmesh::dashboard::TextScreen screen(options.height, options.width);
  dashboard.render(screen, pmesh::now_ns());
  std::string text = screen.text();
  if (!text.empty() && text.back() != '\n')
    text += '\n';  // a shell prompt must not follow on the last row
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  return 0;
}

// The service loop: samples go to the model as they arrive, a frame is drawn every 1/--refresh
// seconds and after a key that asks for it, keys are read when the terminal has them.
int run_interactive(pmesh::dashboard::MeshAdapter& adapter, Dashboard& dashboard,
                    const Options& options) {
  pmesh::dashboard::NcursesScreen screen;
  move_logging_off_the_terminal(options.log_file);
  pmesh::Executor executor;
  adapter.attach(executor);
  auto draw = [&] {
    dashboard.render(screen, pmesh::now_ns());
    screen.flush();
  };
  // Every key ncurses has (a resize is reported as one); true when the frame must be redrawn.
  auto handle_keys = [&] {
    bool dirty = false;
    while (const auto key = screen.read_key(0ms)) {
      if (*key == pmesh::dashboard::NcursesScreen::kResized) {
        dirty = true;
        continue;
      }
      const auto result = dashboard.handle_key(*key, pmesh::now_ns());
      if (result == Dashboard::KeyResult::Quit) {
        executor.stop();
        return false;
      }
      if (result == Dashboard::KeyResult::Redraw) dirty = true;
    }
    return dirty;
  };
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options.refresh_hz));
  executor.loop().add_periodic(period, [&](pmesh::EventLoop::TimePoint) {
    handle_keys();
    if (executor.loop().stopped()) return;
    adapter.update_counters();
    draw();
  });
  // A resize can come as no key (another thread may take SIGWINCH): read_key checks the size, at
  // least every quarter second whatever --refresh is.
  executor.loop().add_periodic(250ms, [&](pmesh::EventLoop::TimePoint) {
    if (handle_keys()) draw();
  });
  executor.loop().add_fd([] { return STDIN_FILENO; },
                         [&](pmesh::EventLoop::TimePoint) {
                           if (handle_keys()) draw();
                         });
  adapter.update_counters();
  draw();
  executor.spin();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  pmesh::CommonOptions common;
  Options options;
  CLI::App app{"pioneer-dashboard: terminal monitor of the pioneer-mesh (keys: q p r tab ?)"};
  pmesh::add_common_options(app, common, "pioneer-dashboard");
  app.add_flag("--once", options.once,
               "Collect for --once-wait seconds, print one frame as plain text, exit");
  app.add_option("--once-wait", options.once_wait_s, "Seconds --once collects before printing")
      ->check(checked(Range::closed(0, 60, "s")))
      ->capture_default_str();
  app.add_option("--refresh", options.refresh_hz, "Frames per second on the terminal")
      ->check(checked(Range::closed(0.1, 60, "Hz")))
      ->capture_default_str();
  app.add_option("--width", options.width, "Columns of the --once frame")
      ->check(checked(Range::closed(20, 1000)))
      ->capture_default_str();
  app.add_option("--height", options.height, "Rows of the --once frame")
      ->check(checked(Range::closed(5, 1000)))
      ->capture_default_str();
  app.add_option("--log-file", options.log_file,
                 "Where log lines go while the terminal shows the dashboard");
  CLI11_PARSE(app, argc, argv);

  return pmesh::run_service("pioneer-dashboard", common, [&](pmesh::ServiceContext& ctx) {
    pmesh::dashboard::MeshModel model;
    pmesh::dashboard::MeshAdapter adapter(ctx.participant(), model);
    Dashboard dashboard(model, common.robot, common.domain);
    return options.once ? run_once(adapter, dashboard, options)
                        : run_interactive(adapter, dashboard, options);
  });
}
