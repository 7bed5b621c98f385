// Runs only inside the QEMU guest built by scripts/vm/build-guest, where the Debian kernel's
// can, can-raw, can-dev and vcan modules are loaded and the guest's /init has created
//   vcan0: CAN FD capable (mtu 72)    vcan1: classic CAN only (mtu 16).
// The host kernel has no AF_CAN (socket() fails with EAFNOSUPPORT), so this is not a host
// test. It checks the raw SocketCAN behaviour that drivers/socketcan relies on: frames go
// out and come back, receive filters drop other ids, error frames reach only sockets that
// asked for them (and a plain raw socket can inject them on vcan, which has no controller
// to produce bus-off or error-passive itself), FD frames, non-blocking reads, timestamps.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr const char* kFdInterface = "vcan0";
constexpr const char* kClassicInterface = "vcan1";
// vcan loops frames back synchronously in the sender's write(); 500 ms is only there so a
// broken stack fails the test instead of hanging it.
constexpr int kReceiveWaitMs = 500;
// "Nothing arrives" is checked by waiting this long for a frame that must not come.
constexpr int kSilenceWaitMs = 100;

std::int64_t realtime_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return std::int64_t{now.tv_sec} * 1'000'000'000 + now.tv_nsec;
}

// One raw CAN socket bound to one interface; closes itself.
class RawSocket {
 public:
  explicit RawSocket(const char* interface_name, int extra_type_flags = 0) {
    fd_ = ::socket(PF_CAN, SOCK_RAW | extra_type_flags, CAN_RAW);
    if (fd_ < 0) throw std::runtime_error(std::string("socket(PF_CAN): ") + std::strerror(errno));
    const unsigned index = if_nametoindex(interface_name);
    if (index == 0) {
      throw std::runtime_error(std::string("no interface ") + interface_name +
                               " (the guest /init creates vcan0 and vcan1)");
    }
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = static_cast<int>(index);
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
      throw std::runtime_error(std::string("bind(") + interface_name + "): " + std::strerror(errno));
    }
    const int on = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)) != 0) {
      throw std::runtime_error(std::string("SO_TIMESTAMPNS: ") + std::strerror(errno));
    }
  }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;
  ~RawSocket() { ::close(fd_); }

  int fd() const { return fd_; }

  template <typename T>
  void set_option(int option, const T& value) {
    if (::setsockopt(fd_, SOL_CAN_RAW, option, &value, sizeof(value)) != 0) {
      throw std::runtime_error("setsockopt(SOL_CAN_RAW, " + std::to_string(option) +
                               "): " + std::strerror(errno));
    }
  }
  void set_filters(const std::vector<can_filter>& filters) {
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                     static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
      throw std::runtime_error(std::string("CAN_RAW_FILTER: ") + std::strerror(errno));
    }
  }

  // Returns the bytes written, or -errno.
  template <typename Frame>
  long send(const Frame& frame) {
    const ssize_t written = ::write(fd_, &frame, sizeof(frame));
    return written < 0 ? -errno : static_cast<long>(written);
  }

  struct Received {
    canfd_frame frame{};
    std::size_t bytes = 0;           // CAN_MTU for classic frames, CANFD_MTU for FD frames
    std::int64_t timestamp_ns = -1;  // from SO_TIMESTAMPNS; -1 if the kernel gave none
    int msg_flags = 0;               // MSG_DONTROUTE / MSG_CONFIRM mark looped-back frames
  };

  std::optional<Received> receive(int wait_ms) {
    pollfd waiting{fd_, POLLIN, 0};
    if (::poll(&waiting, 1, wait_ms) <= 0) return std::nullopt;
    Received got;
    iovec io{&got.frame, sizeof(got.frame)};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr message{};
    message.msg_iov = &io;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof(control);
    const ssize_t n = ::recvmsg(fd_, &message, 0);
    if (n < 0) throw std::runtime_error(std::string("recvmsg: ") + std::strerror(errno));
    got.bytes = static_cast<std::size_t>(n);
    got.msg_flags = message.msg_flags;
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec stamp{};
        std::memcpy(&stamp, CMSG_DATA(c), sizeof(stamp));
        got.timestamp_ns = std::int64_t{stamp.tv_sec} * 1'000'000'000 + stamp.tv_nsec;
      }
    }
    return got;
  }

 private:
  int fd_ = -1;
};

