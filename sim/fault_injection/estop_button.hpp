#pragma once
// The simulated e-stop button (drivers/estop_input.hpp): in simulation the button is a
// scenario event (issue 4), so it reads pressed exactly while an `estop_input` `press` fault is
// active. Its link never drops: it always reports, stamped with world time.
#include "drivers/estop_input.hpp"
#include "sim/fault_injection/fault_injector.hpp"
#include "sim/world.hpp"

namespace stance::sim::faults {

class SimEstopButton final : public drivers::EstopInput {
 public:
  // Both must outlive the button.
  SimEstopButton(const FaultInjector& injector, const Subject& world)
      : injector_(injector), world_(world) {}
  std::string_view device_name() const override { return "sim_estop_button"; }

 protected:
  drivers::IoResult do_read(drivers::EstopState& state) override;

 private:
  const FaultInjector& injector_;
  const Subject& world_;
};

}  // namespace stance::sim::faults
