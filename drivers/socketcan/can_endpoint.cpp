#include "drivers/socketcan/can_endpoint.hpp"

#include <algorithm>
#include <cstdio>

#include "drivers/socketcan/candump_format.hpp"

namespace stance::can {

void ProtocolErrors::reject(Nanos t, const CanFrame& f, std::string_view reason) {
  ++total_;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "t=%.3f s ", to_seconds(t));
  std::string line = std::string(stamp) + to_compact(f) + ": " + std::string(reason);
  if (sink_) sink_(line);
  recent_.push_back(std::move(line));
  if (recent_.size() > kRecent) recent_.pop_front();
}

void CanEndpoint::on(std::uint32_t cob_id, Handler h) { handlers_[cob_id].push_back(std::move(h)); }

std::size_t CanEndpoint::poll() {
  std::size_t n = 0;
  while (std::optional<CanFrame> f = bus_.receive()) {
    ++n;
    if (f->error) {
      for (const Handler& h : error_handlers_) h(*f);
      continue;
    }
    const auto it = f->extended || f->remote ? handlers_.end() : handlers_.find(f->id);
    if (it == handlers_.end()) {
      errors_.count_undocumented();
      errors_.reject(f->timestamp, *f, "undocumented frame (no node of stance's layout sends it)");
      continue;
    }
    for (const Handler& h : it->second) h(*f);
  }
  return n;
}

IoStatus CanEndpoint::send(const CanFrame& f) {
  IoStatus s = bus_.send(f);
  if (!s) {
    ++tx_failures_;
    last_tx_error_ = s.error;
  }
  return s;
}

bool CanEndpoint::await(const std::function<bool()>& done, Nanos timeout) {
  const Nanos deadline = now() + timeout;
  while (true) {
    poll();
    if (done()) return true;
    const Nanos left = deadline - now();
    if (left <= 0) return false;
    bus_.wait_readable(std::min<Nanos>(left, from_ms(1)));
  }
}

}  // namespace stance::can
