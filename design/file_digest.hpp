#pragma once
// SHA-256 of a file's bytes (OpenSSL EVP), lower-case hex: the [provenance] of a tuned or
// fitted profile names the exact problem file or recording it came from.
#include <filesystem>
#include <string>

namespace stance::design {

// Throws std::runtime_error naming the file if it cannot be read.
std::string sha256_of_file(const std::filesystem::path& file);

}  // namespace stance::design
