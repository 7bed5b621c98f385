#pragma once
// JPEG frames of the subject's display for rt/stance/display_jpeg, drawn by the display
// room's renderer (telemetry/display/render.hpp) when stance was built with it.
#include <cstdint>
#include <vector>

#include "telemetry/idl/Telemetry.h"

namespace stance::telemetry {

// Whether this build has the renderer (OpenCV and telemetry/display/ were found).
bool jpeg_frames_supported();

// The display state drawn at size_px x size_px and JPEG-encoded at `quality` (1..100).
// Throws std::logic_error when !jpeg_frames_supported(), std::invalid_argument when the
// state cannot be drawn (the renderer's validate() message).
std::vector<std::uint8_t> render_jpeg(const msg::DisplayState& state, int size_px, int quality);

}  // namespace stance::telemetry
