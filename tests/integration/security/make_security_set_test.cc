// deploy/security/make-security-set as an administrator uses it: a complete set whose
// certificates and signed documents openssl verifies against the set's CAs, private keys only
// their owner can read, permissions that grant what each program needs, an existing CA kept on a
// re-run (one identity reissued), and new CAs only with --force.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/integration/security/security_set_fixture.h"
#include "tests/support/child_process.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const char* const kIdentities[] = {"pioneer-sim",  "sip-bridge",    "fuzzy-controller",
                                   "stereo-depth", "stereo-camera", "pioneer-dashboard",
                                   "pmesh-topic",  "operator"};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

unsigned mode_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mode & 0777;
}

TEST(MakeSecuritySet, HelpSaysWhatItMakes) {
  const auto result = run_program({make_security_set_script(), "--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.out, HasSubstr("usage: deploy/security/make-security-set"));
  EXPECT_THAT(result.out, HasSubstr("--force"));
  const auto bad = run_program({make_security_set_script(), "--days", "soon", "/tmp/x"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("--days needs a positive number"));
}

TEST(MakeSecuritySet, EveryIdentityVerifiesAgainstTheSetsCas) {
  const std::string dir = security_sets().robot;
  ASSERT_FALSE(dir.empty());
  std::string log;
  std::vector<std::string> verify{"/usr/bin/openssl", "verify", "-CAfile",
                                  dir + "/identity_ca.pem"};
  for (const char* name : kIdentities)
    verify.push_back(dir + "/" + name + "/cert.pem");
  EXPECT_EQ(run_logged(verify, log), 0) << log;
  for (const char* name : kIdentities) {
    const std::string id = dir + "/" + name;
    EXPECT_EQ(run_logged({"/usr/bin/openssl", "smime", "-verify", "-in", id + "/permissions.p7s",
                          "-CAfile", dir + "/permissions_ca.pem", "-out", "/dev/null"},
                         log),
              0)
        << name << log;
    EXPECT_EQ(mode_of(id + "/key.pem"), 0600u) << name;
  }
  EXPECT_EQ(run_logged({"/usr/bin/openssl", "smime", "-verify", "-in", dir + "/governance.p7s",
                        "-CAfile", dir + "/permissions_ca.pem", "-out", "/dev/null"},
                       log),
            0)
      << log;
  EXPECT_EQ(mode_of(dir + "/private/identity_ca_key.pem"), 0600u);
  EXPECT_EQ(mode_of(dir + "/private/permissions_ca_key.pem"), 0600u);
  EXPECT_EQ(mode_of(dir + "/private"), 0700u);
  // A certificate of the foreign set is not one of this CA's.
  EXPECT_NE(run_logged({"/usr/bin/openssl", "verify", "-CAfile", dir + "/identity_ca.pem",
                        security_sets().foreign + "/pmesh-topic/cert.pem"},
                       log),
            0);
}

TEST(MakeSecuritySet, TheDocumentsSayWhatTheSpecificationAsksFor) {
  const std::string dir = security_sets().robot;
  const std::string governance = read(dir + "/governance.xml");
  EXPECT_THAT(governance,
              HasSubstr("<allow_unauthenticated_participants>false</allow_unauthenticated_"
                        "participants>"));
  EXPECT_THAT(governance, HasSubstr("<discovery_protection_kind>ENCRYPT</"));
  EXPECT_THAT(governance, HasSubstr("<liveliness_protection_kind>ENCRYPT</"));
  EXPECT_THAT(governance, HasSubstr("<data_protection_kind>ENCRYPT</"));
  EXPECT_THAT(governance, HasSubstr("<enable_write_access_control>true</"));

  const std::string controller = read(dir + "/fuzzy-controller/permissions.xml");
  EXPECT_THAT(controller,
              HasSubstr("<subject_name>CN=fuzzy-controller,OU=pioneer,O=pioneer-mesh</"));
  EXPECT_THAT(controller, HasSubstr("<publish>\n          <topics>\n            "
                                    "<topic>WheelCommand</topic>"));
  EXPECT_THAT(controller, HasSubstr("<default>DENY</default>"));
  const std::string tool = read(dir + "/pmesh-topic/permissions.xml");
  EXPECT_THAT(tool, Not(HasSubstr("<publish>")));
  EXPECT_THAT(tool, HasSubstr("<subscribe>"));
  EXPECT_THAT(read(dir + "/pioneer-dashboard/permissions.xml"), Not(HasSubstr("WheelCommand")));
  EXPECT_THAT(read(dir + "/operator/permissions.xml"), HasSubstr("<topic>WheelCommand</topic>"));
  // Every program publishes its heartbeat.
  for (const char* name : kIdentities) {
    if (std::string(name) == "pmesh-topic") continue;
    EXPECT_THAT(read(dir + "/" + name + "/permissions.xml"),
                HasSubstr("<topic>ServiceStatus</topic>"))
        << name;
  }
}

TEST(MakeSecuritySet, ARerunKeepsTheCaAndReissuesOnlyWhatItIsAskedFor) {
  const std::string dir = temp_dir("security-rerun");
  std::string log;
  ASSERT_EQ(run_logged({make_security_set_script(), "--identity", "sip-bridge", "--identity",
                        "operator", dir},
                       log),
            0)
      << log;
  const std::string ca = read(dir + "/identity_ca.pem");
  const std::string ca_key = read(dir + "/private/identity_ca_key.pem");
  const std::string operator_cert = read(dir + "/operator/cert.pem");
  const std::string bridge_key = read(dir + "/sip-bridge/key.pem");

  // Rotating the bridge: a new key and certificate from the same CA; the operator untouched.
  ASSERT_EQ(run_logged({make_security_set_script(), "--identity", "sip-bridge", dir}, log), 0)
      << log;
  EXPECT_THAT(log, HasSubstr("keeping the existing identity CA"));
  EXPECT_EQ(read(dir + "/identity_ca.pem"), ca);
  EXPECT_EQ(read(dir + "/private/identity_ca_key.pem"), ca_key);
  EXPECT_EQ(read(dir + "/operator/cert.pem"), operator_cert);
  EXPECT_NE(read(dir + "/sip-bridge/key.pem"), bridge_key);
  EXPECT_EQ(run_logged({"/usr/bin/openssl", "verify", "-CAfile", dir + "/identity_ca.pem",
                        dir + "/sip-bridge/cert.pem"},
                       log),
            0)
      << log;

  // --force: new CAs.
  ASSERT_EQ(
      run_logged({make_security_set_script(), "--force", "--identity", "sip-bridge", dir}, log), 0)
      << log;
  EXPECT_NE(read(dir + "/identity_ca.pem"), ca);
  EXPECT_EQ(mode_of(dir + "/sip-bridge/key.pem"), 0600u);
}

}  // namespace
}  // namespace pmesh::testing
