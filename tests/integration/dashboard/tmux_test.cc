// pioneer-dashboard on a real terminal: run under tmux (a private server, killed at the end),
// against publishers in this test, reading what it drew with `tmux capture-pane`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "fake_mesh.h"
#include "tests/support/child_process.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;

// A tmux server of this test alone, with one session running `command`, 100x30.
class Tmux {
 public:
  explicit Tmux(const std::string& command) : socket_("pmesh-test-" + std::to_string(getpid())) {
    const RunResult r = tmux(
        {"-f", "/dev/null", "new-session", "-d", "-s", "dash", "-x", "100", "-y", "30", command});
    started_ = r.exit_code == 0;
    if (!started_) ADD_FAILURE() << "tmux new-session failed: " << r.out << r.err;
  }
  ~Tmux() { tmux({"kill-server"}); }

  bool started() const { return started_; }

  RunResult tmux(std::vector<std::string> args) const {
    std::vector<std::string> argv{"/usr/bin/tmux", "-L", socket_};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv, 20s);
  }

  std::string capture() const { return tmux({"capture-pane", "-p", "-t", "dash"}).out; }

  // Waits until the pane satisfies `ok`; returns the last capture either way.
  std::string wait_for(const std::function<bool(const std::string&)>& ok,
                       std::chrono::seconds timeout = 30s) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::string pane;
    while (std::chrono::steady_clock::now() < until) {
      pane = capture();
      if (ok(pane)) return pane;
      std::this_thread::sleep_for(200ms);
    }
    return pane;
  }
  std::string wait_for_text(const std::string& text, std::chrono::seconds timeout = 30s) const {
    return wait_for([&](const std::string& p) { return p.find(text) != std::string::npos; },
                    timeout);
  }

  void keys(const std::string& key) const { tmux({"send-keys", "-t", "dash", key}); }
  void resize(int cols, int rows) const {
    tmux({"resize-window", "-t", "dash", "-x", std::to_string(cols), "-y", std::to_string(rows)});
  }

 private:
  std::string socket_;
  bool started_ = false;
};

// A script for the pane: runs the dashboard (its pid in `pid_file`), then reports how it
// exited and whether the terminal is back in cooked mode with echo, and stays for capture.
// `term` non-empty: the dashboard runs with that TERM.
std::string write_script(const std::string& dir, const std::string& robot,
                         const std::string& pid_file, const std::string& term = {}) {
  const std::string path = dir + "/run.sh";
  std::ofstream f(path);
  f << "#!/bin/sh\n"
    << (term.empty() ? "" : "export TERM=" + term + "\n")
    << "sh -c 'echo $$ > \"$0\"; exec \"$@\"' " << pid_file << " " << program("pioneer-dashboard")
    << " --robot " << robot << " --domain " << test_domain() << " --refresh 4\n"
    << "echo \"dashboard-exit=$?\"\n"
    << "echo \"modes: $(stty -a | tr ' ;' '\\n\\n' | grep -E '^-?(icanon|echo)$' | tr '\\n' ' "
       "')\"\n"
    << "exec sleep 600\n";
  f.close();
  chmod(path.c_str(), 0755);
  return path;
}

// PMESH_DASHBOARD_SHOW=1 prints every pane the test looks at, to see what the dashboard drew.
void show(const std::string& pane) {
  if (std::getenv("PMESH_DASHBOARD_SHOW"))
    std::printf("%s\n%s\n", std::string(40, '=').c_str(), pane.c_str());
}

bool has(const std::string& pane, const std::string& text) {
  return pane.find(text) != std::string::npos;
}

int widest_line(const std::string& pane) {
  std::istringstream in(pane);
  std::string line;
  int widest = 0;
  while (std::getline(in, line))
    widest = std::max(widest, static_cast<int>(line.size()));
  return widest;
}

