// The in-process transport of the scenario tests: lock-step, virtual time, no sleeping.
#include "can_bench.hpp"
#include "sim/can_devices/in_process_rig.hpp"

namespace stance::can::testing {
namespace {

class InProcessBench final : public Bench {
 public:
  InProcessBench(const config::Profile& profile, const NetworkLayout& layout, std::uint64_t seed)
      : rig_(profile, options(seed), layout), foreign_(rig_.network().open("foreign")) {}

  CanBus& controller_bus() override { return rig_.controller_bus(); }
  void with_devices(const std::function<void(sim::can_devices::DeviceSimulators&)>& f) override {
    f(rig_.devices());
  }
  void advance_to(Nanos t) override {
    // In steps of 1 ms so periodic device work (heartbeats, ramps) happens on time.
    while (rig_.clock().now() < t) rig_.run_until(std::min(t, rig_.clock().now() + from_ms(1)));
  }
  void settle() override { rig_.settle(); }
  void inject_error_frame(const CanFrame& f) override { rig_.network().inject_error_frame(f); }
  void send_foreign(const CanFrame& f) override { foreign_->send(f); }
  Nanos now() override { return rig_.clock().now(); }
  bool real_time() const override { return false; }

 private:
  static sim::SimOptions options(std::uint64_t seed) {
    sim::SimOptions o;
    o.seed = seed;
    return o;
  }
  sim::can_devices::InProcessRig rig_;
  std::unique_ptr<InProcessBus> foreign_;
};

}  // namespace

std::unique_ptr<Bench> make_bench(const config::Profile& profile, const NetworkLayout& layout,
                                  std::uint64_t seed, std::string& why_not) {
  why_not.clear();
  return std::make_unique<InProcessBench>(profile, layout, seed);
}

}  // namespace stance::can::testing
