#pragma once
// The first half of writing a file so that nothing half-written is ever seen: the text goes
// to a new unique file beside the target (same directory, so the rename that publishes it is
// atomic), flushed to disk and readable by everyone (0644). The caller checks it and renames
// it over the target, or removes it.
#include <filesystem>
#include <string>

namespace stance::config {

// Returns the temporary file's path. Throws std::runtime_error naming the file and the
// system's reason; nothing is left behind then.
std::filesystem::path write_temporary_beside(const std::filesystem::path& out, const std::string& text);

}  // namespace stance::config
