#pragma once
// Reading a frame's images back (tests, the bench, the demo's PNGs): one API
// over the frame graph's readback, instead of an accessor per feature.
//
// A capture point is an image a Render system leaves in the frame entity's
// components. For every capture asked for, the `capture` system (the Render
// phase's last) adds one copy pass, `capture_<name>`, into a host buffer of
// the frame slot and marks it read back, so the graph keeps its writers alive;
// FrameLoop::capture(name) hands the bytes over once that frame has finished.
// Nothing is copied that nobody asked for, and what only a capture reads (the
// hybrid's merged maps, VIR's sampling view) is culled without one.
//
//   color          RGBA8, the final image (offscreen frames only)
//   visibility     R32F, the area light's visibility per pixel, row 0 at the top
//   shadow_maps    the V light-sample maps as one array: D32 depths, or VIR's
//                  depth bits in r32ui texels (the hybrid's raster meshes merged in)
//   sampling_view  RGBA8, VIR's sampling-rate view of view 0 (VirSettings::sampling_view)
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/buffer.h"
#include "gpu/device.h"

namespace penumbra::render {

// One image of one frame, every layer.
struct Capture {
  std::string name;
  fg::ImageDesc desc;          // width, height, layers, format
  uint64_t frame = 0;          // FrameGraph::frame_index of the frame it came from
  std::vector<uint8_t> bytes;  // layer after layer, row 0 first, texels as the format stores them
  // The texels as floats, for one-channel 32-bit formats (depths, visibility,
  // VIR's depth bits in r32ui: the same bits either way); empty for others.
  std::vector<float> floats() const;
};

// The names above, in that order.
std::span<const std::string_view> capture_point_names();

// What a Render system made this frame under a capture point's name
// (invalid: not made).
struct CapturePoint {
  std::string_view name;
  fg::ImageHandle image;
};

class FrameCaptures {
 public:
  FrameCaptures(Device& device, uint32_t frames_in_flight);
  ~FrameCaptures();
  FrameCaptures(const FrameCaptures&) = delete;
  FrameCaptures& operator=(const FrameCaptures&) = delete;

  // Whether following frames copy `name`; an unknown name is an error listing the known ones.
  Status set_wanted(std::string_view name, bool wanted);
  bool wanted(std::string_view name) const { return wanted_.contains(name); }

  // The copies for this frame's `points` that are wanted (the capture system).
  void add_passes(fg::FrameGraph& graph, uint32_t slot, std::span<const CapturePoint> points);
  // What the last frame rendered into `slot` copied under `name`; the caller
  // has waited for that frame. Errors say why there is nothing: an unknown
  // name, one not asked for, or one the frame did not make.
  Result<Capture> take(std::string_view name, uint32_t slot) const;

 private:
  struct Copy {
    Buffer host;        // host visible, grown with the image
    fg::ImageDesc desc;
    uint64_t frame = 0;
    bool made = false;  // the last frame in this slot copied it
  };
  Device& device_;
  std::set<std::string, std::less<>> wanted_;
  std::vector<std::map<std::string, Copy, std::less<>>> slots_;  // by frame slot, by name
};

}  // namespace penumbra::render
