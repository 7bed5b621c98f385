#pragma once
// A running session as the protocol runner and the executables see it: one control tick at a
// time. The simulated composition implements it today; a hardware composition (CAN drivers,
// paced monotonic clock) implements the same, so the protocol runs unchanged on either.
#include <optional>

#include "app/control_loop.hpp"
#include "app/tick_record.hpp"

namespace stance::app {

class Session {
 public:
  virtual ~Session() = default;
  // Runs the next tick with at most one operator command.
  virtual const TickRecord& step(const std::optional<states::Command>& command) = 0;
  // Time of the next tick.
  virtual Nanos next_time() const = 0;
  virtual const ControlLoop& loop() const = 0;
  // Whether the subject fell: a simulation knows; hardware reports no such thing (the
  // harness and the staff catch a fall), so the default is "not known to have fallen".
  virtual bool subject_fell() const { return false; }
  // Whether the drivers talk to devices (CAN: hardware or stance-devsim) rather than to an
  // in-process simulated subject. Simulated-driver fault injection must be refused then: the
  // faults of a real bus are injected at the devices (stance-devsim --fault), not here.
  virtual bool real_drivers() const { return false; }
};

}  // namespace stance::app
