#include "frame/frame_capture.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "render/readback_pass.h"

namespace penumbra::render {
namespace {

constexpr std::array<std::string_view, 4> kCapturePoints = {"color", "visibility", "shadow_maps", "sampling_view"};

std::string known_points() {
  std::string names;
  for (std::string_view name : kCapturePoints) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

// Level 0 of every layer: what add_image_readback copies.
uint64_t copied_bytes(const fg::ImageDesc& desc) {
  return uint64_t{desc.width} * desc.height * desc.layers * fg::texel_bytes(desc.format);
}

bool is_capture_point(std::string_view name) {
  return std::find(kCapturePoints.begin(), kCapturePoints.end(), name) != kCapturePoints.end();
}

}  // namespace

std::vector<float> Capture::floats() const {
  const fg::Format f = desc.format;
  if (f != fg::Format::R32F && f != fg::Format::R32UI && f != fg::Format::D32F) return {};
  std::vector<float> values(bytes.size() / sizeof(float));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(float));
  return values;
}

std::span<const std::string_view> capture_point_names() { return kCapturePoints; }

FrameCaptures::FrameCaptures(Device& device, uint32_t frames_in_flight)
    : device_(device), slots_(frames_in_flight) {}

FrameCaptures::~FrameCaptures() {
  for (auto& slot : slots_)
    for (auto& [name, copy] : slot)
      if (copy.host.buffer) destroy_buffer(device_, copy.host);
}

Status FrameCaptures::set_wanted(std::string_view name, bool wanted) {
  if (!is_capture_point(name))
    return Error{"capture '" + std::string(name) + "': no such capture point (there are " + known_points() + ")"};
  if (wanted)
    wanted_.emplace(name);
  else if (auto it = wanted_.find(name); it != wanted_.end())
    wanted_.erase(it);
  return Ok{};
}

void FrameCaptures::add_passes(fg::FrameGraph& graph, uint32_t slot, std::span<const CapturePoint> points) {
  auto& copies = slots_.at(slot);
  for (auto& [name, copy] : copies) copy.made = false;
  for (const CapturePoint& point : points) {
    if (!point.image.valid() || !wanted(point.name)) continue;
    auto [it, inserted] = copies.try_emplace(std::string(point.name));
    Copy& copy = it->second;
    copy.desc = graph.desc(point.image);
    copy.frame = graph.frame_index();
    copy.made = true;
    const std::string pass = "capture_" + std::string(point.name);
    const VkDeviceSize bytes = copied_bytes(copy.desc);
    ensure_readback_buffer(device_, copy.host, bytes, pass.c_str());
    add_image_readback(graph, pass.c_str(), point.image, copy.host,
                       fg::is_depth(copy.desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT);
  }
}

Result<Capture> FrameCaptures::take(std::string_view name, uint32_t slot) const {
  const std::string quoted = "capture '" + std::string(name) + "': ";
  if (!is_capture_point(name)) return Error{quoted + "no such capture point (there are " + known_points() + ")"};
  if (!wanted(name))
    return Error{quoted + "not asked for before the frame (FrameLoopOptions::captures, FrameLoop::set_capture)"};
  const auto& copies = slots_.at(slot);
  const auto it = copies.find(name);
  if (it == copies.end() || !it->second.made)
    return Error{quoted + "the last frame made no such image (no area light, shadows off, or not this technique)"};
  const Copy& copy = it->second;
  Capture capture{std::string(name), copy.desc, copy.frame, {}};
  capture.bytes.resize(copied_bytes(copy.desc));
  std::memcpy(capture.bytes.data(), copy.host.mapped, capture.bytes.size());
  return capture;
}

}  // namespace penumbra::render
