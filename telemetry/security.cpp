#include "telemetry/security.hpp"

namespace stance::telemetry {

namespace fs = std::filesystem;

SecurityFiles security_files(const fs::path& directory) {
  const fs::path d = fs::absolute(directory);
  return SecurityFiles{d / "identity_ca.pem", d / "cert.pem",       d / "key.pem",
                       d / "permissions_ca.pem", d / "governance.p7s", d / "permissions.p7s"};
}

std::vector<std::string> security_problems(const fs::path& directory) {
  std::vector<std::string> problems;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    problems.push_back(directory.string() + ": not a directory");
    return problems;
  }
  const SecurityFiles f = security_files(directory);
  for (const fs::path* p : {&f.identity_ca, &f.identity_certificate, &f.private_key,
                            &f.permissions_ca, &f.governance, &f.permissions}) {
    if (!fs::is_regular_file(*p, ec)) problems.push_back(p->string() + ": missing");
  }
  return problems;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& f) {
  const auto uri = [](const fs::path& p) { return "file://" + p.string(); };
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.identity_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace stance::telemetry