can_frame classic(canid_t id, std::vector<std::uint8_t> data) {
  can_frame frame{};
  frame.can_id = id;
  frame.len = static_cast<std::uint8_t>(data.size());
  std::memcpy(frame.data, data.data(), data.size());
  return frame;
}

TEST(VcanSmoke, ClassicFrameReachesAnotherSocketWithTimestamp) {
  RawSocket sender(kFdInterface);
  RawSocket receiver(kFdInterface);
  const std::int64_t before = realtime_ns();
  ASSERT_EQ(sender.send(classic(0x123, {0xDE, 0xAD, 0xBE, 0xEF})), long{CAN_MTU});
  const auto got = receiver.receive(kReceiveWaitMs);
  const std::int64_t after = realtime_ns();
  ASSERT_TRUE(got.has_value()) << "frame sent on vcan0 never arrived";
  EXPECT_EQ(got->bytes, std::size_t{CAN_MTU});
  EXPECT_EQ(got->frame.can_id, 0x123u);
  ASSERT_EQ(got->frame.len, 4);
  EXPECT_EQ(std::vector<std::uint8_t>(got->frame.data, got->frame.data + 4),
            (std::vector<std::uint8_t>{0xDE, 0xAD, 0xBE, 0xEF}));
  ASSERT_GE(got->timestamp_ns, 0) << "no SCM_TIMESTAMPNS control message";
  EXPECT_GE(got->timestamp_ns, before);
  EXPECT_LE(got->timestamp_ns, after);
  // The sender does not hear its own frame unless it asks (CAN_RAW_RECV_OWN_MSGS).
  EXPECT_FALSE(sender.receive(kSilenceWaitMs).has_value());
}

TEST(VcanSmoke, ExtendedIdsKeepTheirFlag) {
  RawSocket sender(kFdInterface);
  RawSocket receiver(kFdInterface);
  ASSERT_EQ(sender.send(classic(0x12345678u | CAN_EFF_FLAG, {0x11})), long{CAN_MTU});
  const auto got = receiver.receive(kReceiveWaitMs);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->frame.can_id, 0x12345678u | CAN_EFF_FLAG);
}

TEST(VcanSmoke, OwnMessagesComeBackOnlyWhenAskedAndAreMarked) {
  RawSocket sender(kFdInterface);
  sender.set_option(CAN_RAW_RECV_OWN_MSGS, 1);
  ASSERT_EQ(sender.send(classic(0x321, {0x01})), long{CAN_MTU});
  const auto own = sender.receive(kReceiveWaitMs);
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->frame.can_id, 0x321u);
  EXPECT_NE(own->msg_flags & MSG_CONFIRM, 0) << "own frame not marked MSG_CONFIRM";
}

TEST(VcanSmoke, ReceiveFilterDropsOtherIds) {
  RawSocket sender(kFdInterface);
  RawSocket receiver(kFdInterface);
  // CANopen style: the heartbeat of node 5 (0x705) and SDO responses of node 5 (0x585).
  receiver.set_filters({{0x705, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG},
                        {0x585, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG}});
  ASSERT_EQ(sender.send(classic(0x706, {0x05})), long{CAN_MTU});
  ASSERT_EQ(sender.send(classic(0x705u | CAN_EFF_FLAG, {0x05})), long{CAN_MTU});
  ASSERT_EQ(sender.send(classic(0x705, {0x05})), long{CAN_MTU});
  ASSERT_EQ(sender.send(classic(0x585, {0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0})), long{CAN_MTU});
  const auto first = receiver.receive(kReceiveWaitMs);
  const auto second = receiver.receive(kReceiveWaitMs);
  ASSERT_TRUE(first.has_value() && second.has_value());
  EXPECT_EQ(first->frame.can_id, 0x705u);
  EXPECT_EQ(second->frame.can_id, 0x585u);
  EXPECT_FALSE(receiver.receive(kSilenceWaitMs).has_value()) << "a filtered-out id arrived";
}

