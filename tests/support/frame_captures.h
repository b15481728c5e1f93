#pragma once
// The last frame's captures (render::FrameLoop::capture, frame/frame_capture.h)
// in the forms the tests compare. A capture the frame did not make fails the
// test with the reason and gives an empty vector, so the comparison after it
// fails too rather than reading garbage. Header-only: the test folders that
// render link penumbra::frame themselves.
#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "frame/frame_loop.h"
#include "points/vir_points.h"

namespace penumbra::test_support {

inline std::vector<uint8_t> captured_bytes(render::FrameLoop& loop, std::string_view name) {
  Result<render::Capture> capture = loop.capture(name);
  if (!capture) {
    ADD_FAILURE() << capture.error().message;
    return {};
  }
  return std::move(capture).value().bytes;
}

// 4-byte texels as floats: visibility, depths, VIR's depth bits.
inline std::vector<float> captured_floats(render::FrameLoop& loop, std::string_view name) {
  Result<render::Capture> capture = loop.capture(name);
  if (!capture) {
    ADD_FAILURE() << capture.error().message;
    return {};
  }
  return capture.value().floats();
}

// The final image's RGBA8 pixels.
inline std::vector<uint8_t> captured_pixels(render::FrameLoop& loop) { return captured_bytes(loop, "color"); }

// The static point set's splatted level as the last frame left it (read
// back after the GPU is idle); empty when the frame had no static triangles.
inline std::vector<glm::uvec4> static_points(const points::VirPoints& vir) {
  for (points::VirPoints::SetPoints& set : vir.read_points(0))
    if (set.name == "static") return std::move(set.points);
  return {};
}

}  // namespace penumbra::test_support
