// The DDS Security sets the security tests use, made once per test program with the project's
// own deploy/security/make-security-set: the robot's set, a set of another CA, and in the robot's
// set an identity whose certificate has expired.
#pragma once

#include <string>
#include <vector>

namespace pmesh::testing {

struct SecuritySets {
  std::string robot;    // the mesh's set, every identity of make-security-set
  std::string foreign;  // another set (other CAs) with only a pmesh-topic identity
  // In `robot`: "expired", the pmesh-topic subject with a certificate that ended yesterday.
  static constexpr const char* kExpiredIdentity = "expired";
};

// Makes the sets on first use (tens of seconds at most); fails the test with the script's output
// when it cannot.
const SecuritySets& security_sets();

// Path of the script under test.
std::string make_security_set_script();

// Runs `argv` and returns its exit code, appending its output to `log`.
int run_logged(const std::vector<std::string>& argv, std::string& log);

}  // namespace pmesh::testing
