// SecuritySet: one identity's files in a DDS Security set made by
// deploy/security/make-security-set, and the Cyclone DDS <Security> section that uses them. Plain
// C++ (no DDS): it checks the files (present, readable, the right kind, a private key not readable
// by others) and writes XML text; idl/runtime hands the text to Cyclone, which loads the plugins
// and verifies the certificates.
//
// A set's layout (DIR is what --security names, NAME the identity, by default the program's name):
//   DIR/identity_ca.pem  DIR/permissions_ca.pem  DIR/governance.p7s
//   DIR/NAME/cert.pem    DIR/NAME/key.pem        DIR/NAME/permissions.p7s
#pragma once

#include <stdexcept>
#include <string>

namespace pmesh {

// A set that cannot be used: the message names the file and what is wrong with it.
class SecuritySetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Absolute paths of the six files one participant needs.
struct SecurityFiles {
  std::string identity_ca;
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

// Where Cyclone's three security plugins are (libdds_security_{auth,ac,crypto}.so).
struct SecurityPlugins {
  std::string authentication;
  std::string access_control;
  std::string cryptographic;

  // The plugins in `dir`; throws SecuritySetError naming the first one missing.
  static SecurityPlugins in_directory(const std::string& dir);
};

class SecuritySet {
 public:
  // The files of `identity` in the set at `dir`; throws SecuritySetError naming the first file
  // that is missing, unreadable or not what it should be (a PEM certificate, a PEM private key
  // readable by its owner only, an S/MIME signed document).
  SecuritySet(const std::string& dir, const std::string& identity);

  const std::string& identity() const { return identity_; }
  const SecurityFiles& files() const { return files_; }

  // Cyclone's <Security> element for these files and plugins.
  std::string security_element(const SecurityPlugins& plugins) const;

  // `config_xml` (a Cyclone configuration) with `security_element` placed in its first <Domain>
  // element, or in a new <Domain id="any"> when it has none. Throws SecuritySetError when the
  // configuration has no <CycloneDDS> element or already has a <Security> section.
  static std::string with_security(const std::string& config_xml,
                                   const std::string& security_element);

 private:
  std::string identity_;
  SecurityFiles files_;
};

}  // namespace pmesh
