#include "sim/can_devices/room.hpp"

#include <cstdio>
#include <stdexcept>

#include "states/types.hpp"

namespace stance::sim::can_devices {

Room::Room(can::CanEndpoint& endpoint, const can::NetworkLayout& layout, Subject& world)
    : endpoint_(endpoint), layout_(layout), world_(world) {
  endpoint_.on(can::canopen::cob::tpdo1 + layout.controller,
               [this](const can::CanFrame& f) { on_state(f); });
}

void Room::on_state(const can::CanFrame& f) {
  const can::Decoded<can::ControllerState> s = can::decode_controller_state(layout_, f);
  if (!s) {
    endpoint_.reject(f, "room: " + s.error);
    return;
  }
  const Nanos now = f.timestamp;
  world_.advance_to(now);
  const bool ramp_started = s->ramp && (!seen_ || s->ramp_counter != last_.ramp_counter);
  const auto sit = static_cast<std::uint8_t>(states::State::sit);
  const auto stand = static_cast<std::uint8_t>(states::State::stand);
  const std::uint8_t before = seen_ ? last_.state : sit;
  if (ramp_started && s->ramp_ms > 0) {
    const Nanos duration = from_ms(s->ramp_ms);
    try {
      if (before == sit && s->state == stand) {
        world_.begin_rise(now, duration);
        ++rises_;
      } else if (s->ramp_to_zero && before != sit) {
        world_.begin_sit(now, duration);
        ++sits_;
      }
    } catch (const std::logic_error& e) {
      // After a fall the staff put the subject back in the chair first (sim/world.hpp).
      std::fprintf(stderr, "room: %s\n", e.what());
    }
  }
  world_.set_posture_target_mm(s->target_mm);
  last_ = *s;
  seen_ = true;
}

}  // namespace stance::sim::can_devices
