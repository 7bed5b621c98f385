#pragma once
// Which person and which electrodes a profile describes: the subject's name and, per muscle,
// its name, channel and electrode type. Not the fitted or tuned keys (gains, strength scales,
// the upper-extremity model), so a fitted profile still matches the recordings of its subject.
// Lower-case hex of SHA-256 over a canonical text of those fields.
#include <string>

#include "config/profile.hpp"

namespace stance::config {

std::string identity_hash(const Profile& profile);

// The canonical text identity_hash() hashes, one field per line, '\n'-terminated:
//   stance-identity 1
//   subject <subject name>
//   muscle <name> <channel> <electrode>      (one line per muscle, in profile order)
// <electrode> is to_string(Electrode). In names a backslash is written "\\" and a
// line break "\n", so no name can forge another line. The leading "1" is this text's format.
std::string identity_text(const Profile& profile);

}  // namespace stance::config