TEST(DashboardTmux, ShowsPublishedNumbersRedrawsOnResizeAndQuitRestoresTheTerminal) {
  FakeMesh mesh("tmux-robot");
  const std::string dir = temp_dir("dashboard-tmux");
  Tmux tmux(write_script(dir, "tmux-robot", dir + "/pid"));
  ASSERT_TRUE(tmux.started());

  // The numbers published are the numbers shown.
  // (Fresh data is never marked stale; on a loaded machine one frame may catch a late sample, so
  // wait for a frame without STALE rather than expect every frame to be one.)
  std::string pane = tmux.wait_for([](const std::string& p) {
    return has(p, "7 0.28") && has(p, "fake-service") && !has(p, "STALE");
  });
  SCOPED_TRACE(pane);
  show(pane);
  EXPECT_TRUE(has(pane, "pioneer-dashboard | robot tmux-robot"));
  for (const char* text : {"0 0.42",        "1 0.91",
                           "2 1.33",        "3 1.57",
                           "4 2.26",        "5 3.08",
                           "6 0.77",        "7 0.28",
                           "DEGRADED",      "0.84 m  sonar",
                           "1.62 m  sonar", "2.37 m  stereo",
                           "front 1.87 m",  "x   1.23 y  -0.45",
                           "+0.25",         "+0.30",
                           "+0.21",         "+0.35",
                           "CONNECTED",     "100x30"}) {
    EXPECT_TRUE(has(pane, text)) << text;
  }
  EXPECT_FALSE(has(pane, "STALE"));

  // Smaller: redrawn to fit, the panels that no longer fit named as hidden.
  tmux.resize(80, 24);
  pane = tmux.wait_for_text("80x24");
  SCOPED_TRACE(pane);
  show(pane);
  EXPECT_TRUE(has(pane, "hidden:"));
  EXPECT_TRUE(has(pane, "7 0.28"));
  EXPECT_LE(widest_line(pane), 80);

  // Larger: three columns, nothing hidden.
  tmux.resize(130, 40);
  pane = tmux.wait_for_text("130x40");
  SCOPED_TRACE(pane);
  show(pane);
  EXPECT_FALSE(has(pane, "hidden:"));
  EXPECT_TRUE(has(pane, "History"));

  // Help, then q: the dashboard exits 0 and the shell's terminal is back as it was.
  tmux.keys("?");
  EXPECT_TRUE(has(tmux.wait_for_text("q        quit"), "q        quit"));
  tmux.keys("Escape");
  tmux.keys("q");
  pane = tmux.wait_for_text("modes:");
  SCOPED_TRACE(pane);
  show(pane);
  EXPECT_TRUE(has(pane, "dashboard-exit=0"));
  EXPECT_TRUE(has(pane, "modes: icanon echo"));
  EXPECT_FALSE(has(pane, "pioneer-dashboard | robot"));  // the alternate screen is gone
}

TEST(DashboardTmux, SigtermStopsItCleanlyAndRestoresTheTerminal) {
  FakeMesh mesh("sigterm-robot");
  const std::string dir = temp_dir("dashboard-sigterm");
  Tmux tmux(write_script(dir, "sigterm-robot", dir + "/pid"));
  ASSERT_TRUE(tmux.started());
  const std::string pane = tmux.wait_for_text("7 0.28");
  ASSERT_TRUE(has(pane, "7 0.28")) << pane;
  std::ifstream pid_file(dir + "/pid");
  pid_t pid = 0;
  pid_file >> pid;
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  const std::string after = tmux.wait_for_text("modes:");
  SCOPED_TRACE(after);
  show(after);
  EXPECT_TRUE(has(after, "dashboard-exit=0"));
  EXPECT_TRUE(has(after, "modes: icanon echo"));
  EXPECT_FALSE(has(after, "pioneer-dashboard | robot"));
}

TEST(DashboardTmux, WorksOnATerminalWithoutColour) {
  FakeMesh mesh("mono-robot");
  FakeMesh other("mono-other",
                 KnownValues{.sonar = {4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f}});
  const std::string dir = temp_dir("dashboard-mono");
  Tmux tmux(write_script(dir, "mono-robot", dir + "/pid", "vt100"));  // vt100: no colours
  ASSERT_TRUE(tmux.started());
  std::string pane = tmux.wait_for_text("7 0.28");
  SCOPED_TRACE(pane);
  show(pane);
  EXPECT_TRUE(has(pane, "pioneer-dashboard | robot mono-robot"));
  EXPECT_TRUE(has(pane, "DEGRADED"));
  // The keys reach it through a real terminal: tab to the other robot, p to pause.
  // (Tab until it shows: other tests' robots on this domain may come first.)
  for (int i = 0; i < 10 && !has(pane, "robot mono-other"); ++i) {
    tmux.keys("Tab");
    pane = tmux.wait_for_text("robot mono-other", 3s);
  }
  EXPECT_TRUE(has(pane, "robot mono-other")) << pane;
  EXPECT_TRUE(has(pane, "0 4.44")) << pane;
  tmux.keys("p");
  pane = tmux.wait_for_text("PAUSED");
  EXPECT_TRUE(has(pane, "PAUSED")) << pane;
  tmux.keys("q");
  pane = tmux.wait_for_text("modes:");
  EXPECT_TRUE(has(pane, "dashboard-exit=0")) << pane;
  EXPECT_TRUE(has(pane, "modes: icanon echo")) << pane;
}

}  // namespace
}  // namespace pmesh::testing
