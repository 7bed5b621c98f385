#include "drivers/socketcan/protocol_decoder.hpp"

#include <cstdio>

#include "drivers/socketcan/bus_load.hpp"
#include "drivers/socketcan/bus_state.hpp"
#include "drivers/socketcan/canopen.hpp"
#include "drivers/socketcan/canopen_emcy.hpp"
#include "drivers/socketcan/canopen_sdo.hpp"
#include "drivers/socketcan/cia402.hpp"
#include "drivers/socketcan/controller_state.hpp"
#include "drivers/socketcan/estop_protocol.hpp"
#include "drivers/socketcan/sensor_protocol.hpp"
#include "drivers/socketcan/stim_protocol.hpp"

namespace stance::can {

namespace {

namespace co = canopen;

std::string node_name(const NetworkLayout& l, unsigned node) {
  if (node == l.controller) return "controller";
  if (node == l.estop) return "e-stop";
  if (node == l.stimulator) return "stimulator";
  if (node == l.sensors) return "sensor node";
  for (std::size_t i = 0; i < l.actuators.size(); ++i) {
    if (node == l.actuators[i]) return "actuator " + std::string(to_string(static_cast<PullDirection>(i)));
  }
  return {};
}

bool has_sdo_server(const NetworkLayout& l, unsigned node) {
  if (node == l.stimulator) return true;
  for (co::NodeId a : l.actuators) {
    if (node == a) return true;
  }
  return false;
}

template <class T>
FrameReport report(const Decoded<T>& d, std::string kind, std::string text_if_ok) {
  if (!d) return {false, std::move(kind), d.error};
  return {true, std::move(kind), std::move(text_if_ok)};
}

std::string fmt(const char* f, double a, double b, double c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

FrameReport describe_sdo(const CanFrame& f, const NetworkLayout& l, unsigned node, bool request) {
  const std::string who = node_name(l, node);
  if (request) {
    const auto r = co::decode_sdo_request(f, static_cast<co::NodeId>(node));
    if (!r) return {false, "SDO request", r.error};
    const std::string at = hex(r->address.index, 4) + ":" + hex(r->address.sub);
    switch (r->kind) {
      case co::SdoRequest::Kind::download:
        return {true, "SDO request", "write " + at + " = " + std::to_string(r->value) + " (" +
                                         std::to_string(r->size) + " bytes) to " + who};
      case co::SdoRequest::Kind::upload: return {true, "SDO request", "read " + at + " of " + who};
      case co::SdoRequest::Kind::abort:
        return {true, "SDO request", "client abort " + at + " " + hex(r->value, 8)};
    }
  }
  const auto r = co::decode_sdo_response(f, static_cast<co::NodeId>(node));
  if (!r) return {false, "SDO response", r.error};
  const std::string at = hex(r->address.index, 4) + ":" + hex(r->address.sub);
  switch (r->kind) {
    case co::SdoResponse::Kind::download_done: return {true, "SDO response", who + " confirms write " + at};
    case co::SdoResponse::Kind::upload_data:
      return {true, "SDO response", who + " " + at + " = " + std::to_string(r->value)};
    case co::SdoResponse::Kind::abort:
      return {true, "SDO response", who + " aborts " + at + ": " + hex(r->value, 8) + " " +
                                        std::string(co::sdo_abort_text(r->value))};
  }
  return {false, "SDO response", "?"};
}

FrameReport describe_pdo(const CanFrame& f, const NetworkLayout& l) {
  const std::uint32_t id = f.id;
  if (id == co::cob::rpdo1 + l.stimulator || id == co::cob::rpdo2 + l.stimulator) {
    const bool base = id == co::cob::rpdo2 + l.stimulator;
    const auto c = stim::decode_command(l, f, base);
    std::string t;
    if (c) {
      t = "channels " + std::to_string(c->first_channel()) + "-" + std::to_string(c->first_channel() + 2) +
          " seq " + std::to_string(c->sequence) + ":";
      for (const auto& ch : c->channel) t += fmt(" %.0fus/%.1fmA", ch.pw_us, stim::da_to_ma(ch.amplitude_da), 0);
    }
    return report(c, base ? "stimulator baseline RPDO2" : "stimulator command RPDO1", t);
  }
  if (id == co::cob::tpdo1 + l.stimulator) {
    const auto s = stim::decode_status(l, f);
    std::string t;
    if (s) {
      t = "applied, channels " + std::to_string(s->first_channel()) + "-" + std::to_string(s->first_channel() + 2) + ":";
      for (const auto& ch : s->channel) {
        t += fmt(" %.0fus/%.1fmA/state %.0f", ch.pw_us, stim::da_to_ma(ch.amplitude_da),
                 static_cast<int>(ch.state));
      }
    }
    return report(s, "stimulator status TPDO1", t);
  }
  if (id == co::cob::tpdo2 + l.stimulator) {
    const auto s = stim::decode_state(l, f);
    return report(s, "stimulator state TPDO2",
                  s ? "mode " + std::string(stim::to_string(s->mode)) + ", last seq " +
                          std::to_string(s->last_sequence) + ", rejected " + std::to_string(s->rejected)
                    : "");
  }
  if (id == co::cob::tpdo1 + l.sensors) {
    const auto s = sensor::decode_sensor_frame(l, f);
    return report(s, "sensor TPDO1",
                  s ? "index " + std::to_string(s->index) + " seq " + std::to_string(s->sequence) + ": " +
                          std::to_string(s->value[0]) + " " + std::to_string(s->value[1]) + " " +
                          std::to_string(s->value[2])
                    : "");
  }
  if (id == co::cob::tpdo1 + l.estop) {
    const auto s = estop::decode_state(l, f);
    return report(s, "e-stop state TPDO1", s ? (s->pressed ? "pressed" : "released") : "");
  }
  if (id == co::cob::tpdo1 + l.controller) {
    const auto s = decode_controller_state(l, f);
    return report(s, "controller state TPDO1",
                  s ? "state " + std::to_string(s->state) + (s->ramp ? " ramp" : "") +
                          (s->ramp_to_zero ? " to-zero" : "") + " target " +
                          fmt("(%.1f, %.1f) mm", s->target_mm.x, s->target_mm.y, 0)
                    : "");
  }
  for (std::size_t i = 0; i < l.actuators.size(); ++i) {
    const co::NodeId n = l.actuators[i];
    if (id == co::cob::rpdo1 + n) {
      const auto c = cia402::decode_command_pdo(f, n);
      return report(c, "actuator RPDO1",
                    c ? node_name(l, n) + " controlword " + hex(c->controlword, 4) + " target " +
                            std::to_string(c->target_torque) + " per mille"
                      : "");
    }
    if (id == co::cob::tpdo1 + n) {
      const auto s = cia402::decode_status_pdo(f, n);
      return report(s, "actuator TPDO1",
                    s ? node_name(l, n) + " " + std::string(cia402::to_string(s->state)) + " torque " +
                            std::to_string(s->torque_actual) + " per mille"
                      : "");
    }
  }
  return {false, "undocumented", "no node of stance's layout sends " + hex(id, 3)};
}

}  // namespace

FrameReport describe_frame(const CanFrame& f, const NetworkLayout& l) {
  if (f.error) return {true, "error frame", describe_error_frame(f)};
  if (f.extended || f.fd || f.remote) {
    return {false, "undocumented", "stance's protocol uses classic 11-bit data frames only"};
  }
  const std::uint32_t id = f.id;
  if (id == co::cob::nmt) {
    const auto m = co::decode_nmt(f);
    return report(m, "NMT", m ? std::string(to_string(m->command)) + " node " + std::to_string(m->node) : "");
  }
  if (id == co::cob::sync) {
    const auto s = co::decode_sync(f);
    return report(s, "SYNC", s && s->counter ? "counter " + std::to_string(*s->counter) : "");
  }
  const unsigned node = id & 0x7F;
  const std::uint32_t function = id & 0x780;
  const std::string who = node_name(l, node);
  if (function == co::cob::emcy && !who.empty() && node != 0) {
    const auto e = co::decode_emcy(f);
    return report(e, "EMCY", e ? who + " " + hex(e->code, 4) + " " + co::describe_emcy_code(e->code) : "");
  }
  if (function == co::cob::heartbeat && !who.empty()) {
    const auto h = co::decode_heartbeat(f);
    return report(h, "heartbeat", h ? who + " " + std::string(to_string(h->state)) : "");
  }
  if ((function == co::cob::sdo_rx || function == co::cob::sdo_tx) && has_sdo_server(l, node)) {
    return describe_sdo(f, l, node, function == co::cob::sdo_rx);
  }
  return describe_pdo(f, l);
}

void DecodeSummary::add(const CanFrame& f, const FrameReport& r) {
  if (frames == 0) first = f.timestamp;
  last = f.timestamp;
  ++frames;
  if (!r.documented) ++bad;
  ++by_kind[r.documented ? r.kind : "BAD " + r.kind];
  worst_case_bits += classic_frame_bits_worst_case(f.len, f.extended);
}

double DecodeSummary::bits_per_s() const {
  const double span = to_seconds(last - first);
  return span > 0.0 ? worst_case_bits / span : 0.0;
}

}  // namespace stance::can
