#pragma once
// Which person and which electrodes a profile describes: the subject's name and, per muscle,
// its name, channel and electrode type. Not the fitted or tuned keys (gains, strength scales,
// the upper-extremity model), so a fitted profile still matches the recordings of its subject.
// Lower-case hex of SHA-256 over a canonical text of those fields.
#include <string>

#include "config/profile.hpp"

namespace stance::config {

std::string identity_hash(const Profile& profile);

}  // namespace stance::config
