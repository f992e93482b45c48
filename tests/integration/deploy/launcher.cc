#include "launcher.h"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "tests/support/test_environment.h"

namespace pmesh::testing {

using namespace std::chrono_literals;

std::string launcher_path() {
  return std::string(PMESH_SOURCE_DIR) + "/deploy/pioneer-mesh";
}

Launcher::Launcher(std::string run_dir, std::vector<std::string> env,
                   std::vector<std::string> prefix)
    : run_dir_(std::move(run_dir)), env_(std::move(env)), prefix_(std::move(prefix)) {
  // The build tree's programs, whatever PMESH_BUILD_DIR the person running the test has.
  env_.push_back("PMESH_BIN_DIR=" + bin_dir());
  env_.push_back("PMESH_STOP_DEADLINE=5");
}

Launcher::~Launcher() {
  run({"down"});
  kill_all();
}

std::vector<std::string> Launcher::argv(const std::vector<std::string>& args) const {
  std::vector<std::string> argv = prefix_;
  argv.push_back(launcher_path());
  argv.push_back("--run-dir");
  argv.push_back(run_dir_);
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

RunResult Launcher::run(const std::vector<std::string>& args) const {
  return run_program(argv(args), 300s, env_);  // a failure guard only
}

std::unique_ptr<ChildProcess> Launcher::start(const std::vector<std::string>& args) const {
  return std::make_unique<ChildProcess>(argv(args), env_);
}

int Launcher::pid(const std::string& service) const {
  std::ifstream f(run_dir_ + "/" + service + ".pid");
  int pid = -1;
  if (!(f >> pid)) return -1;
  return pid;
}

void Launcher::kill_all() const {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(run_dir_, ec)) {
    if (entry.path().extension() != ".pid") continue;
    std::ifstream f(entry.path());
    int pid = -1;
    if (f >> pid && pid > 1) ::kill(pid, SIGKILL);
  }
}

}  // namespace pmesh::testing
