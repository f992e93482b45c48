#include "tests/integration/security/security_set_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {

std::string make_security_set_script() {
  return std::string(PMESH_SOURCE_DIR) + "/deploy/security/make-security-set";
}

int run_logged(const std::vector<std::string>& argv, std::string& log) {
  const auto result = run_program(argv, std::chrono::seconds(120));
  log += result.out + result.err;
  return result.exit_code;
}

namespace {

std::optional<SecuritySets> make_sets(std::string& log) {
  SecuritySets sets;
  sets.robot = temp_dir("security-robot");
  sets.foreign = temp_dir("security-foreign");
  if (run_logged({make_security_set_script(), "--robot", "pioneer", sets.robot}, log) != 0 ||
      run_logged({make_security_set_script(), "--identity", "pmesh-topic", sets.foreign}, log) !=
          0) {
    return std::nullopt;
  }
  // An identity of the robot's CA whose certificate is already out of date: notAfter a day
  // before notBefore (openssl's x509 takes negative days). Same subject as pmesh-topic, so its
  // signed permissions document fits, and only the date is wrong.
  const std::string dir = sets.robot + "/" + SecuritySets::kExpiredIdentity;
  std::filesystem::create_directories(dir);
  const std::string openssl = "/usr/bin/openssl";
  if (run_logged({openssl, "genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256",
                  "-out", dir + "/key.pem"},
                 log) != 0 ||
      run_logged({openssl, "req", "-new", "-key", dir + "/key.pem", "-subj",
                  "/O=pioneer-mesh/OU=pioneer/CN=pmesh-topic", "-out", dir + "/cert.csr"},
                 log) != 0 ||
      run_logged(
          {openssl, "x509", "-req", "-in", dir + "/cert.csr", "-CA",
           sets.robot + "/identity_ca.pem", "-CAkey", sets.robot + "/private/identity_ca_key.pem",
           "-CAserial", sets.robot + "/private/identity_ca.srl", "-days", "-1", "-out",
           dir + "/cert.pem"},
          log) != 0) {
    return std::nullopt;
  }
  std::filesystem::permissions(dir + "/key.pem", std::filesystem::perms(0600));
  std::filesystem::copy_file(sets.robot + "/pmesh-topic/permissions.p7s", dir + "/permissions.p7s");
  return sets;
}

}  // namespace

const SecuritySets& security_sets() {
  static std::string log;
  static const std::optional<SecuritySets> sets = make_sets(log);
  if (!sets) {
    ADD_FAILURE() << "making the security sets failed:\n" << log;
    static const SecuritySets none;
    return none;
  }
  return *sets;
}

}  // namespace pmesh::testing
