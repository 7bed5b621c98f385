#pragma once
// Where stance-display gets the state it draws each frame. The display loop asks once per
// frame; a live subscription answers with the newest state it has (sample and hold), a replay
// answers with the next recorded state. Keeps the renderer and the frame loop free of DDS.
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "telemetry/display/display_state.hpp"

namespace stance::display {

class DisplayStateSource {
 public:
  virtual ~DisplayStateSource() = default;
  // The state to draw this frame, or nullopt while none has arrived yet.
  virtual std::optional<DisplayState> next() = 0;
  // True once no further state will ever come (a replay at its end); a live source never is.
  virtual bool finished() const = 0;
  // For log lines, e.g. "replay /tmp/x.jsonl" or "DDS rt/stance/display".
  virtual std::string describe() const = 0;
};

// A thread-safe latest-value mailbox for a live subscription: the DDS listener thread calls
// put() with each converted sample; the display loop's next() returns the newest one (the same
// one again if nothing newer came, so the screen holds still rather than blanking).
class LatestStateSource final : public DisplayStateSource {
 public:
  explicit LatestStateSource(std::string description) : description_(std::move(description)) {}

  void put(DisplayState state) {
    std::lock_guard lock(mutex_);
    latest_ = std::move(state);
    ++received_;
  }
  std::optional<DisplayState> next() override {
    std::lock_guard lock(mutex_);
    return latest_;
  }
  bool finished() const override { return false; }
  std::string describe() const override { return description_; }
  std::uint64_t received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  std::string description_;
  mutable std::mutex mutex_;
  std::optional<DisplayState> latest_;
  std::uint64_t received_ = 0;
};

}  // namespace stance::display
