#include "tests/support/test_environment.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace pmesh::testing {

int test_domain() {
  if (const char* env = std::getenv("PMESH_TEST_DOMAIN"); env && *env) return std::atoi(env);
  return 200;
}

std::string bin_dir() {
  if (const char* env = std::getenv("PMESH_BIN_DIR"); env && *env) return env;
  return std::string(PMESH_BINARY_DIR) + "/bin";
}

std::string program(const std::string& name) {
  return bin_dir() + "/" + name;
}

ParticipantConfig test_participant_config(const std::string& robot) {
  ParticipantConfig config;
  config.domain_id = test_domain();
  config.robot = robot;
  return config;
}

std::string temp_dir(const std::string& tag) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("pmesh-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace pmesh::testing
