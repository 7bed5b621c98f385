#include "drivers/socketcan/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/sockios.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace stance::can {

namespace {

std::string errno_text(int e) {
  return std::string(std::strerror(e)) + " (errno " + std::to_string(e) + ")";
}

Nanos clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

}  // namespace

Nanos monotonic_now() { return clock_ns(CLOCK_MONOTONIC); }

std::string time_scale_problem(const std::string& interface, double time_scale) {
  if (!(time_scale > 0.0 && time_scale <= 1.0)) {
    return "time scale " + std::to_string(time_scale) + " is outside (0, 1]";
  }
  if (time_scale == 1.0) return "";
  // Virtual network devices (vcan, vxcan) live under /sys/devices/virtual/net; a CAN
  // controller on USB, PCI or SPI lives under its bus. Unreadable counts as not virtual.
  std::error_code ec;
  const std::filesystem::path entry = std::filesystem::path("/sys/class/net") / interface;
  const std::filesystem::path target = std::filesystem::canonical(entry, ec);
  if (ec || target.string().find("/devices/virtual/") == std::string::npos) {
    return "a time scale below 1 is only for an emulated test rig on a virtual CAN interface; " +
           interface + " is not one (" + entry.string() +
           (ec ? ": " + ec.message() : " -> " + target.string()) + ")";
  }
  return "";
}

std::unique_ptr<SocketCanBus> SocketCanBus::open(const std::string& interface,
                                                 const SocketCanOptions& options,
                                                 std::string& error) {
  const std::string where = "SocketCAN " + interface + ": ";
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    error = where + "interface name must be 1-" + std::to_string(IFNAMSIZ - 1) + " characters";
    return nullptr;
  }
  const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    const int e = errno;
    error = where + "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " + errno_text(e);
    if (e == EAFNOSUPPORT) {
      error += ": this kernel has no SocketCAN; load the can and can_raw modules (and vcan "
               "for a virtual bus: ip link add dev vcan0 type vcan), or run the CAN tests in "
               "the VM harness";
    }
    return nullptr;
  }
  const auto fail = [&](const std::string& step) {
    error = where + step + " failed: " + errno_text(errno);
    ::close(s);
    return nullptr;
  };

  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);
  if (::ioctl(s, SIOCGIFINDEX, &ifr) < 0) {
    const int e = errno;
    error = where + "no such CAN interface (SIOCGIFINDEX: " + errno_text(e) +
            "); create it, e.g. ip link add dev " + interface + " type vcan && ip link set up " +
            interface;
    ::close(s);
    return nullptr;
  }
  const int ifindex = ifr.ifr_ifindex;
  if (std::string p = time_scale_problem(interface, options.time_scale); !p.empty()) {
    error = where + p;
    ::close(s);
    return nullptr;
  }

  // FD only where the interface carries it (MTU 72); a classic interface stays classic.
  bool fd = false;
  if (options.fd && ::ioctl(s, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == CANFD_MTU) {
    const int on = 1;
    if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      return fail("setsockopt(CAN_RAW_FD_FRAMES)");
    }
    fd = true;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    return fail("setsockopt(CAN_RAW_ERR_FILTER)");
  }
  if (options.receive_own) {
    const int on = 1;
    if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof on) < 0) {
      return fail("setsockopt(CAN_RAW_RECV_OWN_MSGS)");
    }
  }
  const int on = 1;
  if (::setsockopt(s, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) {
    return fail("setsockopt(SO_TIMESTAMPNS)");
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return fail("bind");
  // SOCK_NONBLOCK already; make it explicit for kernels that ignore the type flag.
  const int flags = ::fcntl(s, F_GETFL, 0);
  if (flags < 0 || ::fcntl(s, F_SETFL, flags | O_NONBLOCK) < 0) return fail("fcntl(O_NONBLOCK)");
  return std::unique_ptr<SocketCanBus>(new SocketCanBus(s, interface, fd, options.clock_origin, options.time_scale));
}

SocketCanBus::SocketCanBus(int socket, std::string name, bool fd, Nanos origin, double time_scale)
    : socket_(socket), name_(std::move(name)), fd_(fd), origin_(origin), time_scale_(time_scale) {}

Nanos SocketCanBus::to_bus(Nanos wall_since_origin) const {
  if (time_scale_ == 1.0) return wall_since_origin;
  return static_cast<Nanos>(std::llround(static_cast<double>(wall_since_origin) * time_scale_));
}

SocketCanBus::~SocketCanBus() {
  if (socket_ >= 0) ::close(socket_);
}

Nanos SocketCanBus::now() const { return to_bus(monotonic_now() - origin_); }

bool SocketCanBus::wait_readable(Nanos timeout) {
  pollfd p{socket_, POLLIN, 0};
  if (timeout < 0) timeout = 0;
  // Bus time -> wall time.
  if (time_scale_ != 1.0) timeout = static_cast<Nanos>(std::llround(static_cast<double>(timeout) / time_scale_));
  const timespec ts{static_cast<time_t>(timeout / kNanosPerSecond),
                    static_cast<long>(timeout % kNanosPerSecond)};
  const int r = ::ppoll(&p, 1, &ts, nullptr);
  return r > 0 && (p.revents & POLLIN) != 0;
}

IoStatus SocketCanBus::set_filters(const std::vector<CanFilter>& filters) {
  std::vector<can_filter> k;
  k.reserve(filters.size());
  for (const CanFilter& f : filters) {
    can_filter cf{};
    cf.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0);
    // Compare the frame format too, and never let remote frames through.
    cf.can_mask = f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
    k.push_back(cf);
  }
  // An empty filter list means "everything": the kernel's default single 0/0 filter.
  if (k.empty()) k.push_back(can_filter{0, 0});
  if (::setsockopt(socket_, SOL_CAN_RAW, CAN_RAW_FILTER, k.data(),
                   static_cast<socklen_t>(k.size() * sizeof(can_filter))) < 0) {
    return IoStatus::failure(name_ + ": setsockopt(CAN_RAW_FILTER) failed: " + errno_text(errno));
  }
  return {};
}

