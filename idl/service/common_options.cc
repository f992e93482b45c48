#include "idl/service/common_options.h"

#include "idl/service/internal/version.h"
#include "idl/validation/cli_checks.h"

namespace pmesh {

ParticipantConfig CommonOptions::participant_config() const {
  ParticipantConfig config;
  config.domain_id = domain;
  config.robot = robot;
  config.cyclone_config_path = cdds_config;
  config.security_dir = security_dir;
  config.security_identity = security_identity;
  for (const auto& spec : qos)
    config.qos_overrides.push_back(parse_qos_override(spec));
  return config;
}

void add_common_options(CLI::App& app, CommonOptions& options, const std::string& program) {
  app.set_version_flag("--version", program + " (pioneer-mesh) " + project_version());
  app.add_option("--domain", options.domain,
                 "DDS domain id (0-230); every service of one mesh uses the same")
      ->check(validation::checked(validation::Range::closed(0, 230)))
      ->envname("PMESH_DOMAIN")
      ->capture_default_str();
  app.add_option("--robot", options.robot,
                 "Robot name: the key of every sample this program writes or reads")
      ->envname("PMESH_ROBOT")
      ->capture_default_str();
  app.add_option("--cdds-config", options.cdds_config,
                 "Cyclone DDS XML config file (default: PMESH_CDDS_CONFIG, else the built-in "
                 "loopback profile)")
      ->check(CLI::ExistingFile);
  if (options.security_identity.empty()) options.security_identity = program;
  app.add_option("--security", options.security_dir,
                 "DDS Security: the set made by deploy/security/make-security-set (its CA "
                 "certificates, governance and one directory per identity). Without it the "
                 "program joins the mesh unsecured.")
      ->envname("PMESH_SECURITY_DIR")
      ->check(CLI::ExistingDirectory);
  app.add_option("--security-identity", options.security_identity,
                 "DDS Security: the identity to use from the set (a directory in it)")
      ->envname("PMESH_SECURITY_IDENTITY")
      ->capture_default_str();
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.add_option(
         "--qos", options.qos,
         "QoS override [TOPIC:]key=value[,key=value]; keys: reliability (reliable|best-effort), "
         "depth (N, 0 = keep all), durability (volatile|transient-local), deadline (s|none), "
         "lifespan (s|none), strength (0-1000000, writers of exclusive topics). Repeatable; later "
         "ones win.")
      ->each([](const std::string& spec) {
        // CLI11 turns only its own ValidationError into a usage error; anything else escaping
        // the parser would abort the program.
        try {
          parse_qos_override(spec);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(e.what());
        }
      });
}

const char* project_version() {
  return internal::kProjectVersion;
}

}  // namespace pmesh
