// The SocketCAN transport of the scenario tests (run in the VM on vcan0): the controller and
// the devices each have their own raw socket on the interface named by STANCE_CAN_IF (default
// vcan0), both on one monotonic time line; the devices run in their own thread, as they would
// in their own boxes.
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "can_bench.hpp"
#include "drivers/socketcan/socketcan_bus.hpp"

namespace stance::can::testing {
namespace {

class VcanBench final : public Bench {
 public:
  VcanBench(std::unique_ptr<SocketCanBus> controller, std::unique_ptr<SocketCanBus> devices,
            std::unique_ptr<SocketCanBus> foreign, const config::Profile& profile,
            const NetworkLayout& layout, std::uint64_t seed)
      : controller_(std::move(controller)),
        device_bus_(std::move(devices)),
        foreign_(std::move(foreign)),
        world_(profile, options(seed)),
        devices_(*device_bus_, world_, layout) {
    devices_.power_on();
    thread_ = std::thread([this] {
      while (!stop_) {
        device_bus_->wait_readable(from_ms(1));
        std::lock_guard<std::mutex> lock(mutex_);
        devices_.poll();
      }
    });
  }
  ~VcanBench() override {
    stop_ = true;
    thread_.join();
  }

  CanBus& controller_bus() override { return *controller_; }
  void with_devices(const std::function<void(sim::can_devices::DeviceSimulators&)>& f) override {
    std::lock_guard<std::mutex> lock(mutex_);
    f(devices_);
  }
  void advance_to(Nanos t) override {
    while (controller_->now() < t) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  void settle() override { std::this_thread::sleep_for(std::chrono::milliseconds(3)); }
  void inject_error_frame(const CanFrame& f) override {
    CanFrame e = f;
    e.error = true;
    e.len = 8;
    foreign_->send(e);
  }
  void send_foreign(const CanFrame& f) override { foreign_->send(f); }
  Nanos now() override { return controller_->now(); }
  bool real_time() const override { return true; }

 private:
  static sim::SimOptions options(std::uint64_t seed) {
    sim::SimOptions o;
    o.seed = seed;
    return o;
  }
  std::unique_ptr<SocketCanBus> controller_;
  std::unique_ptr<SocketCanBus> device_bus_;
  std::unique_ptr<SocketCanBus> foreign_;
  sim::World world_;
  sim::can_devices::DeviceSimulators devices_;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

std::unique_ptr<Bench> make_bench(const config::Profile& profile, const NetworkLayout& layout,
                                  std::uint64_t seed, std::string& why_not) {
  const char* env = std::getenv("STANCE_CAN_IF");
  const std::string iface = env != nullptr && *env != '\0' ? env : "vcan0";
  SocketCanOptions o;
  o.clock_origin = monotonic_now();
  std::unique_ptr<SocketCanBus> buses[3];
  for (auto& b : buses) {
    b = SocketCanBus::open(iface, o, why_not);
    if (!b) return nullptr;
  }
  return std::make_unique<VcanBench>(std::move(buses[0]), std::move(buses[1]), std::move(buses[2]),
                                     profile, layout, seed);
}

}  // namespace stance::can::testing
