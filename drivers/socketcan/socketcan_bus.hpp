#pragma once
// A raw SocketCAN socket (AF_CAN, SOCK_RAW, CAN_RAW) bound to one interface: non-blocking
// (O_NONBLOCK), CAN FD when the interface's MTU allows it (CAN_RAW_FD_FRAMES), error frames
// on (CAN_RAW_ERR_FILTER), kernel receive timestamps (SO_TIMESTAMPNS, SIOCGSTAMPNS when no
// control message came), kernel receive filters (CAN_RAW_FILTER).
//
// Timestamps and now() are CLOCK_MONOTONIC minus `clock_origin`, so a paced session whose
// time starts at its own origin sees frames on its own time line. The kernel stamps in
// CLOCK_REALTIME; the age of each frame is measured against CLOCK_REALTIME at receive and
// taken from CLOCK_MONOTONIC, so a wall-clock step cannot move a timestamp by more than it
// moves during one receive call.
//
// On a kernel without CAN (socket() fails with EAFNOSUPPORT, errno 97) open() fails with a
// message saying so; nothing here is silently faked.
#include <memory>
#include <string>

#include "drivers/socketcan/can_bus.hpp"

namespace stance::can {

struct SocketCanOptions {
  bool fd = true;            // ask for CAN FD (granted only on an FD-capable interface)
  bool receive_own = false;  // CAN_RAW_RECV_OWN_MSGS
  Nanos clock_origin = 0;    // CLOCK_MONOTONIC value that is time 0 on this bus
  // Bus seconds per wall second, in (0, 1]. Below 1 the bus clock (now(), timestamps, waits)
  // runs slower than the wall: for an emulated test rig (a QEMU guest without KVM runs the
  // whole stack 20-50x slower) whose controller and simulated devices all run at the same
  // scale, so every protocol time (SYNC period, heartbeats, keep-alive, safety timeouts)
  // keeps its configured value on the bus's time line. Refused unless the interface is a
  // virtual one (vcan, vxcan): hardware runs at 1.
  double time_scale = 1.0;
};

// Why `time_scale` cannot be used (empty if it can): out of (0, 1], or not 1 on an interface
// that is not virtual (its /sys/class/net entry is not under /sys/devices/virtual).
std::string time_scale_problem(const std::string& interface, double time_scale);

// CLOCK_MONOTONIC in nanoseconds (the time base of SocketCanOptions::clock_origin).
Nanos monotonic_now();

class SocketCanBus final : public CanBus {
 public:
  // Null, with `error` naming the step that failed and why, if the socket cannot be opened
  // and bound to `interface` (e.g. "vcan0").
  static std::unique_ptr<SocketCanBus> open(const std::string& interface,
                                            const SocketCanOptions& options, std::string& error);
  ~SocketCanBus() override;

  bool wait_readable(Nanos timeout) override;
  IoStatus set_filters(const std::vector<CanFilter>& filters) override;
  Nanos now() const override;
  std::string_view name() const override { return name_; }
  bool fd_capable() const override { return fd_; }
  int native_handle() const { return socket_; }

 protected:
  IoStatus do_send(const CanFrame& f) override;
  std::optional<CanFrame> do_receive() override;

 private:
  SocketCanBus(int socket, std::string name, bool fd, Nanos origin, double time_scale);
  // Wall nanoseconds since the origin -> bus nanoseconds.
  Nanos to_bus(Nanos wall_since_origin) const;

  int socket_ = -1;
  std::string name_;
  bool fd_ = false;
  Nanos origin_ = 0;
  double time_scale_ = 1.0;
  std::string last_receive_error_;
};

}  // namespace stance::can
