// Launcher: deploy/pioneer-mesh driven by a test, in a run folder of the test's own. The
// services it starts run in sessions of their own (setsid), outside the test's process groups,
// so the destructor brings the mesh down and then SIGKILLs whatever a pid file still names:
// nothing outlives the test, also when it fails.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tests/support/child_process.h"

namespace pmesh::testing {

class Launcher {
 public:
  // `prefix` runs before the launcher (e.g. {"ip", "netns", "exec", "ns"}); env: NAME=VALUE.
  Launcher(std::string run_dir, std::vector<std::string> env = {},
           std::vector<std::string> prefix = {});
  ~Launcher();
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  // Runs `pioneer-mesh --run-dir DIR args...`, its output in out/err.
  RunResult run(const std::vector<std::string>& args) const;

  // The same, started in the background.
  std::unique_ptr<ChildProcess> start(const std::vector<std::string>& args) const;

  // The pid a service's pid file names, or -1.
  int pid(const std::string& service) const;

  // SIGKILLs every process the run folder's pid files name.
  void kill_all() const;

  const std::string& run_dir() const { return run_dir_; }

 private:
  std::vector<std::string> argv(const std::vector<std::string>& args) const;

  std::string run_dir_;
  std::vector<std::string> env_;
  std::vector<std::string> prefix_;
};

// The launcher's path in the source tree.
std::string launcher_path();

}  // namespace pmesh::testing
