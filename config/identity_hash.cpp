#include "config/identity_hash.hpp"

#include <fmt/format.h>

#include "core/sha256.hpp"

namespace stance::config {

namespace {
// Names come from TOML strings, which may hold any character: escaped so the text stays one
// field per line whatever the name.
std::string escaped(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out.push_back(c);
    }
  }
  return out;
}
}  // namespace

std::string identity_text(const Profile& profile) {
  std::string text = "stance-identity 1\n";
  text += "subject " + escaped(profile.subject.name) + "\n";
  for (const Muscle& m : profile.muscles) {
    // Muscle names are validated (<side>_<abbrev>[_<n>]) but escaped all the same: the hash
    // must not depend on what the loader happens to check today.
    text += fmt::format("muscle {} {} {}\n", escaped(m.name), m.channel, to_string(m.electrode));
  }
  return text;
}

std::string identity_hash(const Profile& profile) { return sha256_hex(identity_text(profile)); }

}  // namespace stance::config
