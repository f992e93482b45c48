// pioneer-dashboard --once against publishers on the mesh prints the values they published.
#include <gtest/gtest.h>

#include "fake_mesh.h"
#include "tests/support/child_process.h"

namespace pmesh::testing {
namespace {

using namespace std::chrono_literals;

TEST(DashboardOnce, PrintsTheLiveValuesOfTheRobotAskedFor) {
  FakeMesh mesh("once-robot");
  FakeMesh other("once-other",
                 KnownValues{.sonar = {4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f, 4.44f}});
  const RunResult run = run_program(
      {program("pioneer-dashboard"), "--once", "--robot", "once-robot", "--domain",
       std::to_string(test_domain()), "--once-wait", "3", "--width", "100", "--height", "40"},
      60s);
  SCOPED_TRACE(run.out + "\n--- stderr ---\n" + run.err);
  ASSERT_EQ(run.exit_code, 0);
  // Its own page, not once-other's. (No exact robot count: the two robots here are not
  // necessarily all there are on this domain.)
  EXPECT_NE(run.out.find("robot once-robot ("), std::string::npos);
  EXPECT_NE(run.out.find("0 0.42"), std::string::npos);
  EXPECT_NE(run.out.find("3 1.57"), std::string::npos);
  EXPECT_NE(run.out.find("7 0.28"), std::string::npos);
  EXPECT_NE(run.out.find("nearest 0.28 m (beam 7)"), std::string::npos);
  EXPECT_EQ(run.out.find("4.44"),
            std::string::npos);  // the other robot's numbers stay on its own page
  EXPECT_NE(run.out.find("DEGRADED"), std::string::npos);
  EXPECT_NE(run.out.find("0.84 m  sonar"), std::string::npos);
  EXPECT_NE(run.out.find("2.37 m  stereo"), std::string::npos);
  EXPECT_NE(run.out.find("front 1.87 m"), std::string::npos);
  EXPECT_NE(run.out.find("x   1.23 y  -0.45"), std::string::npos);
  EXPECT_NE(run.out.find("+0.25"), std::string::npos);
  EXPECT_NE(run.out.find("+0.35"), std::string::npos);
  EXPECT_NE(run.out.find("CONNECTED"), std::string::npos);
  EXPECT_NE(run.out.find("fake-service       alive"), std::string::npos);
  EXPECT_EQ(run.out.find('\x1b'), std::string::npos);  // plain text, no terminal codes
}

TEST(DashboardOnce, MarksAQuietRobotStaleAndItsServicesGone) {
  FakeMesh mesh("quiet-robot");
  std::this_thread::sleep_for(500ms);
  mesh.fall_silent();
  // Longer than the 3 s after which a service without heartbeat counts as gone.
  std::this_thread::sleep_for(3500ms);
  const RunResult run =
      run_program({program("pioneer-dashboard"), "--once", "--robot", "quiet-robot", "--domain",
                   std::to_string(test_domain()), "--once-wait", "1.5"},
                  60s);
  SCOPED_TRACE(run.out + "\n--- stderr ---\n" + run.err);
  ASSERT_EQ(run.exit_code, 0);
  // The transient-local RobotState and heartbeat still arrive, with their old stamps.
  EXPECT_NE(run.out.find("x   1.23 y  -0.45"), std::string::npos);
  EXPECT_NE(run.out.find("STALE"), std::string::npos);
  EXPECT_NE(run.out.find("LOST?"), std::string::npos);
  EXPECT_NE(run.out.find("fake-service       GONE"), std::string::npos);
}

}  // namespace
}  // namespace pmesh::testing
