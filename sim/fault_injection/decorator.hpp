#pragma once
// A driver standing in front of another driver of the same interface (the decorator pattern),
// so faults are injected without the simulated drivers or the World knowing. The decorator
// owns the inner driver and carries its lifecycle: configuring, activating or deactivating
// the decorator does the same to the inner driver, and a refusal there is a refusal here.
#include <memory>
#include <string>
#include <string_view>

#include "drivers/device.hpp"

namespace stance::sim::faults {

template <class Interface>
class Decorated : public Interface {
 public:
  std::string_view device_name() const override { return name_; }
  const Interface& inner() const { return *inner_; }

 protected:
  explicit Decorated(std::unique_ptr<Interface> inner)
      : inner_(std::move(inner)),
        name_("fault_injected(" + std::string(inner_->device_name()) + ")") {}

  drivers::IoResult on_configure() override { return pass(inner_->configure()); }
  drivers::IoResult on_activate() override { return pass(inner_->activate()); }
  drivers::IoResult on_deactivate() override { return pass(inner_->deactivate()); }

  // The inner driver's result, with its reason when it failed.
  drivers::IoResult pass(drivers::IoResult r) {
    if (r != drivers::IoResult::ok) this->set_error(name_ + ": " + inner_->last_error());
    return r;
  }
  drivers::IoResult fail(std::string why) {
    this->set_error(name_ + ": " + why);
    return drivers::IoResult::error;
  }

  std::unique_ptr<Interface> inner_;

 private:
  std::string name_;
};

}  // namespace stance::sim::faults