IoStatus SocketCanBus::do_send(const CanFrame& f) {
  canfd_frame k{};
  canid_t id = f.id;
  if (f.error) {
    id = (f.id & CAN_ERR_MASK) | CAN_ERR_FLAG;
  } else {
    if (f.extended) id |= CAN_EFF_FLAG;
    if (f.remote) id |= CAN_RTR_FLAG;
  }
  k.can_id = id;
  k.len = f.len;
  if (f.fd) k.flags = static_cast<__u8>((f.brs ? CANFD_BRS : 0) | (f.esi ? CANFD_ESI : 0));
  std::memcpy(k.data, f.data.data(), f.len);
  const std::size_t size = f.fd ? CANFD_MTU : CAN_MTU;
  const ssize_t n = ::write(socket_, &k, size);
  if (n == static_cast<ssize_t>(size)) return {};
  if (n < 0) {
    const int e = errno;
    if (e == EAGAIN || e == ENOBUFS) {
      return IoStatus::failure(name_ + ": transmit queue full (" + errno_text(e) + ")");
    }
    if (e == ENETDOWN) return IoStatus::failure(name_ + ": interface is down (ENETDOWN)");
    return IoStatus::failure(name_ + ": write failed: " + errno_text(e));
  }
  return IoStatus::failure(name_ + ": short write of " + std::to_string(n) + " bytes");
}

std::optional<CanFrame> SocketCanBus::do_receive() {
  canfd_frame k{};
  iovec iov{&k, sizeof k};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(socket_, &msg, MSG_DONTWAIT);
  if (n < 0) return std::nullopt;  // EAGAIN: nothing pending
  if (n != CAN_MTU && n != CANFD_MTU) return std::nullopt;  // not a CAN frame: ignore

  const Nanos real_now = clock_ns(CLOCK_REALTIME);
  const Nanos mono_now = monotonic_now();
  Nanos stamp_real = real_now;
  bool stamped = false;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      stamp_real = static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
      stamped = true;
    }
  }
  if (!stamped) {
    timespec ts{};
    if (::ioctl(socket_, SIOCGSTAMPNS, &ts) == 0) {
      stamp_real = static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
    }
  }
  Nanos age = real_now - stamp_real;
  if (age < 0) age = 0;

  CanFrame f;
  f.timestamp = to_bus(mono_now - age - origin_);
  f.len = k.len;
  std::memcpy(f.data.data(), k.data, k.len > kFdMaxLen ? kFdMaxLen : k.len);
  if (k.can_id & CAN_ERR_FLAG) {
    f.error = true;
    f.id = k.can_id & CAN_ERR_MASK;
    return f;
  }
  f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
  f.remote = (k.can_id & CAN_RTR_FLAG) != 0;
  f.id = k.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  if (n == CANFD_MTU) {
    f.fd = true;
    f.brs = (k.flags & CANFD_BRS) != 0;
    f.esi = (k.flags & CANFD_ESI) != 0;
  }
  return f;
}

}  // namespace stance::can
