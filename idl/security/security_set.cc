#include "idl/security/security_set.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pmesh {
namespace {

namespace fs = std::filesystem;

enum class FileKind { kCertificate, kPrivateKey, kSignedDocument };

std::string read_head(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw SecuritySetError(what + " " + path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw SecuritySetError(what + " " + path + ": not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SecuritySetError(what + " " + path + ": cannot be read (permissions?)");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) throw SecuritySetError(what + " " + path + ": empty file");
  return head;
}

void check_file(const std::string& path, FileKind kind, const std::string& what) {
  const std::string head = read_head(path, what);
  switch (kind) {
    case FileKind::kCertificate:
      if (head.find("-----BEGIN CERTIFICATE-----") == std::string::npos)
        throw SecuritySetError(what + " " + path + ": not a PEM certificate");
      break;
    case FileKind::kPrivateKey: {
      if (head.find("-----BEGIN") == std::string::npos ||
          head.find("PRIVATE KEY-----") == std::string::npos)
        throw SecuritySetError(what + " " + path + ": not a PEM private key");
      struct stat st {};
      if (::stat(path.c_str(), &st) == 0 && (st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
        // As ssh does: a key others can read is no longer a secret of this identity.
        throw SecuritySetError(what + " " + path +
                               ": readable by group or others; chmod 600 it (and think about "
                               "issuing a new one: make-security-set --identity NAME)");
      }
      break;
    }
    case FileKind::kSignedDocument:
      if (head.find("MIME-Version") == std::string::npos ||
          head.find("pkcs7-signature") == std::string::npos)
        throw SecuritySetError(what + " " + path +
                               ": not an S/MIME signed document (sign it with the permissions CA: "
                               "make-security-set does)");
      break;
  }
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string file_uri(const std::string& path) {
  return "file:" + xml_escaped(path);
}

std::string library(const std::string& path, const std::string& init, const std::string& fini) {
  return "<Library path=\"" + xml_escaped(path) + "\" initFunction=\"" + init +
         "\" finalizeFunction=\"" + fini + "\"/>";
}

bool valid_identity_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

SecurityPlugins SecurityPlugins::in_directory(const std::string& dir) {
  SecurityPlugins plugins{dir + "/libdds_security_auth.so", dir + "/libdds_security_ac.so",
                          dir + "/libdds_security_crypto.so"};
  for (const auto* path :
       {&plugins.authentication, &plugins.access_control, &plugins.cryptographic}) {
    std::error_code ec;
    if (!fs::exists(*path, ec))
      throw SecuritySetError("Cyclone DDS security plugin " + *path + ": no such file");
  }
  return plugins;
}

SecuritySet::SecuritySet(const std::string& dir, const std::string& identity)
    : identity_(identity) {
  if (!valid_identity_name(identity)) {
    throw SecuritySetError("DDS Security identity '" + identity +
                           "': not a name (letters, digits, '-', '_', '.')");
  }
  std::error_code ec;
  const fs::path root = fs::absolute(dir, ec);
  if (ec || !fs::is_directory(root, ec))
    throw SecuritySetError("DDS Security set " + dir + ": no such directory");
  const fs::path mine = root / identity;
  if (!fs::is_directory(mine, ec)) {
    throw SecuritySetError("DDS Security set " + root.string() + ": no identity '" + identity +
                           "' (no directory " + mine.string() +
                           "; make it with make-security-set, or choose one with "
                           "--security-identity)");
  }
  files_.identity_ca = (root / "identity_ca.pem").string();
  files_.permissions_ca = (root / "permissions_ca.pem").string();
  files_.governance = (root / "governance.p7s").string();
  files_.identity_certificate = (mine / "cert.pem").string();
  files_.private_key = (mine / "key.pem").string();
  files_.permissions = (mine / "permissions.p7s").string();
  check_file(files_.identity_ca, FileKind::kCertificate, "identity CA certificate");
  check_file(files_.permissions_ca, FileKind::kCertificate, "permissions CA certificate");
  check_file(files_.governance, FileKind::kSignedDocument, "governance document");
  check_file(files_.identity_certificate, FileKind::kCertificate,
             "identity certificate of '" + identity + "'");
  check_file(files_.private_key, FileKind::kPrivateKey, "private key of '" + identity + "'");
  check_file(files_.permissions, FileKind::kSignedDocument,
             "permissions document of '" + identity + "'");
}

std::string SecuritySet::security_element(const SecurityPlugins& plugins) const {
  std::ostringstream x;
  x << "<Security>\n"
    << "  <Authentication>\n"
    << "    " << library(plugins.authentication, "init_authentication", "finalize_authentication")
    << "\n"
    << "    <IdentityCA>" << file_uri(files_.identity_ca) << "</IdentityCA>\n"
    << "    <IdentityCertificate>" << file_uri(files_.identity_certificate)
    << "</IdentityCertificate>\n"
    << "    <PrivateKey>" << file_uri(files_.private_key) << "</PrivateKey>\n"
    << "  </Authentication>\n"
    << "  <AccessControl>\n"
    << "    " << library(plugins.access_control, "init_access_control", "finalize_access_control")
    << "\n"
    << "    <PermissionsCA>" << file_uri(files_.permissions_ca) << "</PermissionsCA>\n"
    << "    <Governance>" << file_uri(files_.governance) << "</Governance>\n"
    << "    <Permissions>" << file_uri(files_.permissions) << "</Permissions>\n"
    << "  </AccessControl>\n"
    << "  <Cryptographic>\n"
    << "    " << library(plugins.cryptographic, "init_crypto", "finalize_crypto") << "\n"
    << "  </Cryptographic>\n"
    << "</Security>\n";
  return x.str();
}

std::string SecuritySet::with_security(const std::string& config_xml,
                                       const std::string& security_element) {
  const auto root = config_xml.find("<CycloneDDS");
  if (root == std::string::npos)
    throw SecuritySetError("Cyclone DDS config: no <CycloneDDS> element to add Security to");
  if (config_xml.find("<Security>") != std::string::npos ||
      config_xml.find("<Security ") != std::string::npos) {
    throw SecuritySetError(
        "Cyclone DDS config already has a <Security> section; give the security set either "
        "there or with --security, not both");
  }
  std::string out = config_xml;
  // The first <Domain ...> start tag ("<Domain" followed by a space or '>', so not <DomainX>).
  for (auto at = out.find("<Domain", root); at != std::string::npos;
       at = out.find("<Domain", at + 1)) {
    const char next = at + 7 < out.size() ? out[at + 7] : '\0';
    if (next != ' ' && next != '>' && next != '\n' && next != '\t') continue;
    const auto end = out.find('>', at);
    if (end == std::string::npos) break;
    if (out[end - 1] == '/') {  // <Domain id="any"/>: open it up
      out.replace(end - 1, 2, ">\n" + security_element + "</Domain>");
      return out;
    }
    out.insert(end + 1, "\n" + security_element);
    return out;
  }
  const auto close = out.rfind("</CycloneDDS>");
  if (close == std::string::npos)
    throw SecuritySetError("Cyclone DDS config: no </CycloneDDS> end tag to add Security before");
  out.insert(close, "<Domain id=\"any\">\n" + security_element + "</Domain>\n");
  return out;
}

}  // namespace pmesh
