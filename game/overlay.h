#pragma once
// The demo's overlay (Dear ImGui 1.86, Debian's libimgui.a with its GLFW and
// Vulkan backends): frame times, per-pass GPU and CPU times, culled and skipped
// passes, VIR's point counts, transient memory, validation errors and a reload
// error, beside the controls that edit a DemoControls. It draws over the
// frame's final image as the frame graph's "overlay" pass
// (render::FrameOutput::overlay; the engine sees only that callback):
//
//   auto overlay = Overlay::create(device, {.color_format = swapchain format, .window = window,
//                                           .frames_in_flight = 2});
//   loop.set_overlay(overlay.value()->recorder());
//   each frame:  overlay->build(make_overlay_model({...}), controls);   // before the loop renders
//                if (!overlay->wants_mouse()) { fly camera takes the clicks }
//                loop.render_to(...);                                   // the overlay pass records
//   after a swapchain recreate:  overlay->forget_targets();
//   shutdown:  loop.set_overlay({}); the overlay goes before the device.
//
// The 1.86 Vulkan backend draws inside a classic VkRenderPass. The overlay's
// loads the image (it draws over what the frame put there) and starts and
// ends in COLOR_ATTACHMENT_OPTIMAL, the layout the frame graph gives the pass;
// the graph's barriers order it, so the render pass declares no dependencies.
#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "fg/timing.h"
#include "game/demo_controls.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "shadows/hybrid_raster.h"
#include "render/overlay_hook.h"

struct GLFWwindow;
struct ImGuiContext;
namespace penumbra::fg {
class TransientPool;
}
namespace penumbra::points {
struct PointStats;
}

namespace penumbra::game {

// What the overlay's windows show; plain data, filled by make_overlay_model.
struct OverlayPassTime {
  std::string name;
  double cpu_ms = 0.0;  // recording the pass
  double gpu_ms = 0.0;
  fg::GpuClock gpu_clock = fg::GpuClock::None;  // None: no GPU figure; CpuFallback: host-timed
};

struct OverlayPassNote {
  std::string name;
  std::string reason;  // why it was culled or skipped (a tooltip)
};

struct OverlayModel {
  double fps = 0.0;                      // from the mean of frame_ms
  std::vector<float> frame_ms;           // recent frame times, oldest first (the graph)
  std::vector<OverlayPassTime> passes;   // execution order
  std::vector<OverlayPassNote> culled;   // passes the graph culled this frame
  std::vector<OverlayPassNote> skipped;  // passes a system left out, their output cached
  bool vir = false;                      // the point counts below are from VIR
  uint32_t point_lod = 0;                // the level the views splat
  uint64_t static_points = 0, dynamic_points = 0, culled_points = 0;
  uint64_t overflow_points = 0;    // dropped for want of room (the next generation grows, unless...)
  bool overflow_at_limit = false;  // ... the buffers are as large as one binding holds
  uint32_t raster_meshes = 0, point_meshes = 0;  // VIR's hybrid split (shadows/hybrid_raster.h)
  uint32_t unbindable_meshes = 0;                // of the raster meshes, those too big for one binding
  uint32_t spilled_meshes = 0;                   // ... and those whose point set outgrew one binding
  uint64_t raster_triangles = 0, point_triangles = 0;
  double transient_mb = 0.0;             // the frame graph's pooled transients (10^6 bytes)
  uint32_t validation_errors = 0;
  std::string reload_error;              // shown in red when not empty
  std::optional<render::ShadowSettings> shadow_settings;  // the light's, for the settings panel
};

// Where make_overlay_model reads from.
struct OverlaySources {
  const fg::FrameTimings& timings;             // FrameGraph::last_timings()
  const fg::TransientPool& transients;         // FrameGraph::pool()
  std::span<const double> frame_ms;            // recent frame times, oldest first (FrameTimeHistory)
  const points::PointStats* points = nullptr;  // VIR's counts (FrameLoop::point_stats()); null without VIR
  uint32_t validation_errors = 0;              // Device::validation_error_count()
  std::string_view reload_error;
  const render::HybridPlan* hybrid = nullptr;  // VIR's raster/points split; null without VIR
};

OverlayModel make_overlay_model(const OverlaySources& sources);

// Bytes the pool's realized transients take by their descriptions (texels
// times texel size over every mip, layer and sample; buffer sizes). The
// driver's alignment and padding come on top.
uint64_t transient_bytes(const fg::TransientPool& pool);

// The last `capacity` frame times, for the overlay's graph and fps.
class FrameTimeHistory {
 public:
  explicit FrameTimeHistory(size_t capacity = 120) : capacity_(capacity) {}
  void add(double frame_ms);
  std::span<const double> ms() const { return ms_; }  // oldest first

