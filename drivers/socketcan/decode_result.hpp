#pragma once
// What every decoder returns: the value, or the reason the frame was rejected. Decoders never
// throw and never return a value built from a malformed frame.
#include <optional>
#include <string>

namespace stance::can {

template <class T>
struct Decoded {
  std::optional<T> value;
  std::string error;  // why the frame was rejected (empty when value is set)

  explicit operator bool() const { return value.has_value(); }
  const T& operator*() const { return *value; }
  const T* operator->() const { return &*value; }

  static Decoded ok(T v) { return {std::move(v), {}}; }
  static Decoded reject(std::string why) { return {std::nullopt, std::move(why)}; }
};

}  // namespace stance::can
