#pragma once
// The files DDS Security needs, as one identity directory holds them. scripts/security/
// make-lab-pki writes such a directory per identity (controller, commander, monitor):
//   identity_ca.pem     the lab CA that signed every identity certificate (PKI-DH)
//   cert.pem, key.pem   this participant's identity certificate and private key
//   permissions_ca.pem  the CA that signed governance and permissions (Access-Permissions)
//   governance.p7s      signed domain governance: who may join, what is encrypted
//   permissions.p7s     signed permissions of this identity: what it may publish/subscribe
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "telemetry/telemetry_config.hpp"

namespace stance::telemetry {

struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;
};

// The file paths inside `directory` (made absolute), whether or not they exist.
SecurityFiles security_files(const std::filesystem::path& directory);

// Every problem with `directory` as an identity directory ("<path>: missing"), empty if none.
std::vector<std::string> security_problems(const std::filesystem::path& directory);

// The Fast DDS participant properties that turn on the builtin plugins with these files:
// dds.sec.auth.plugin = builtin.PKI-DH, dds.sec.access.plugin = builtin.Access-Permissions,
// dds.sec.crypto.plugin = builtin.AES-GCM-GMAC, with file:// URIs.
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& files);

}  // namespace stance::telemetry