 private:
  size_t capacity_;
  std::vector<double> ms_;
};

struct OverlayOptions {
  VkFormat color_format = VK_FORMAT_B8G8R8A8_UNORM;  // of every image record() draws onto
  GLFWwindow* window = nullptr;  // null: headless, no input, laid out for the display size below
  uint32_t frames_in_flight = 2;  // the FrameLoop's
  VkExtent2D display_size{960, 540};  // headless: the layout size until a record() gives the target's
  bool debug_clear_target = false;    // test hook: the render pass clears instead of loading (broken)
};

// A window of the overlay as the last build() placed it, in pixels.
struct OverlayRect {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};

class Overlay {
 public:
  // Errors: the format cannot be a colour attachment, a backend refuses to start.
  static Result<std::unique_ptr<Overlay>> create(Device& device, const OverlayOptions& options);
  ~Overlay();  // waits for the device, then destroys everything it made
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // One ImGui frame: new frame, the windows (reading `model`, editing
  // `controls` where the player moved a widget; none while
  // !controls.overlay_visible), render. Once per frame, before the frame
  // that draws it records.
  void build(const OverlayModel& model, DemoControls& controls);
  // Draws the last build() into `target` (in COLOR_ATTACHMENT_OPTIMAL, left
  // there), whose format must be options.color_format. Once per frame.
  void record(VkCommandBuffer cmd, const Image& target);
  // record() as the frame loop's callback (FrameLoop::set_overlay); the
  // overlay must outlive the loop's use of it.
  render::OverlayRecorder recorder();
  // The framebuffers of the images drawn into so far are dropped (once the
  // GPU is done with them); call after a swapchain recreate. A change of the
  // target size does the same by itself.
  void forget_targets();

  // ImGui wants this frame's mouse or keyboard (a widget is hovered or
  // active, a text field has focus): the game should ignore them.
  bool wants_mouse() const { return wants_mouse_; }
  bool wants_keyboard() const { return wants_keyboard_; }
  // The windows the last build() drew: frame statistics first, then controls
  // (none when hidden).
  std::span<const OverlayRect> window_rects() const { return window_rects_; }

 private:
  struct CachedFramebuffer {
    VkImageView view = VK_NULL_HANDLE;
    VkImage image = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    uint64_t last_record = 0;
    bool forgotten = false;  // destroyed once the GPU is done with it, never used again
  };

  Overlay(Device& device, const OverlayOptions& options);
  Status create_render_pass();
  Status start_imgui();
  void upload_fonts();
  VkFramebuffer framebuffer_for(const Image& target);
  void release_idle_framebuffers();

  Device& device_;
  OverlayOptions options_;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  ImGuiContext* context_ = nullptr;
  bool glfw_backend_ = false, vulkan_backend_ = false;  // started, so to shut down
  std::vector<CachedFramebuffer> framebuffers_;
  uint64_t records_ = 0;
  VkExtent2D last_target_extent_{};
  std::chrono::steady_clock::time_point last_build_{};
  float laid_out_width_ = 0.0f, laid_out_height_ = 0.0f;  // the display size of the last build
  uint32_t trace_frames_ = 60;  // the "trace next N frames" field
  bool wants_mouse_ = false, wants_keyboard_ = false;
  std::vector<OverlayRect> window_rects_;
};

}  // namespace penumbra::game
