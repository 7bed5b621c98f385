#pragma once
// SHA-256 (FIPS 180-4) as lower-case hex: the fingerprint of a recording's bytes and of a
// profile's identity (config/identity_hash.hpp), so a fitted profile can say which recording
// and which subject it came from. OpenSSL's EVP interface does the hashing.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace stance {

// For data that arrives in pieces (a file read in blocks).
class Sha256 {
 public:
  Sha256();  // throws std::runtime_error if OpenSSL cannot provide SHA-256
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  // The digest of everything given so far, 64 lower-case hex digits. Once only: update()
  // and hex() after it throw std::logic_error.
  std::string hex();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  bool finished_ = false;
};

std::string sha256_hex(std::string_view bytes);

}  // namespace stance
