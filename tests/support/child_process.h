// ChildProcess: a program an integration test starts, with its output captured to files, and
// always cleaned up: the destructor sends SIGTERM, waits, then SIGKILLs what is left. Each child
// leads its own process group so that nothing it starts outlives the test either.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace pmesh::testing {

class ChildProcess {
 public:
  // Starts `argv[0]` (a path) with the given arguments; extra_env entries are NAME=VALUE.
  ChildProcess(std::vector<std::string> argv, std::vector<std::string> extra_env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();

  // Sends `sig` to the child's process group.
  void signal(int sig);

  // Waits for the child to exit; its exit code (128 + signal when killed), or nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);

  // SIGTERM, then SIGKILL after `grace`; returns the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));

  // Everything the child wrote so far.
  std::string stdout_text() const;
  std::string stderr_text() const;

  // Waits until the child's stdout contains `text`; false on timeout or when the child exited.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string stdout_path_;
  std::string stderr_path_;
};

// Runs a program to completion (with a timeout) and returns its exit code and output.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
RunResult run_program(std::vector<std::string> argv,
                      std::chrono::milliseconds timeout = std::chrono::seconds(60),
                      std::vector<std::string> extra_env = {});

}  // namespace pmesh::testing