// vcan has no CAN controller, so bus-off and error-passive are injected: a raw socket writes
// a frame whose id carries CAN_ERR_FLAG. The kernel passes it on like any frame, and delivers
// it only to sockets whose CAN_RAW_ERR_FILTER mask has one of the frame's error class bits.
TEST(VcanSmoke, InjectedBusOffReachesOnlySocketsWithErrorFilter) {
  RawSocket injector(kFdInterface);
  RawSocket with_errors(kFdInterface);
  RawSocket without_errors(kFdInterface);
  with_errors.set_option(CAN_RAW_ERR_FILTER, can_err_mask_t{CAN_ERR_BUSOFF | CAN_ERR_CRTL});
  ASSERT_EQ(injector.send(classic(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0})),
            long{CAN_MTU})
      << "a raw socket could not write an error frame on vcan";
  const auto got = with_errors.receive(kReceiveWaitMs);
  ASSERT_TRUE(got.has_value()) << "injected bus-off did not reach the error-filtered socket";
  EXPECT_EQ(got->frame.can_id, CAN_ERR_FLAG | CAN_ERR_BUSOFF);
  EXPECT_FALSE(without_errors.receive(kSilenceWaitMs).has_value())
      << "error frame reached a socket without CAN_RAW_ERR_FILTER";
}

TEST(VcanSmoke, InjectedErrorPassiveCarriesControllerDetail) {
  RawSocket injector(kFdInterface);
  RawSocket controller_errors_only(kFdInterface);
  controller_errors_only.set_option(CAN_RAW_ERR_FILTER, can_err_mask_t{CAN_ERR_CRTL});
  // Not subscribed: a bus-off frame must not get through a CRTL-only mask.
  ASSERT_EQ(injector.send(classic(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0})),
            long{CAN_MTU});
  ASSERT_EQ(injector.send(classic(CAN_ERR_FLAG | CAN_ERR_CRTL,
                                  {0, CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0,
                                   0, 0, 0})),
            long{CAN_MTU});
  const auto got = controller_errors_only.receive(kReceiveWaitMs);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->frame.can_id, CAN_ERR_FLAG | CAN_ERR_CRTL);
  EXPECT_EQ(got->frame.data[1], CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE);
  EXPECT_FALSE(controller_errors_only.receive(kSilenceWaitMs).has_value());
}

TEST(VcanSmoke, FdFramesNeedFdSocketsAndAnFdInterface) {
  RawSocket sender(kFdInterface);
  RawSocket fd_receiver(kFdInterface);
  RawSocket classic_receiver(kFdInterface);
  sender.set_option(CAN_RAW_FD_FRAMES, 1);
  fd_receiver.set_option(CAN_RAW_FD_FRAMES, 1);
  canfd_frame frame{};
  frame.can_id = 0x18A;
  frame.len = CANFD_MAX_DLEN;
  frame.flags = CANFD_BRS;
  for (int i = 0; i < CANFD_MAX_DLEN; ++i) frame.data[i] = static_cast<std::uint8_t>(i * 3);
  ASSERT_EQ(sender.send(frame), long{CANFD_MTU});
  const auto got = fd_receiver.receive(kReceiveWaitMs);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->bytes, std::size_t{CANFD_MTU});
  EXPECT_EQ(got->frame.len, CANFD_MAX_DLEN);
  EXPECT_NE(got->frame.flags & CANFD_BRS, 0);
  EXPECT_EQ(std::memcmp(got->frame.data, frame.data, CANFD_MAX_DLEN), 0);
  EXPECT_FALSE(classic_receiver.receive(kSilenceWaitMs).has_value())
      << "an FD frame reached a socket without CAN_RAW_FD_FRAMES";

  // vcan1 has the classic MTU: the kernel refuses FD frames on it.
  RawSocket classic_only(kClassicInterface);
  classic_only.set_option(CAN_RAW_FD_FRAMES, 1);
  EXPECT_EQ(classic_only.send(frame), long{-EINVAL});
}

TEST(VcanSmoke, NonBlockingReadOnAQuietBusSaysTryAgain) {
  RawSocket quiet(kClassicInterface, SOCK_NONBLOCK);
  can_frame frame{};
  EXPECT_EQ(::read(quiet.fd(), &frame, sizeof(frame)), -1);
  EXPECT_EQ(errno, EAGAIN);
}

}  // namespace
