#pragma once
// A 64-bit digest (FNV-1a's step on 64-bit words) of everything in a loaded profile that
// shapes stimulation or the checks (subject, control settings, gains, pulls, base of
// support, postures, muscles, plate placement, site limits). The loop passes the digest of the profile in use each tick; a
// value different from the one at start raises profile_changed: the profile must not change
// under a standing subject (a reload, or memory that was overwritten).
#include <cstdint>

#include "config/profile.hpp"

namespace stance::safety {

std::uint64_t profile_hash(const config::Profile& profile);

}  // namespace stance::safety
