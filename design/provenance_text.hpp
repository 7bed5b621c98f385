#pragma once
// The values of a [provenance] table as TOML text (config::Provenance holds key, TOML value
// text): what every stance-design subcommand writes beside the profile it produces.
#include <string>
#include <vector>

namespace stance::design {

std::string toml_string(const std::string& s);        // a basic TOML string, escaped
std::string toml_number(double v);                    // shortest round-trip form
std::string toml_string_array(const std::vector<std::string>& items);
std::string utc_now_iso8601();                        // e.g. 2026-12-21T15:40:00Z

}  // namespace stance::design
