// The onboard computer's systemd units as `pioneer-mesh install-systemd` writes them: checked
// with `systemd-analyze verify` (skipped where systemd-analyze is missing), and their content:
// restart on failure, the serial device the bridge waits for, the controller stopping first.
// Also: the launcher is shellcheck-clean (skipped where shellcheck is missing).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "launcher.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string find_tool(const std::string& name) {
  for (const char* dir : {"/usr/bin/", "/bin/", "/usr/local/bin/"}) {
    const std::string path = dir + name;
    if (::access(path.c_str(), X_OK) == 0) return path;
  }
  return "";
}

TEST(SystemdUnits, InstallWritesUnitsThatSystemdAnalyzeAccepts) {
  const std::string dest = temp_dir("systemd-units");
  Launcher launcher(dest + "/run");
  const RunResult install =
      launcher.run({"install-systemd", "onboard", "--destdir", dest, "--bindir", bin_dir(), "--set",
                    "serial=/dev/ttyUSB0", "--robot", "p3at", "--domain", "7"});
  ASSERT_EQ(install.exit_code, 0) << install.out << install.err;

  const std::string units = dest + "/etc/systemd/system";
  const std::string unit = read(units + "/pioneer-mesh@.service");
  EXPECT_TRUE(contains(unit, "Restart=on-failure")) << unit;
  EXPECT_TRUE(contains(unit, "ExecStart=" + bin_dir() + "/%i $PMESH_ARGS")) << unit;
  EXPECT_TRUE(contains(unit, "SupplementaryGroups=dialout")) << unit;
  EXPECT_TRUE(
      contains(read(units + "/pioneer-mesh.target"),
               "Wants=pioneer-mesh@sip-bridge.service pioneer-mesh@fuzzy-controller.service"));
  const std::string serial = read(units + "/pioneer-mesh@sip-bridge.service.d/serial.conf");
  EXPECT_TRUE(contains(serial, "After=dev-ttyUSB0.device")) << serial;
  EXPECT_TRUE(contains(read(units + "/pioneer-mesh@fuzzy-controller.service.d/order.conf"),
                       "After=pioneer-mesh@sip-bridge.service"));
  const std::string conf = dest + "/etc/pioneer-mesh";
  EXPECT_TRUE(contains(read(conf + "/sip-bridge.conf"), "PMESH_ARGS=--serial /dev/ttyUSB0"));
  const std::string mesh = read(conf + "/mesh.conf");
  EXPECT_TRUE(contains(mesh, "PMESH_DOMAIN=7")) << mesh;
  EXPECT_TRUE(contains(mesh, "PMESH_ROBOT=p3at")) << mesh;
  EXPECT_TRUE(contains(mesh, "PMESH_CDDS_CONFIG=/etc/pioneer-mesh/cyclonedds.xml")) << mesh;
  EXPECT_TRUE(contains(read(conf + "/cyclonedds.xml"), "<CycloneDDS"));

  const std::string analyze = find_tool("systemd-analyze");
  if (analyze.empty()) GTEST_SKIP() << "systemd-analyze is not installed: units not verified";
  // verify loads the template and the drop-ins from the folder the instances are named in.
  const RunResult verify = run_program(
      {"/bin/sh", "-c",
       "cd '" + units + "' && " + analyze +
           " verify pioneer-mesh@sip-bridge.service pioneer-mesh@fuzzy-controller.service "
           "pioneer-mesh.target"},
      std::chrono::seconds(300));
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_EQ(verify.err, "") << "systemd-analyze verify complained";
  std::printf("systemd-analyze verify: clean (%s)\n", units.c_str());
}

TEST(SystemdUnits, LauncherIsShellcheckClean) {
  const std::string shellcheck = find_tool("shellcheck");
  if (shellcheck.empty()) GTEST_SKIP() << "shellcheck is not installed: launcher not checked";
  const RunResult r = run_program(
      {"/bin/sh", "-c",
       "cd '" + std::string(PMESH_SOURCE_DIR) + "/deploy' && " + shellcheck + " -x pioneer-mesh"},
      std::chrono::seconds(300));  // a failure guard: shellcheck is slow on a loaded machine
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
}  // namespace pmesh::testing
