#include "config/temporary_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace stance::config {

namespace fs = std::filesystem;

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

fs::path write_temporary_beside(const fs::path& out, const std::string& text) {
  std::string name = out.string() + ".tmp.XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    throw std::runtime_error("cannot create a temporary file beside " + out.string() + ": " +
                             errno_text());
  }
  const fs::path tmp(name);
  auto fail = [&](const std::string& why) {
    ::close(fd);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + tmp.string() + ": " + why);
  };
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(errno_text());
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) fail(errno_text());
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + tmp.string() + ": " + why);
  }
  return tmp;
}

}  // namespace stance::config
