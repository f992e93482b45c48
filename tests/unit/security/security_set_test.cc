// SecuritySet: finds one identity's files in a set, refuses a set it cannot use with a message
// naming the file, and writes a <Security> section into a Cyclone configuration.
#include "idl/security/security_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace pmesh {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* kCert = "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n";
const char* kKey = "-----BEGIN PRIVATE KEY-----\nMIGH\n-----END PRIVATE KEY-----\n";
const char* kSigned =
    "MIME-Version: 1.0\nContent-Type: multipart/signed; "
    "protocol=\"application/x-pkcs7-signature\"\n\n<dds/>\n";

void write(const fs::path& path, const std::string& text, fs::perms mode = fs::perms(0644)) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  fs::permissions(path, mode);
}

// A set with the layout make-security-set writes (contents only look the part).
class SecuritySetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pmesh-security-set-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    write(dir_ / "identity_ca.pem", kCert);
    write(dir_ / "permissions_ca.pem", kCert);
    write(dir_ / "governance.p7s", kSigned);
    write(dir_ / "sip-bridge/cert.pem", kCert);
    write(dir_ / "sip-bridge/key.pem", kKey, fs::perms(0600));
    write(dir_ / "sip-bridge/permissions.p7s", kSigned);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string error_for(const std::string& identity) {
    try {
      SecuritySet set(dir_.string(), identity);
    } catch (const SecuritySetError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(SecuritySetTest, FindsTheSixFilesOfAnIdentity) {
  const SecuritySet set(dir_.string(), "sip-bridge");
  EXPECT_EQ(set.files().identity_ca, (dir_ / "identity_ca.pem").string());
  EXPECT_EQ(set.files().permissions_ca, (dir_ / "permissions_ca.pem").string());
  EXPECT_EQ(set.files().governance, (dir_ / "governance.p7s").string());
  EXPECT_EQ(set.files().identity_certificate, (dir_ / "sip-bridge/cert.pem").string());
  EXPECT_EQ(set.files().private_key, (dir_ / "sip-bridge/key.pem").string());
  EXPECT_EQ(set.files().permissions, (dir_ / "sip-bridge/permissions.p7s").string());
}

TEST_F(SecuritySetTest, MakesRelativeDirectoriesAbsolute) {
  const auto cwd = fs::current_path();
  fs::current_path(dir_.parent_path());
  const SecuritySet set(dir_.filename().string(), "sip-bridge");
  fs::current_path(cwd);
  EXPECT_TRUE(fs::path(set.files().private_key).is_absolute()) << set.files().private_key;
}

TEST_F(SecuritySetTest, AnUnknownIdentityNamesTheDirectoryItLookedFor) {
  const std::string e = error_for("fuzzy-controller");
  EXPECT_THAT(e, HasSubstr("no identity 'fuzzy-controller'"));
  EXPECT_THAT(e, HasSubstr((dir_ / "fuzzy-controller").string()));
}

TEST_F(SecuritySetTest, ANameThatIsAPathIsRefused) {
  EXPECT_THAT(error_for("../sip-bridge"), HasSubstr("not a name"));
  EXPECT_THAT(error_for(""), HasSubstr("not a name"));
}

TEST_F(SecuritySetTest, AMissingSetIsNamed) {
  EXPECT_THAT(
      [] {
        try {
          SecuritySet("/nonexistent/pmesh-set", "sip-bridge");
        } catch (const SecuritySetError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("/nonexistent/pmesh-set: no such directory"));
}

TEST_F(SecuritySetTest, EachMissingFileIsNamed) {
  for (const char* file :
       {"identity_ca.pem", "permissions_ca.pem", "governance.p7s", "sip-bridge/cert.pem",
        "sip-bridge/key.pem", "sip-bridge/permissions.p7s"}) {
    SetUp();
    fs::remove(dir_ / file);
    const std::string e = error_for("sip-bridge");
    EXPECT_THAT(e, HasSubstr((dir_ / file).string() + ": no such file")) << file;
  }
}

TEST_F(SecuritySetTest, FilesOfTheWrongKindAreRefused) {
  write(dir_ / "sip-bridge/cert.pem", kKey);
  EXPECT_THAT(error_for("sip-bridge"), HasSubstr("cert.pem: not a PEM certificate"));
  SetUp();
  write(dir_ / "sip-bridge/key.pem", kCert, fs::perms(0600));
  EXPECT_THAT(error_for("sip-bridge"), HasSubstr("key.pem: not a PEM private key"));
  SetUp();
  write(dir_ / "governance.p7s", "<dds/>\n");  // the unsigned XML
  EXPECT_THAT(error_for("sip-bridge"), HasSubstr("governance.p7s: not an S/MIME signed document"));
  SetUp();
  write(dir_ / "sip-bridge/permissions.p7s", "");
  EXPECT_THAT(error_for("sip-bridge"), HasSubstr("permissions.p7s: empty file"));
}

TEST_F(SecuritySetTest, APrivateKeyOthersCanReadIsRefused) {
  fs::permissions(dir_ / "sip-bridge/key.pem", fs::perms(0644));
  const std::string e = error_for("sip-bridge");
  EXPECT_THAT(e, HasSubstr("key.pem: readable by group or others; chmod 600"));
}

TEST_F(SecuritySetTest, TheSecurityElementNamesEveryFileAndPlugin) {
  const SecuritySet set(dir_.string(), "sip-bridge");
  const SecurityPlugins plugins{"/p/auth.so", "/p/ac.so", "/p/crypto.so"};
  const std::string x = set.security_element(plugins);
  EXPECT_THAT(x, HasSubstr("<IdentityCA>file:" + set.files().identity_ca + "</IdentityCA>"));
  EXPECT_THAT(x, HasSubstr("<IdentityCertificate>file:" + set.files().identity_certificate +
                           "</IdentityCertificate>"));
  EXPECT_THAT(x, HasSubstr("<PrivateKey>file:" + set.files().private_key + "</PrivateKey>"));
  EXPECT_THAT(x,
              HasSubstr("<PermissionsCA>file:" + set.files().permissions_ca + "</PermissionsCA>"));
  EXPECT_THAT(x, HasSubstr("<Governance>file:" + set.files().governance + "</Governance>"));
  EXPECT_THAT(x, HasSubstr("<Permissions>file:" + set.files().permissions + "</Permissions>"));
  EXPECT_THAT(x, HasSubstr("<Library path=\"/p/auth.so\" initFunction=\"init_authentication\" "
                           "finalizeFunction=\"finalize_authentication\"/>"));
  EXPECT_THAT(x, HasSubstr("<Library path=\"/p/ac.so\" initFunction=\"init_access_control\""));
  EXPECT_THAT(x, HasSubstr("<Library path=\"/p/crypto.so\" initFunction=\"init_crypto\""));
}

TEST_F(SecuritySetTest, PathsAreEscapedForXml) {
  const fs::path odd = dir_.string() + "-a&b<c>";
  fs::remove_all(odd);
  fs::copy(dir_, odd, fs::copy_options::recursive);
  const SecuritySet set(odd.string(), "sip-bridge");
  const std::string x = set.security_element({"/p/a.so", "/p/b.so", "/p/c.so"});
  EXPECT_THAT(x, HasSubstr("-a&amp;b&lt;c&gt;/identity_ca.pem"));
  EXPECT_THAT(x, ::testing::Not(HasSubstr("a&b")));
  fs::remove_all(odd);
}

TEST(SecuritySetConfig, GoesIntoTheFirstDomainElement) {
  const std::string config =
      "<?xml version=\"1.0\"?>\n<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
      "  <Domain id=\"any\">\n    <General/>\n  </Domain>\n</CycloneDDS>\n";
  const std::string out = SecuritySet::with_security(config, "<Security>S</Security>\n");
  EXPECT_EQ(out,
            "<?xml version=\"1.0\"?>\n<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
            "  <Domain id=\"any\">\n<Security>S</Security>\n\n    <General/>\n  </Domain>\n"
            "</CycloneDDS>\n");
}

TEST(SecuritySetConfig, AnEmptyDomainElementIsOpened) {
  const std::string out = SecuritySet::with_security("<CycloneDDS><Domain id=\"7\"/></CycloneDDS>",
                                                     "<Security>S</Security>");
  EXPECT_EQ(out, "<CycloneDDS><Domain id=\"7\">\n<Security>S</Security></Domain></CycloneDDS>");
}

TEST(SecuritySetConfig, AConfigWithoutDomainGetsOne) {
  const std::string out = SecuritySet::with_security("<CycloneDDS><DomainNot/></CycloneDDS>",
                                                     "<Security>S</Security>\n");
  EXPECT_EQ(out,
            "<CycloneDDS><DomainNot/><Domain id=\"any\">\n<Security>S</Security>\n</Domain>\n"
            "</CycloneDDS>");
}

TEST(SecuritySetConfig, RefusesAConfigThatHasSecurityAlreadyOrIsNotCyclones) {
  EXPECT_THROW(SecuritySet::with_security(
                   "<CycloneDDS><Domain><Security></Security></Domain></CycloneDDS>", "<S/>"),
               SecuritySetError);
  EXPECT_THROW(SecuritySet::with_security("<OpenSplice/>", "<S/>"), SecuritySetError);
}

TEST(SecurityPluginsTest, AMissingPluginIsNamed) {
  try {
    SecurityPlugins::in_directory("/nonexistent/plugins");
    FAIL() << "no error";
  } catch (const SecuritySetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/plugins/libdds_security_auth.so: no such file"));
  }
}

}  // namespace
}  // namespace pmesh
